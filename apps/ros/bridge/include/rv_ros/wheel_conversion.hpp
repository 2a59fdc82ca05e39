// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Wheel speeds <-> sensor_msgs/JointState.
#ifndef RV_ROS_WHEEL_CONVERSION_HPP
#define RV_ROS_WHEEL_CONVERSION_HPP

#include "opencv2/omnidata/wheels.hpp"
#include <sensor_msgs/JointState.h>
#include <string>

namespace rv {
namespace ros_bridge {

/** @brief The wheel reading of omnidata (wheels0/data.csv): rim speeds in m/s of the left and right wheel at t;
the JointState velocity field carries them unchanged. */
using WheelSpeeds = cv::omnidata::WheelSample;

/** Joint names the nodes publish and look for. */
extern const char* const kLeftWheelJoint;   //!< "left_wheel"
extern const char* const kRightWheelJoint;  //!< "right_wheel"

/** @brief JointState with name = {left_wheel, right_wheel}, velocity = {left, right}, no position/effort. */
sensor_msgs::JointState toJointStateMsg(const WheelSpeeds& speeds);

/** @brief The speeds of a message, found by joint name (order free, other joints ignored). Throws StsBadArg
for a missing wheel joint, a velocity array shorter than the name array, or a non-finite speed. */
WheelSpeeds fromJointStateMsg(const sensor_msgs::JointState& msg);

}  // namespace ros_bridge
}  // namespace rv

#endif
