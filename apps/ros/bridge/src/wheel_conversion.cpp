// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/wheel_conversion.hpp"

#include <opencv2/core.hpp>
#include <cmath>

namespace rv {
namespace ros_bridge {

const char* const kLeftWheelJoint = "left_wheel";
const char* const kRightWheelJoint = "right_wheel";

namespace {
double jointVelocity(const sensor_msgs::JointState& msg, const char* joint) {
    for (size_t i = 0; i < msg.name.size(); ++i) {
        if (msg.name[i] != joint) continue;
        if (i >= msg.velocity.size())
            CV_Error(cv::Error::StsBadArg, cv::format("joint_state message: %zu names but %zu velocities",
                                                      msg.name.size(), msg.velocity.size()));
        if (!std::isfinite(msg.velocity[i]))
            CV_Error(cv::Error::StsBadArg,
                     cv::format("joint_state message: velocity of %s is %g", joint, msg.velocity[i]));
        return msg.velocity[i];
    }
    CV_Error(cv::Error::StsBadArg, cv::format("joint_state message: no joint named %s", joint));
}
}  // namespace

sensor_msgs::JointState toJointStateMsg(const WheelSpeeds& speeds) {
    sensor_msgs::JointState msg;
    msg.header.stamp = ros::Time(speeds.t);
    msg.name = {kLeftWheelJoint, kRightWheelJoint};
    msg.velocity = {speeds.left, speeds.right};
    return msg;
}

WheelSpeeds fromJointStateMsg(const sensor_msgs::JointState& msg) {
    WheelSpeeds s;
    s.t = msg.header.stamp.toSec();
    s.left = jointVelocity(msg, kLeftWheelJoint);
    s.right = jointVelocity(msg, kRightWheelJoint);
    return s;
}

}  // namespace ros_bridge
}  // namespace rv
