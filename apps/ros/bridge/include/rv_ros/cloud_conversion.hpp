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

/** @brief The field called @p name of @p msg (nullptr if it has none), after checking that it fits the point_step;
throws StsBadArg naming the field if it does not (a field with count > 1 counts as one value of its type). */
const sensor_msgs::PointField* findPointField(const sensor_msgs::PointCloud2& msg, const char* name);

/** @brief Offset of the float32 field @p name; throws StsBadArg naming the field if it is missing or not FLOAT32. */
uint32_t floatFieldOffset(const sensor_msgs::PointCloud2& msg, const char* name);

/** @brief Checks the buffer of @p msg: little-endian, data size = row_step * height and width * point_step <=
row_step; throws StsBadArg naming what does not agree. */
void checkPointCloudLayout(const sensor_msgs::PointCloud2& msg);

/** @brief A float32 PointField. */
sensor_msgs::PointField floatPointField(const char* name, uint32_t offset);

}  // namespace ros_bridge
}  // namespace rv

#endif
