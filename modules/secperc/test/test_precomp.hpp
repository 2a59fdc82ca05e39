#ifndef OPENCV_SECPERC_TEST_PRECOMP_HPP
#define OPENCV_SECPERC_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/secperc.hpp"
#include "robovision/test/cv_error.hpp"

#include <opencv2/core/utils/filesystem.hpp>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <functional>
#include <string>

namespace opencv_test {

using rv::test::cvErrorMessage;
using rv::test::throwsCvErrorNaming;

/** A fresh empty folder under the temp dir. */
inline std::string secpercTempDir(const std::string& tag) {
    std::string dir = cv::tempfile(tag.c_str());
    cv::utils::fs::createDirectories(dir);
    return dir;
}

}  // namespace opencv_test

#endif
