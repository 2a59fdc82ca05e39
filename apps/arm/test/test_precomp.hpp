// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ARM_TEST_PRECOMP_HPP
#define ARM_TEST_PRECOMP_HPP

#include "apps_test_util.hpp"
#include "arm/executor.hpp"
#include "arm/perceiver.hpp"
#include "arm/simulation.hpp"
#include "arm/task.hpp"
#include "arm/world.hpp"

#include <opencv2/sec.hpp>
#include <opencv2/ts.hpp>

namespace opencv_test {
using namespace rv::arm;

/** True if @p text contains @p part (for EXPECT_PRED2 on error messages). */
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace opencv_test

#endif
