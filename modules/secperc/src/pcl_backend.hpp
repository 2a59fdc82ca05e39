// The PCL-backed kernels behind the public classes, declared with OpenCV types only. Implemented in
// pcl_perception.cpp, the one translation unit (with pcl_io.cpp) that compiles PCL's slow headers.
#ifndef OPENCV_SECPERC_PCL_BACKEND_HPP
#define OPENCV_SECPERC_PCL_BACKEND_HPP

#include "precomp.hpp"
#include <memory>

namespace cv {
namespace secperc {
namespace detail {

/** RANSAC plane (PCL SACSegmentation) of @p points; returns n.x + d = 0 with n towards the origin
    (the camera) and the RANSAC inlier count. */
cv::Vec4d ransacPlane(const std::vector<cv::Vec3f>& points, double threshold, int iterations, int& inliers);

/** Supervoxels + LCCP on an unorganized set of points; label per point (0 = not in a segment), after
    splitting LCCP segments across adjacent supervoxels of different chromaticity. */
std::vector<int> lccpLabels(const std::vector<cv::Vec3f>& points, const std::vector<cv::Vec3b>& colours,
                            const SegmentationParams& params);

/** Nearest-neighbour queries on a fixed point set (PCL KdTreeFLANN). */
class NearestNeighbours {
public:
    explicit NearestNeighbours(const std::vector<cv::Vec3f>& points);
    ~NearestNeighbours();
    /** Distance from @p q to the nearest point of the set; @p index receives that point. */
    double nearest(const cv::Vec3f& q, int* index = nullptr) const;
    /** Indices of the @p k nearest points of the set to @p q. */
    std::vector<int> knn(const cv::Vec3f& q, int k) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/** Surface normals of @p points from their @p k nearest neighbours (PCL NormalEstimation), flipped
    towards @p viewpoint as PCL does. */
std::vector<cv::Vec3f> estimateNormals(const std::vector<cv::Vec3f>& points, int k, const cv::Vec3f& viewpoint);

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
