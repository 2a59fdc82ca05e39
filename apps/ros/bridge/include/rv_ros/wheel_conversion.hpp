// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Wheel speeds <-> sensor_msgs/JointState.
#ifndef RV_ROS_WHEEL_CONVERSION_HPP
#define RV_ROS_WHEEL_CONVERSION_HPP

#include <sensor_msgs/JointState.h>
#include <string>

namespace rv {
namespace ros_bridge {

/** @brief Speeds of the two wheels of a differential-drive robot at time t, in the unit of the sequence's
wheel file (the JointState velocity field carries them unchanged). */
struct WheelSpeeds {
    double t = 0;      //!< timestamp (s)
    double left = 0;   //!< left wheel speed
    double right = 0;  //!< right wheel speed
};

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
