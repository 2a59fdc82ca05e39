// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/image_conversion.hpp"

#include <sensor_msgs/image_encodings.h>

namespace rv {
namespace ros_bridge {

namespace {
// Far beyond any omni camera; guards step * height against overflow from a corrupt header.
const uint32_t kMaxSide = 1u << 15;

/** The cv::Mat type of an encoding toImageMsgAs writes, -1 for others. */
int encodingType(const std::string& encoding) {
    namespace enc = sensor_msgs::image_encodings;
    if (encoding == enc::MONO8) return CV_8UC1;
    if (encoding == enc::BGR8) return CV_8UC3;
    if (encoding == enc::TYPE_16UC1) return CV_16UC1;
    if (encoding == enc::TYPE_32FC1) return CV_32FC1;
    return -1;
}
}  // namespace

sensor_msgs::Image toImageMsgAs(const cv::Mat& image, const std::string& encoding, const ros::Time& stamp,
                                const std::string& frameId) {
    if (image.empty()) CV_Error(cv::Error::StsBadArg, "toImageMsg: image is empty");
    if (image.type() != encodingType(encoding))
        CV_Error(cv::Error::StsUnsupportedFormat, cv::format("toImageMsg: image type %s does not match encoding %s",
                                                             cv::typeToString(image.type()).c_str(), encoding.c_str()));
    sensor_msgs::Image msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = frameId;
    msg.height = (uint32_t)image.rows;
    msg.width = (uint32_t)image.cols;
    msg.encoding = encoding;
    msg.is_bigendian = 0;
    msg.step = (uint32_t)(msg.width * image.elemSize());
    msg.data.resize((size_t)msg.step * msg.height);
    cv::Mat packed(image.rows, image.cols, image.type(), msg.data.data(), msg.step);
    image.copyTo(packed);
    return msg;
}

sensor_msgs::Image toImageMsg(const cv::Mat& mono8, const ros::Time& stamp, const std::string& frameId) {
    return toImageMsgAs(mono8, sensor_msgs::image_encodings::MONO8, stamp, frameId);
}

cv::Mat imagePixels(const sensor_msgs::Image& msg, int type) {
    if (msg.width == 0 || msg.height == 0 || msg.width > kMaxSide || msg.height > kMaxSide)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: size %ux%u is outside [1, %u]", msg.width, msg.height, kMaxSide));
    const size_t row = (size_t)msg.width * CV_ELEM_SIZE(type);
    if (msg.step < row)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: step %u is smaller than a row of %zu bytes", msg.step, row));
    const size_t expected = (size_t)msg.step * msg.height;
    if (msg.data.size() != expected)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("image message: data has %zu bytes, step * height = %zu", msg.data.size(), expected));
    if (msg.is_bigendian && CV_ELEM_SIZE1(type) > 1)
        CV_Error(cv::Error::StsBadArg, "image message: big-endian " + msg.encoding + " is not supported");
    const cv::Mat view((int)msg.height, (int)msg.width, type, const_cast<uint8_t*>(msg.data.data()), msg.step);
    return view.clone();
}

cv::Mat fromImageMsg(const sensor_msgs::Image& msg) {
    if (msg.encoding != sensor_msgs::image_encodings::MONO8)
        CV_Error(cv::Error::StsBadArg, cv::format("image message: encoding '%s' is not mono8", msg.encoding.c_str()));
    return imagePixels(msg, CV_8UC1);
}

}  // namespace ros_bridge
}  // namespace rv
