// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Pose + covariance -> nav_msgs/Odometry, geometry_msgs/PoseWithCovarianceStamped, TF; and back (for tests).
#ifndef RV_ROS_POSE_CONVERSION_HPP
#define RV_ROS_POSE_CONVERSION_HPP

#include "opencv2/omnieval/trajectory.hpp"
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

namespace rv {
namespace ros_bridge {

/** Row-major 6x6 pose covariance in the ROS order: x y z, then rotation about x y z, all in the parent frame. */
typedef boost::array<double, 36> RosCovariance;

/** @brief ROS pose covariance of ours, whose order is rotation first (about the axes of a local frame, rad) then
position (world frame): the blocks are swapped and the rotation block is expressed in the world frame
(R S R^T, R = local-to-world rotation) like the position. Throws StsBadArg for a non-finite entry. */
RosCovariance toRosCovariance(const cv::Matx66d& rotationFirstLocalCov, const cv::Matx33d& localToWorld);

/** @brief geometry_msgs/Pose of a pose (position, orientation as x y z w with w >= 0). */
geometry_msgs::Pose toPoseMsg(const cv::omnieval::StampedPose& pose);

/** @brief nav_msgs/Odometry: header.frame_id = frameId, child_frame_id = childFrameId, stamp = pose.t, the pose
and covariance (see toRosCovariance); twist left at zero with covariance[0] = -1 (not estimated). Throws
StsBadArg for a non-finite pose. */
nav_msgs::Odometry toOdometryMsg(const cv::omnieval::StampedPose& pose, const RosCovariance& covariance,
                                 const std::string& frameId, const std::string& childFrameId);

/** @brief The same pose and covariance as PoseWithCovarianceStamped. */
geometry_msgs::PoseWithCovarianceStamped toPoseWithCovarianceMsg(const cv::omnieval::StampedPose& pose,
                                                                 const RosCovariance& covariance,
                                                                 const std::string& frameId);

/** @brief TF parent -> child of a child-to-parent pose, stamp = pose.t. Throws StsBadArg for a non-finite pose. */
geometry_msgs::TransformStamped toTransformMsg(const cv::omnieval::StampedPose& childToParent,
                                               const std::string& parentFrame, const std::string& childFrame);

/** @brief The pose of an Odometry message (t = stamp; quaternion normalised). Throws StsBadArg for a
non-finite or zero quaternion or a non-finite position. */
cv::omnieval::StampedPose fromOdometryMsg(const nav_msgs::Odometry& msg);

}  // namespace ros_bridge
}  // namespace rv

#endif
