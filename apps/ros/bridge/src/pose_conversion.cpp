// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/pose_conversion.hpp"

#include <cmath>

namespace rv {
namespace ros_bridge {

using cv::omnieval::StampedPose;

namespace {
void requireFinite(const StampedPose& p, const char* what) {
    const cv::Quatd& q = p.orientation;
    bool ok =
        std::isfinite(p.t) && std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
    for (int i = 0; i < 3; ++i) ok = ok && std::isfinite(p.position[i]);
    if (!ok) CV_Error(cv::Error::StsBadArg, cv::format("%s: pose at t=%g is not finite", what, p.t));
}
}  // namespace

RosCovariance toRosCovariance(const cv::Matx66d& cov, const cv::Matx33d& R) {
    for (int i = 0; i < 36; ++i)
        if (!std::isfinite(cov.val[i]))
            CV_Error(cv::Error::StsBadArg, cv::format("covariance entry %d is %g", i, cov.val[i]));
    // ours: [rotation (body) | position]; ROS: [position | rotation], both in the parent frame.
    cv::Matx66d T = cv::Matx66d::zeros();  // ros = T * ours
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            T(i, 3 + j) = i == j ? 1.0 : 0.0;
            T(3 + i, j) = R(i, j);
        }
    const cv::Matx66d ros = T * cov * T.t();
    RosCovariance out;
    for (int i = 0; i < 36; ++i) out[i] = ros.val[i];
    return out;
}

geometry_msgs::Pose toPoseMsg(const StampedPose& pose) {
    geometry_msgs::Pose m;
    m.position.x = pose.position[0];
    m.position.y = pose.position[1];
    m.position.z = pose.position[2];
    // q and -q are the same rotation: publish the one with w >= 0 so equal poses give equal messages.
    const double sign = pose.orientation.w < 0 ? -1.0 : 1.0;
    m.orientation.x = sign * pose.orientation.x;
    m.orientation.y = sign * pose.orientation.y;
    m.orientation.z = sign * pose.orientation.z;
    m.orientation.w = sign * pose.orientation.w;
    return m;
}

geometry_msgs::PoseWithCovarianceStamped toPoseWithCovarianceMsg(const StampedPose& pose,
                                                                 const RosCovariance& covariance,
                                                                 const std::string& frameId) {
    requireFinite(pose, "pose message");
    geometry_msgs::PoseWithCovarianceStamped m;
    m.header.stamp = ros::Time(pose.t);
    m.header.frame_id = frameId;
    m.pose.pose = toPoseMsg(pose);
    m.pose.covariance = covariance;
    return m;
}

nav_msgs::Odometry toOdometryMsg(const StampedPose& pose, const RosCovariance& covariance, const std::string& frameId,
                                 const std::string& childFrameId) {
    const geometry_msgs::PoseWithCovarianceStamped p = toPoseWithCovarianceMsg(pose, covariance, frameId);
    nav_msgs::Odometry m;
    m.header = p.header;
    m.child_frame_id = childFrameId;
    m.pose = p.pose;
    m.twist.covariance[0] = -1;  // the twist is not estimated
    return m;
}

geometry_msgs::TransformStamped toTransformMsg(const StampedPose& childToParent, const std::string& parentFrame,
                                               const std::string& childFrame) {
    requireFinite(childToParent, "toTransformMsg");
    geometry_msgs::TransformStamped m;
    m.header.stamp = ros::Time(childToParent.t);
    m.header.frame_id = parentFrame;
    m.child_frame_id = childFrame;
    const geometry_msgs::Pose p = toPoseMsg(childToParent);
    m.transform.translation.x = p.position.x;
    m.transform.translation.y = p.position.y;
    m.transform.translation.z = p.position.z;
    m.transform.rotation = p.orientation;
    return m;
}

StampedPose fromOdometryMsg(const nav_msgs::Odometry& msg) {
    const geometry_msgs::Pose& p = msg.pose.pose;
    StampedPose s;
    s.t = msg.header.stamp.toSec();
    s.position = cv::Vec3d(p.position.x, p.position.y, p.position.z);
    const cv::Quatd q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    const double n = q.norm();
    if (!(std::isfinite(n) && n > 1e-9))
        CV_Error(cv::Error::StsBadArg, cv::format("odometry message: orientation norm %g is not a rotation", n));
    s.orientation = q / n;
    requireFinite(s, "odometry message");
    return s;
}

}  // namespace ros_bridge
}  // namespace rv
