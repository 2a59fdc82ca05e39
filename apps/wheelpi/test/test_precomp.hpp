// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef RV_WHEELPI_TEST_PRECOMP_HPP
#define RV_WHEELPI_TEST_PRECOMP_HPP

#include "../../common/test/test_precomp.hpp"  // the apps' test helpers (cvErrorMessage, writeTempFile)
#include "wheelpi/closed_loop.hpp"
#include "wheelpi/config.hpp"
#include "wheelpi/pipeline.hpp"

namespace opencv_test {
/** A file of data/apps/wheelpi (OPENCV_TEST_DATA_PATH is the repository's data/). */
inline std::string wheelpiData(const std::string& name) { return cvtest::findDataFile("apps/wheelpi/" + name); }
}  // namespace opencv_test

#endif
