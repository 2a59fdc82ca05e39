// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// cv::omnidata::ImuSample <-> sensor_msgs/Imu.
#ifndef RV_ROS_IMU_CONVERSION_HPP
#define RV_ROS_IMU_CONVERSION_HPP

#include "opencv2/omnidata/imu.hpp"
#include <sensor_msgs/Imu.h>

namespace rv {
namespace ros_bridge {

/** @brief sensor_msgs/Imu of a sample: angular_velocity = gyro (rad/s), linear_acceleration = specific force
(m/s^2), stamp = sample.t. The message carries no orientation: orientation_covariance[0] = -1 (the ROS
convention for "not provided"); the other covariances are diagonal with the given variances (0 = unknown). */
sensor_msgs::Imu toImuMsg(const cv::omnidata::ImuSample& sample, const std::string& frameId, double gyroVariance = 0,
                          double accVariance = 0);

/** @brief The sample of a message (t = header.stamp in seconds). Throws StsBadArg naming the field for a
non-finite angular velocity or acceleration. */
cv::omnidata::ImuSample fromImuMsg(const sensor_msgs::Imu& msg);

}  // namespace ros_bridge
}  // namespace rv

#endif
