// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Atomic image files for the programs (issue #17): cv::imwrite into a temporary file, then a rename, so an
// interrupted run never leaves a truncated PNG behind. Separate from cli.hpp because it needs imgcodecs.
#ifndef ROBOVISION_IMAGE_OUTPUT_HPP
#define ROBOVISION_IMAGE_OUTPUT_HPP

#include "robovision/cli.hpp"

#include <opencv2/imgcodecs.hpp>

namespace rv {
namespace cli {

/** Writes `image` to `path` atomically (writeViaAtomic); the format comes from the extension, as in cv::imwrite.
Throws std::runtime_error naming the file if the image is empty, no encoder takes the extension, or the disk
refuses. */
inline void writeImageAtomic(const fs::path& path, const cv::Mat& image, const std::vector<int>& params = {}) {
    writeViaAtomic(path, [&](const std::string& tmp) {
        bool written = false;
        try {
            written = !image.empty() && cv::imwrite(tmp, image, params);
        } catch (const cv::Exception& e) {  // e.g. no encoder for the extension
            throw std::runtime_error("cannot write " + path.string() + ": " + oneLine(e));
        }
        if (!written) throw std::runtime_error("cannot write " + path.string());
    });
}

/** writeImageAtomic for a file the user named with `option`: a failure is bad input naming the option (exit 2). */
inline void writeOptionImage(const std::string& option, const fs::path& path, const cv::Mat& image) {
    try {
        writeImageAtomic(path, image);
    } catch (const std::runtime_error& e) {
        throw BadInput{"option " + option + ": " + e.what()};
    }
}

}  // namespace cli
}  // namespace rv

#endif
