// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef RV_APPS_COMMON_TEST_PRECOMP_HPP
#define RV_APPS_COMMON_TEST_PRECOMP_HPP

#include "apps_test_util.hpp"
#include "robovision/apps/config_reader.hpp"
#include "robovision/apps/csv_table.hpp"
#include "robovision/apps/mission.hpp"
#include "robovision/apps/output_folder.hpp"
#include "robovision/apps/sequence_source.hpp"
#include <filesystem>

namespace opencv_test {
using namespace rv::apps;
}  // namespace opencv_test

#endif
