// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_TEST_PRECOMP_HPP
#define FLYPI_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "flypi/config.hpp"
#include "flypi/controller.hpp"
#include "flypi/imu_prefilter.hpp"
#include "flypi/mission_path.hpp"
#include "flypi/pipeline.hpp"
#include "flypi/simulation.hpp"
#include <fstream>
#include <string>

namespace opencv_test {
using namespace rv::apps;

inline std::string writeTempFile(const std::string& suffix, const std::string& text) {
    const std::string path = cv::tempfile(suffix.c_str());
    std::ofstream(path) << text;
    return path;
}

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
