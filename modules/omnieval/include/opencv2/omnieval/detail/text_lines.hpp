// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The one reader of line-based text files of the omni modules (rpg trajectories here; IMU CSV, Multi-FoV index
// files in omnidata): comments, blank lines and number parsing with file/line/column in every error.
#ifndef OPENCV_OMNIEVAL_DETAIL_TEXT_LINES_HPP
#define OPENCV_OMNIEVAL_DETAIL_TEXT_LINES_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace cv {
namespace omnieval {
//! @cond IGNORED
namespace detail {

/** Throws StsBadArg naming the caller and path if path is a folder (an ifstream would open it and read nothing). */
inline void rejectFolder(const std::string& path, const char* caller) {
    if (cv::utils::fs::isDirectory(path))
        CV_Error_(Error::StsBadArg, ("%s: '%s' is a folder, not a file", caller, path.c_str()));
}

/** Calls fn(lineNumber, line) for every line of a text file that is not blank and not a '#' comment.
    Errors name the caller and the path. */
template <typename Fn>
void forEachDataLine(const std::string& path, const char* caller, Fn&& fn) {
    rejectFolder(path, caller);
    std::ifstream in(path);
    if (!in) CV_Error_(Error::StsBadArg, ("%s: cannot open '%s'", caller, path.c_str()));
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        fn(lineNo, line);
    }
}

/** The finite number a whole token spells (trailing blanks allowed); otherwise a parse error naming the
    file, line, column and token. */
inline double parseNumber(const std::string& token, const std::string& path, int lineNo, int column) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    while (end && (*end == ' ' || *end == '\r')) ++end;
    if (end == token.c_str() || *end != '\0' || !std::isfinite(x))
        CV_Error_(Error::StsParseError,
                  ("%s:%d: column %d '%s' is not a finite number", path.c_str(), lineNo, column, token.c_str()));
    return x;
}

}  // namespace detail
//! @endcond
}  // namespace omnieval
}  // namespace cv

#endif
