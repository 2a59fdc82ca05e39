// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Point cloud -> sensor_msgs/PointCloud2 (and back, for tests).
#ifndef RV_ROS_CLOUD_CONVERSION_HPP
#define RV_ROS_CLOUD_CONVERSION_HPP

#include <opencv2/core.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <vector>

namespace rv {
namespace ros_bridge {

/** @brief An unorganised PointCloud2 (height 1, fields float32 x y z, little-endian, dense). Non-finite points
are left out (is_dense holds). An empty cloud gives width 0. */
sensor_msgs::PointCloud2 toPointCloud2Msg(const std::vector<cv::Point3f>& points, const ros::Time& stamp,
                                          const std::string& frameId);

/** @brief The x y z of a PointCloud2 with float32 fields x, y, z (any offsets and point step). Throws StsBadArg
naming what is wrong for missing or non-float32 x/y/z fields, big-endian data, or a data size that is not
row_step * height. */
std::vector<cv::Point3f> fromPointCloud2Msg(const sensor_msgs::PointCloud2& msg);

}  // namespace ros_bridge
}  // namespace rv

#endif
