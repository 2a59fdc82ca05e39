// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Test helpers shared by the apps' tests (apps/common, apps/<robot>/test): temporary files and error messages.
#ifndef RV_APPS_TEST_UTIL_HPP
#define RV_APPS_TEST_UTIL_HPP

#include "opencv2/ts.hpp"
#include "robovision/test/cv_error.hpp"
#include <fstream>
#include <string>

namespace opencv_test {

/** Writes text to a fresh temporary file with the given suffix and returns its path. */
inline std::string writeTempFile(const std::string& suffix, const std::string& text) {
    const std::string path = cv::tempfile(suffix.c_str());
    std::ofstream(path) << text;
    return path;
}

using rv::test::cvErrorMessage;
using rv::test::throwsCvErrorNaming;

}  // namespace opencv_test

#endif
