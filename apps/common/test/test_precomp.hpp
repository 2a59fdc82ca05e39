// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef RV_APPS_COMMON_TEST_PRECOMP_HPP
#define RV_APPS_COMMON_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "robovision/apps/config_reader.hpp"
#include "robovision/apps/csv_table.hpp"
#include "robovision/apps/mission.hpp"
#include "robovision/apps/output_folder.hpp"
#include "robovision/apps/sequence_source.hpp"
#include <filesystem>
#include <fstream>
#include <string>

namespace opencv_test {
using namespace rv::apps;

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
