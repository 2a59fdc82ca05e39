// cv::FileStorage's YAML output made readable by the sec YAML reader (camera intrinsics, ground truth).
#ifndef OPENCV_SECPERC_OPENCV_YAML_TEXT_HPP
#define OPENCV_SECPERC_OPENCV_YAML_TEXT_HPP

#include <string>

namespace cv {
namespace secperc {
namespace detail {

/** The YAML text with OpenCV's `!!opencv-matrix` tag removed where it ends a key line (the sec reader rejects
    tags; that one only says the map is a matrix). */
inline std::string withoutMatrixTag(std::string text) {
    const std::string tag = " !!opencv-matrix";
    for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at)) {
        const size_t after = at + tag.size();
        const bool endsLine = after == text.size() || text[after] == '\n' || text[after] == '\r';
        if (at > 0 && text[at - 1] == ':' && endsLine)
            text.erase(at, tag.size());
        else
            at = after;
    }
    return text;
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
