// Closest distance of a point set to another held in a k-d tree (shared by segmentDistance() and the
// per-frame pipeline, which builds each segment's tree once per frame).
#ifndef OPENCV_SECPERC_SEGMENT_DISTANCE_HPP
#define OPENCV_SECPERC_SEGMENT_DISTANCE_HPP

#include "pcl_backend.hpp"

namespace cv {
namespace secperc {
namespace detail {

/** Axis-aligned bounds of a point set. */
struct Bounds {
    cv::Vec3f lo, hi;
    explicit Bounds(const std::vector<cv::Vec3f>& pts);
    /** Distance from @p p to the box (0 inside). */
    float distance(const cv::Vec3f& p) const;
    /** Gap between two boxes (0 if they overlap). */
    float gap(const Bounds& o) const;
};

/** Smallest distance from the points of @p a to the set in @p treeB (bounds @p boxB): the points of a
    within @p margin of boxB are queried (every k-th if more than maxQuery). @p depth: z of the closest pair. */
double closestDistance(const std::vector<cv::Vec3f>& a, const NearestNeighbours& treeB, const std::vector<cv::Vec3f>& b,
                       const Bounds& boxB, double margin, int maxQuery, double* depth);

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
