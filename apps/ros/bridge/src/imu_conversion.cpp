// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/imu_conversion.hpp"

#include <cmath>

namespace rv {
namespace ros_bridge {

namespace {
geometry_msgs::Vector3 toVector3(const cv::Vec3d& v) {
    geometry_msgs::Vector3 m;
    m.x = v[0];
    m.y = v[1];
    m.z = v[2];
    return m;
}

cv::Vec3d finiteVector(const geometry_msgs::Vector3& m, const char* field) {
    const cv::Vec3d v(m.x, m.y, m.z);
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
        CV_Error(cv::Error::StsBadArg,
                 cv::format("imu message: %s (%g, %g, %g) is not finite", field, v[0], v[1], v[2]));
    return v;
}

boost::array<double, 9> diagonal(double variance) {
    boost::array<double, 9> c{};
    c[0] = c[4] = c[8] = variance;
    return c;
}
}  // namespace

sensor_msgs::Imu toImuMsg(const cv::omnidata::ImuSample& sample, const std::string& frameId, double gyroVariance,
                          double accVariance) {
    sensor_msgs::Imu msg;
    msg.header.stamp = ros::Time(sample.t);
    msg.header.frame_id = frameId;
    msg.orientation.w = 1;
    msg.orientation_covariance[0] = -1;  // ROS convention: orientation not provided
    msg.angular_velocity = toVector3(sample.gyro);
    msg.linear_acceleration = toVector3(sample.acc);
    msg.angular_velocity_covariance = diagonal(gyroVariance);
    msg.linear_acceleration_covariance = diagonal(accVariance);
    return msg;
}

cv::omnidata::ImuSample fromImuMsg(const sensor_msgs::Imu& msg) {
    cv::omnidata::ImuSample s;
    s.t = msg.header.stamp.toSec();
    s.gyro = finiteVector(msg.angular_velocity, "angular_velocity");
    s.acc = finiteVector(msg.linear_acceleration, "linear_acceleration");
    return s;
}

}  // namespace ros_bridge
}  // namespace rv
