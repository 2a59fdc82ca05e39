// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// cv::Mat <-> sensor_msgs/Image for the omni frames (mono8 only).
#ifndef RV_ROS_IMAGE_CONVERSION_HPP
#define RV_ROS_IMAGE_CONVERSION_HPP

#include <opencv2/core.hpp>
#include <sensor_msgs/Image.h>

namespace rv {
namespace ros_bridge {

/** @brief A mono8 sensor_msgs/Image of a CV_8UC1 image (rows copied into a packed buffer, step = width).
Throws StsBadArg for an empty image and StsUnsupportedFormat for another type. */
sensor_msgs::Image toImageMsg(const cv::Mat& mono8, const ros::Time& stamp, const std::string& frameId);

/** @brief The CV_8UC1 image of a mono8 message (a copy, so the message may go away). Throws StsBadArg naming
the field and value for: an encoding other than "mono8", a zero or oversized width/height, a step smaller than
the width, or a data size that is not step * height. Nodes log it as a warning and drop the frame. */
cv::Mat fromImageMsg(const sensor_msgs::Image& msg);

/** @brief A sensor_msgs/Image of @p image with @p encoding, which must be the encoding of its type ("mono8"
CV_8UC1, "bgr8" CV_8UC3, "16UC1" CV_16UC1, "32FC1" CV_32FC1); rows packed, little-endian. Throws StsBadArg for an
empty image and StsUnsupportedFormat for a type that is not the encoding's (or an encoding not in that list). */
sensor_msgs::Image toImageMsgAs(const cv::Mat& image, const std::string& encoding, const ros::Time& stamp,
                                const std::string& frameId);

/** @brief The pixels of @p msg as a cv::Mat of @p type (a copy), checking the geometry only (the caller checks the
encoding): StsBadArg naming the field and value for a zero or oversized width/height, a step smaller than a row,
a data size that is not step * height, or big-endian multi-byte pixels. */
cv::Mat imagePixels(const sensor_msgs::Image& msg, int type);

}  // namespace ros_bridge
}  // namespace rv

#endif
