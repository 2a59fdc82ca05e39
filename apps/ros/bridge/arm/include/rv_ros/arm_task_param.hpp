// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The world / object models both arm nodes read from their parameters.
#ifndef RV_ROS_ARM_TASK_PARAM_HPP
#define RV_ROS_ARM_TASK_PARAM_HPP

#include "arm/faults.hpp"
#include "arm/task.hpp"
#include "rv_ros/node_params.hpp"

namespace rv {
namespace ros_bridge {

/** @brief The task of `~scenario` (1..4: data/apps/arm/scenarioN.yml) or `~scene` (a world file, see
apps/arm/README.md), exactly one of them; `~placement` (>= 0) shifts it like `arm --placement`. arm_node takes
only the object models (names, colours, properties) from it, arm_sim_node the whole world. Throws
rv::cli::BadInput naming the parameter for a missing or doubled choice, a bad number or a bad file. */
rv::arm::ArmTask readArmTaskParam(const NodeParams& params);

/** @brief The faults of `~faults` (a fault file of `arm --simulate --faults`, read by rv::arm::FaultPlan::load for
@p task), none when the parameter is not set. Throws rv::cli::BadInput naming the parameter for a missing or bad
file. */
rv::arm::FaultPlan readFaultPlanParam(const NodeParams& params, const rv::arm::ArmTask& task);

}  // namespace ros_bridge
}  // namespace rv

#endif
