// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The world / object models both arm nodes read from their parameters.
#ifndef RV_ROS_ARM_TASK_PARAM_HPP
#define RV_ROS_ARM_TASK_PARAM_HPP

#include "arm/task.hpp"
#include "rv_ros/node_params.hpp"

namespace rv {
namespace ros_bridge {

/** @brief The task of `~scenario` (1..4: data/apps/arm/scenarioN.yml) or `~scene` (a world file, see
apps/arm/README.md), exactly one of them; `~placement` (>= 0) shifts it like `arm --placement`. arm_node takes
only the object models (names, colours, properties) from it, arm_sim_node the whole world. Throws
rv::cli::BadInput naming the parameter for a missing or doubled choice, a bad number or a bad file. */
rv::arm::ArmTask readArmTaskParam(const NodeParams& params);

}  // namespace ros_bridge
}  // namespace rv

#endif
