// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/rgbd_conversion.hpp"

#include "rv_ros/cloud_conversion.hpp"
#include "rv_ros/image_conversion.hpp"

#include <opencv2/imgproc.hpp>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rv {
namespace ros_bridge {

namespace {

const uint32_t kMaxCloudSide = 8192;  // far beyond any RGB-D sensor; guards the size arithmetic

/** Checks an organized cloud's size and buffer. */
void checkOrganized(const sensor_msgs::PointCloud2& msg) {
    if (msg.height < 2)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("point cloud message: height %u: not an organized cloud (the arm needs the image grid)",
                            msg.height));
    if (msg.width == 0 || msg.width > kMaxCloudSide || msg.height > kMaxCloudSide)
        CV_Error(cv::Error::StsBadArg, cv::format("point cloud message: size %ux%u is outside [1, %u]", msg.width,
                                                  msg.height, kMaxCloudSide));
    checkPointCloudLayout(msg);
}

/** The offset of a 4-byte field called @p name (or @p alias) of one of the types @p a, @p b. */
uint32_t fourByteField(const sensor_msgs::PointCloud2& msg, const char* name, const char* alias, uint8_t a, uint8_t b) {
    const sensor_msgs::PointField* f = findPointField(msg, name);
    if (!f && alias) f = findPointField(msg, alias);
    if (!f) CV_Error(cv::Error::StsBadArg, cv::format("point cloud message: no field %s", name));
    if (f->datatype != a && f->datatype != b)
        CV_Error(cv::Error::StsBadArg, cv::format("point cloud message: field %s has datatype %d, not %d or %d",
                                                  f->name.c_str(), f->datatype, a, b));
    return f->offset;
}

const uint8_t* pointAt(const sensor_msgs::PointCloud2& msg, int r, int c) {
    return &msg.data[(size_t)r * msg.row_step + (size_t)c * msg.point_step];
}

}  // namespace

sensor_msgs::PointCloud2 toRgbdCloudMsg(const cv::secperc::RgbdFrame& frame, const cv::Mat& labels,
                                        const ros::Time& stamp, const std::string& frameId) {
    cv::secperc::checkOrganizedFrame(frame, "toRgbdCloudMsg: frame");
    if (frame.colour.empty()) CV_Error(cv::Error::StsBadArg, "toRgbdCloudMsg: the frame has no colour image");
    const bool withLabels = !labels.empty();
    if (withLabels && (labels.type() != CV_32SC1 || labels.size() != frame.points.size()))
        CV_Error(cv::Error::StsBadArg, "toRgbdCloudMsg: labels must be CV_32SC1 of the frame's size");
    sensor_msgs::PointCloud2 msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = frameId;
    msg.fields = {floatPointField("x", 0), floatPointField("y", 4), floatPointField("z", 8),
                  floatPointField("rgb", 12)};
    if (withLabels) {
        sensor_msgs::PointField label;
        label.name = "label";
        label.offset = 16;
        label.datatype = sensor_msgs::PointField::UINT32;
        label.count = 1;
        msg.fields.push_back(label);
    }
    msg.point_step = withLabels ? 20 : 16;
    msg.height = (uint32_t)frame.points.rows;
    msg.width = (uint32_t)frame.points.cols;
    msg.row_step = msg.width * msg.point_step;
    msg.is_bigendian = false;
    msg.is_dense = false;
    msg.data.assign((size_t)msg.row_step * msg.height, 0);
    for (int r = 0; r < frame.points.rows; ++r)
        for (int c = 0; c < frame.points.cols; ++c) {
            uint8_t* p = &msg.data[(size_t)r * msg.row_step + (size_t)c * msg.point_step];
            std::memcpy(p, &frame.points.at<cv::Vec3f>(r, c)[0], 3 * sizeof(float));
            const cv::Vec3b bgr = frame.colour.at<cv::Vec3b>(r, c);
            const uint8_t packed[4] = {bgr[0], bgr[1], bgr[2], 0};  // little-endian 0x00RRGGBB
            std::memcpy(p + 12, packed, 4);
            if (withLabels) {
                const uint32_t l = (uint32_t)std::max(0, labels.at<int>(r, c));
                std::memcpy(p + 16, &l, 4);
            }
        }
    return msg;
}

