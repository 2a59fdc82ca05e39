// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The outputs every robot node publishes: odometry, pose, path, map cloud, filtered IMU and the TF tree.
#ifndef RV_ROS_ODOMETRY_PUBLISHER_HPP
#define RV_ROS_ODOMETRY_PUBLISHER_HPP

#include "opencv2/omnidata/imu.hpp"
#include "rv_ros/pose_conversion.hpp"

#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

namespace rv {
namespace ros_bridge {

/** @brief TF frame names: odom -> base_link (the body, the IMU frame) -> omni_camera. */
struct RobotFrames {
    std::string odom = "odom";
    std::string base = "base_link";
    std::string camera = "omni_camera";
};

/** @brief Publishes, relative to the node handle's namespace: odom (nav_msgs/Odometry, odom -> base_link),
pose (geometry_msgs/PoseWithCovarianceStamped), path (nav_msgs/Path, the last maxPathPoses poses), map_cloud
(sensor_msgs/PointCloud2 in odom), imu/filtered (sensor_msgs/Imu, the EPF output), TF odom -> base_link per
pose and base_link -> omni_camera as a static transform. */
class OdometryPublisher {
public:
    /** Throws StsBadArg for maxPathPoses < 1. */
    OdometryPublisher(ros::NodeHandle& nh, const RobotFrames& frames, int maxPathPoses);

    /** @brief One estimate at the stamp of its frame: the body-to-odom pose, its covariance in the ROS order
    (toRosCovariance), and the camera-to-body transform (sent once, as static TF). */
    void publishPose(const ros::Time& stamp, const cv::omnieval::StampedPose& bodyToOdom,
                     const RosCovariance& covariance, const cv::omnieval::StampedPose& cameraToBody);
    /** @brief The map in the odom frame. */
    void publishCloud(const std::vector<cv::Point3f>& points, const ros::Time& stamp);
    /** @brief Whether anyone listens to the map (converting it is then worth it). */
    bool cloudWanted() const { return cloud_.getNumSubscribers() > 0; }
    /** @brief The filtered IMU sample, in the base frame. */
    void publishFilteredImu(const cv::omnidata::ImuSample& sample);

    size_t posesPublished() const { return poses_; }

private:
    RobotFrames frames_;
    size_t maxPath_;
    ros::Publisher odom_, pose_, path_, cloud_, imu_;
    tf2_ros::TransformBroadcaster tf_;
    tf2_ros::StaticTransformBroadcaster staticTf_;
    nav_msgs::Path pathMsg_;
    bool cameraSent_ = false;
    size_t poses_ = 0;
};

}  // namespace ros_bridge
}  // namespace rv

#endif
