// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Test helpers shared by the apps' tests (apps/common, apps/<robot>/test): temporary files and error messages.
#ifndef RV_APPS_TEST_UTIL_HPP
#define RV_APPS_TEST_UTIL_HPP

#include "opencv2/ts.hpp"
#include <fstream>
#include <string>

namespace opencv_test {

/** Writes text to a fresh temporary file with the given suffix and returns its path. */
inline std::string writeTempFile(const std::string& suffix, const std::string& text) {
    const std::string path = cv::tempfile(suffix.c_str());
    std::ofstream(path) << text;
    return path;
}

/** The message of the cv::Exception that f throws ("" if it throws none). */
template <class F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const cv::Exception& e) {
        return e.err;
    }
    return "";
}

}  // namespace opencv_test

#endif