cv::secperc::RgbdFrame fromRgbdCloudMsg(const sensor_msgs::PointCloud2& msg) {
    checkOrganized(msg);
    const uint32_t ox = floatFieldOffset(msg, "x"), oy = floatFieldOffset(msg, "y"), oz = floatFieldOffset(msg, "z");
    const uint32_t orgb =
        fourByteField(msg, "rgb", "rgba", sensor_msgs::PointField::FLOAT32, sensor_msgs::PointField::UINT32);
    cv::secperc::RgbdFrame f;
    f.points.create((int)msg.height, (int)msg.width, CV_32FC3);
    f.colour.create((int)msg.height, (int)msg.width, CV_8UC3);
    const float nan = std::nanf("");
    for (int r = 0; r < f.points.rows; ++r)
        for (int c = 0; c < f.points.cols; ++c) {
            const uint8_t* p = pointAt(msg, r, c);
            cv::Vec3f q;
            std::memcpy(&q[0], p + ox, 4);
            std::memcpy(&q[1], p + oy, 4);
            std::memcpy(&q[2], p + oz, 4);
            if (!(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]))) q = cv::Vec3f(nan, nan, nan);
            f.points.at<cv::Vec3f>(r, c) = q;
            f.colour.at<cv::Vec3b>(r, c) = cv::Vec3b(p[orgb], p[orgb + 1], p[orgb + 2]);
        }
    return f;
}

cv::Mat labelsOfCloudMsg(const sensor_msgs::PointCloud2& msg) {
    checkOrganized(msg);
    const uint32_t o =
        fourByteField(msg, "label", nullptr, sensor_msgs::PointField::UINT32, sensor_msgs::PointField::INT32);
    cv::Mat labels((int)msg.height, (int)msg.width, CV_32SC1);
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c) std::memcpy(&labels.at<int>(r, c), pointAt(msg, r, c) + o, 4);
    return labels;
}

cv::Mat fromDepthImageMsg(const sensor_msgs::Image& msg) {
    namespace enc = sensor_msgs::image_encodings;
    if (msg.encoding == enc::TYPE_16UC1) return imagePixels(msg, CV_16UC1);
    if (msg.encoding == enc::TYPE_32FC1) return imagePixels(msg, CV_32FC1);
    CV_Error(cv::Error::StsBadArg,
             cv::format("depth image message: encoding '%s' is not 16UC1 (mm) or 32FC1 (m)", msg.encoding.c_str()));
}

cv::Mat fromColourImageMsg(const sensor_msgs::Image& msg) {
    namespace enc = sensor_msgs::image_encodings;
    if (msg.encoding == enc::BGR8) return imagePixels(msg, CV_8UC3);
    if (msg.encoding != enc::RGB8)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("colour image message: encoding '%s' is not rgb8 or bgr8", msg.encoding.c_str()));
    cv::Mat bgr;
    cv::cvtColor(imagePixels(msg, CV_8UC3), bgr, cv::COLOR_RGB2BGR);
    return bgr;
}

sensor_msgs::CameraInfo toCameraInfoMsg(const cv::secperc::PinholeCamera& camera, const ros::Time& stamp,
                                        const std::string& frameId) {
    camera.validate("toCameraInfoMsg: camera");
    sensor_msgs::CameraInfo msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = frameId;
    msg.width = (uint32_t)camera.width;
    msg.height = (uint32_t)camera.height;
    msg.distortion_model = "plumb_bob";
    msg.D.assign(5, 0.0);
    msg.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
    msg.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    msg.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
    return msg;
}

cv::secperc::PinholeCamera fromCameraInfoMsg(const sensor_msgs::CameraInfo& msg) {
    for (double d : msg.D)
        if (d != 0)
            CV_Error(cv::Error::StsBadArg,
                     "camera info message: D has a non-zero distortion coefficient (the arm "
                     "needs rectified, registered images)");
    if (msg.K[1] != 0 || msg.K[3] != 0 || msg.K[6] != 0 || msg.K[7] != 0 || msg.K[8] != 1)
        CV_Error(cv::Error::StsBadArg, "camera info message: K is not [fx 0 cx; 0 fy cy; 0 0 1]");
    if (msg.binning_x > 1 || msg.binning_y > 1 || msg.roi.width != 0 || msg.roi.height != 0)
        CV_Error(cv::Error::StsBadArg, "camera info message: binning and regions of interest are not supported");
    cv::secperc::PinholeCamera c;
    c.width = (int)std::min<uint32_t>(msg.width, 1u << 20);
    c.height = (int)std::min<uint32_t>(msg.height, 1u << 20);
    c.fx = msg.K[0];
    c.fy = msg.K[4];
    c.cx = msg.K[2];
    c.cy = msg.K[5];
    c.validate("camera info message");
    return c;
}

cv::secperc::RgbdFrame rgbdFromImages(const cv::Mat& depth, const cv::Mat& colourBgr,
                                      const cv::secperc::PinholeCamera& camera) {
    if (depth.size() != colourBgr.size() || depth.cols != camera.width || depth.rows != camera.height)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("RGB-D images: depth %dx%d, colour %dx%d and camera %dx%d must have one size", depth.cols,
                            depth.rows, colourBgr.cols, colourBgr.rows, camera.width, camera.height));
    cv::secperc::RgbdFrame f;
    f.points = cv::secperc::depthToPoints(depth, camera);
    f.colour = colourBgr;
    return f;
}

}  // namespace ros_bridge
}  // namespace rv
