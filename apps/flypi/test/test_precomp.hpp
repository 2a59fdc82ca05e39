// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_TEST_PRECOMP_HPP
#define FLYPI_TEST_PRECOMP_HPP

#include "apps_test_util.hpp"
#include "flypi/config.hpp"
#include "flypi/controller.hpp"
#include "flypi/imu_prefilter.hpp"
#include "flypi/mission_path.hpp"
#include "flypi/pipeline.hpp"
#include "flypi/simulation.hpp"

namespace opencv_test {
using namespace rv::apps;
}  // namespace opencv_test

#endif
