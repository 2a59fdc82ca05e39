// Conversions between the public OpenCV types and PCL clouds. Include only from the PCL .cpp files
// (pcl_io.cpp, pcl_perception.cpp) so PCL's slow headers are compiled as rarely as possible.
#ifndef OPENCV_SECPERC_PCL_CONVERT_HPP
#define OPENCV_SECPERC_PCL_CONVERT_HPP

#include "precomp.hpp"
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace cv {
namespace secperc {
namespace detail {

/** Organized (or 1 x N) PointXYZRGB cloud from points + colour (colour may be empty: black). */
inline pcl::PointCloud<pcl::PointXYZRGB>::Ptr toPcl(const cv::Mat& points, const cv::Mat& colour) {
    pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZRGB>);
    cloud->width = points.cols;
    cloud->height = points.rows;
    cloud->is_dense = false;
    cloud->points.resize((size_t)points.total());
    for (int v = 0; v < points.rows; ++v) {
        const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
        const cv::Vec3b* c = colour.empty() ? nullptr : colour.ptr<cv::Vec3b>(v);
        for (int u = 0; u < points.cols; ++u) {
            pcl::PointXYZRGB& q = (*cloud)[(size_t)v * points.cols + u];
            q.x = p[u][0];
            q.y = p[u][1];
            q.z = p[u][2];
            q.b = c ? c[u][0] : 0;
            q.g = c ? c[u][1] : 0;
            q.r = c ? c[u][2] : 0;
        }
    }
    return cloud;
}

inline cv::Vec3b colourOf(const pcl::PointXYZRGB& q) { return cv::Vec3b(q.b, q.g, q.r); }
inline cv::Vec3b colourOf(const pcl::PointXYZ&) { return cv::Vec3b(0, 0, 0); }

/** Points and colour from a PCL cloud (organized keeps its rows; unorganized gives 1 x N). */
template <typename PointT>
void fromPcl(const pcl::PointCloud<PointT>& cloud, cv::Mat& points, cv::Mat& colour) {
    int rows = cloud.height > 1 ? (int)cloud.height : 1;
    int cols = cloud.height > 1 ? (int)cloud.width : (int)cloud.size();
    points.create(rows, cols, CV_32FC3);
    colour = cv::Mat::zeros(rows, cols, CV_8UC3);
    for (int i = 0; i < rows * cols; ++i) {
        const PointT& q = cloud[(size_t)i];
        points.at<cv::Vec3f>(i / cols, i % cols) = cv::Vec3f(q.x, q.y, q.z);
        colour.at<cv::Vec3b>(i / cols, i % cols) = colourOf(q);
    }
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
