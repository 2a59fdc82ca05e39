// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/image_conversion.hpp"

#include <sensor_msgs/image_encodings.h>

namespace rv {
namespace ros_bridge {

namespace {
// Far beyond any omni camera; guards step * height against overflow from a corrupt header.
const uint32_t kMaxSide = 1u << 15;
}

sensor_msgs::Image toImageMsg(const cv::Mat& mono8, const ros::Time& stamp, const std::string& frameId) {
    if (mono8.empty()) CV_Error(cv::Error::StsBadArg, "toImageMsg: image is empty");
    if (mono8.type() != CV_8UC1)
        CV_Error(cv::Error::StsUnsupportedFormat, cv::format("toImageMsg: image type %s is not CV_8UC1 (mono8)",
                                                             cv::typeToString(mono8.type()).c_str()));
    sensor_msgs::Image msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = frameId;
    msg.height = (uint32_t)mono8.rows;
    msg.width = (uint32_t)mono8.cols;
    msg.encoding = sensor_msgs::image_encodings::MONO8;
    msg.is_bigendian = 0;
    msg.step = msg.width;
    msg.data.resize((size_t)msg.step * msg.height);
    cv::Mat packed(mono8.rows, mono8.cols, CV_8UC1, msg.data.data(), msg.step);
    mono8.copyTo(packed);
    return msg;
}

cv::Mat fromImageMsg(const sensor_msgs::Image& msg) {
    if (msg.encoding != sensor_msgs::image_encodings::MONO8)
        CV_Error(cv::Error::StsBadArg, cv::format("image message: encoding '%s' is not mono8", msg.encoding.c_str()));
    if (msg.width == 0 || msg.height == 0 || msg.width > kMaxSide || msg.height > kMaxSide)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: size %ux%u is outside [1, %u]", msg.width, msg.height, kMaxSide));
    if (msg.step < msg.width)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: step %u is smaller than the width %u", msg.step, msg.width));
    const size_t expected = (size_t)msg.step * msg.height;
    if (msg.data.size() != expected)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: data has %zu bytes, step * height = %zu", msg.data.size(), expected));
    const cv::Mat view((int)msg.height, (int)msg.width, CV_8UC1, const_cast<uint8_t*>(msg.data.data()), msg.step);
    return view.clone();
}

}  // namespace ros_bridge
}  // namespace rv
