// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/odometry_publisher.hpp"

#include "rv_ros/cloud_conversion.hpp"
#include "rv_ros/imu_conversion.hpp"
#include "rv_ros/pose_conversion.hpp"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

namespace rv {
namespace ros_bridge {

OdometryPublisher::OdometryPublisher(ros::NodeHandle& nh, const RobotFrames& frames, int maxPathPoses)
    : frames_(frames), maxPath_((size_t)std::max(maxPathPoses, 1)) {
    CV_CheckGE(maxPathPoses, 1, "OdometryPublisher: maxPathPoses");
    odom_ = nh.advertise<nav_msgs::Odometry>("odom", 50);
    pose_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 50);
    path_ = nh.advertise<nav_msgs::Path>("path", 2);
    cloud_ = nh.advertise<sensor_msgs::PointCloud2>("map_cloud", 2);
    imu_ = nh.advertise<sensor_msgs::Imu>("imu/filtered", 400);
    pathMsg_.header.frame_id = frames_.odom;
}

void OdometryPublisher::publishPose(const ros::Time& stamp, const cv::omnieval::StampedPose& bodyToOdom,
                                    const RosCovariance& covariance, const cv::omnieval::StampedPose& cameraToBody) {
    // The frame's own stamp, not one rebuilt from the double time: consumers match messages by stamp.
    nav_msgs::Odometry odom = toOdometryMsg(bodyToOdom, covariance, frames_.odom, frames_.base);
    odom.header.stamp = stamp;
    odom_.publish(odom);
    geometry_msgs::PoseWithCovarianceStamped pose = toPoseWithCovarianceMsg(bodyToOdom, covariance, frames_.odom);
    pose.header.stamp = stamp;
    pose_.publish(pose);
    geometry_msgs::TransformStamped tf = toTransformMsg(bodyToOdom, frames_.odom, frames_.base);
    tf.header.stamp = stamp;
    tf_.sendTransform(tf);
    if (!cameraSent_) {
        geometry_msgs::TransformStamped cam = toTransformMsg(cameraToBody, frames_.base, frames_.camera);
        cam.header.stamp = stamp;
        staticTf_.sendTransform(cam);
        cameraSent_ = true;
    }
    geometry_msgs::PoseStamped p;
    p.header.stamp = stamp;
    p.header.frame_id = frames_.odom;
    p.pose = toPoseMsg(bodyToOdom);
    // Bounded like the pipelines' memory: the oldest poses leave the published path.
    if (pathMsg_.poses.size() >= maxPath_) pathMsg_.poses.erase(pathMsg_.poses.begin());
    pathMsg_.poses.push_back(p);
    pathMsg_.header.stamp = p.header.stamp;
    if (path_.getNumSubscribers() > 0) path_.publish(pathMsg_);  // the whole path each time: only when wanted
    ++poses_;
}

void OdometryPublisher::publishCloud(const std::vector<cv::Point3f>& points, const ros::Time& stamp) {
    cloud_.publish(toPointCloud2Msg(points, stamp, frames_.odom));
}

void OdometryPublisher::publishFilteredImu(const cv::omnidata::ImuSample& sample) {
    imu_.publish(toImuMsg(sample, frames_.base));
}

}  // namespace ros_bridge
}  // namespace rv
