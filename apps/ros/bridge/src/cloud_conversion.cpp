// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/cloud_conversion.hpp"

#include <cmath>
#include <cstring>

namespace rv {
namespace ros_bridge {

namespace {
uint32_t datatypeSize(uint8_t datatype) {
    switch (datatype) {
        case sensor_msgs::PointField::INT8:
        case sensor_msgs::PointField::UINT8:
            return 1;
        case sensor_msgs::PointField::INT16:
        case sensor_msgs::PointField::UINT16:
            return 2;
        case sensor_msgs::PointField::FLOAT64:
            return 8;
        default:
            return 4;
    }
}
}  // namespace

sensor_msgs::PointField floatPointField(const char* name, uint32_t offset) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    return f;
}

const sensor_msgs::PointField* findPointField(const sensor_msgs::PointCloud2& msg, const char* name) {
    for (const sensor_msgs::PointField& f : msg.fields) {
        if (f.name != name) continue;
        if ((uint64_t)f.offset + datatypeSize(f.datatype) > msg.point_step)
            CV_Error(cv::Error::StsBadArg,
                     cv::format("point cloud message: field %s at offset %u does not fit point_step %u", name, f.offset,
                                msg.point_step));
        return &f;
    }
    return nullptr;
}

uint32_t floatFieldOffset(const sensor_msgs::PointCloud2& msg, const char* name) {
    const sensor_msgs::PointField* f = findPointField(msg, name);
    if (!f) CV_Error(cv::Error::StsBadArg, cv::format("point cloud message: no field %s", name));
    if (f->datatype != sensor_msgs::PointField::FLOAT32)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("point cloud message: field %s has datatype %d, not FLOAT32", name, f->datatype));
    return f->offset;
}

void checkPointCloudLayout(const sensor_msgs::PointCloud2& msg) {
    if (msg.is_bigendian) CV_Error(cv::Error::StsBadArg, "point cloud message: big-endian data is not supported");
    if ((uint64_t)msg.row_step * msg.height != msg.data.size() || (uint64_t)msg.point_step * msg.width > msg.row_step)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("point cloud message: %zu data bytes do not match %u rows of %u bytes "
                            "(%u points of %u bytes)",
                            msg.data.size(), msg.height, msg.row_step, msg.width, msg.point_step));
}

sensor_msgs::PointCloud2 toPointCloud2Msg(const std::vector<cv::Point3f>& points, const ros::Time& stamp,
                                          const std::string& frameId) {
    sensor_msgs::PointCloud2 msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = frameId;
    msg.fields = {floatPointField("x", 0), floatPointField("y", 4), floatPointField("z", 8)};
    msg.point_step = 3 * sizeof(float);
    msg.is_bigendian = false;
    msg.is_dense = true;
    msg.height = 1;
    msg.data.resize(points.size() * msg.point_step);
    uint32_t n = 0;
    for (const cv::Point3f& p : points) {
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
        const float xyz[3] = {p.x, p.y, p.z};
        std::memcpy(&msg.data[(size_t)n * msg.point_step], xyz, sizeof(xyz));
        ++n;
    }
    msg.width = n;
    msg.row_step = n * msg.point_step;
    msg.data.resize(msg.row_step);
    return msg;
}

std::vector<cv::Point3f> fromPointCloud2Msg(const sensor_msgs::PointCloud2& msg) {
    if (msg.is_bigendian) CV_Error(cv::Error::StsBadArg, "point cloud message: big-endian data is not supported");
    const uint32_t ox = floatFieldOffset(msg, "x"), oy = floatFieldOffset(msg, "y"), oz = floatFieldOffset(msg, "z");
    checkPointCloudLayout(msg);
    std::vector<cv::Point3f> points;
    points.reserve((size_t)msg.width * msg.height);
    for (uint32_t r = 0; r < msg.height; ++r)
        for (uint32_t c = 0; c < msg.width; ++c) {
            const uint8_t* p = &msg.data[(size_t)r * msg.row_step + (size_t)c * msg.point_step];
            cv::Point3f q;
            std::memcpy(&q.x, p + ox, sizeof(float));
            std::memcpy(&q.y, p + oy, sizeof(float));
            std::memcpy(&q.z, p + oz, sizeof(float));
            points.push_back(q);
        }
    return points;
}

}  // namespace ros_bridge
}  // namespace rv
