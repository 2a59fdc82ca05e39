// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef RV_WHEELPI_TEST_PRECOMP_HPP
#define RV_WHEELPI_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "wheelpi/closed_loop.hpp"
#include "wheelpi/config.hpp"
#include "wheelpi/pipeline.hpp"
#include <string>

namespace opencv_test {
using namespace rv::apps;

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

/** A file of data/apps/wheelpi (OPENCV_TEST_DATA_PATH is the repository's data/). */
inline std::string wheelpiData(const std::string& name) { return cvtest::findDataFile("apps/wheelpi/" + name); }
}  // namespace opencv_test

#endif
