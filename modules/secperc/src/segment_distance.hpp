// Closest pair of two point sets, exact up to a margin, on a uniform cell grid (shared by segmentDistance()
// and the per-frame pipeline, which only needs distances up to the touching release threshold).
#ifndef OPENCV_SECPERC_SEGMENT_DISTANCE_HPP
#define OPENCV_SECPERC_SEGMENT_DISTANCE_HPP

#include "precomp.hpp"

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

/** The closest pair found by closestWithin(). */
struct ClosestPair {
    double distance = std::numeric_limits<double>::infinity();  //!< infinity: farther apart than the margin
    double depth = 0;                                           //!< mean z of the two points of the pair
};

/** The exact closest pair of @p a (bounds @p boxA) and @p b (bounds @p boxB) if it is at most @p margin
    apart, else distance = infinity. Only the points within margin of the other set's box are looked at; they
    are bucketed in cells of at least margin, so each query visits its 27 neighbouring cells. */
ClosestPair closestWithin(const std::vector<cv::Vec3f>& a, const Bounds& boxA, const std::vector<cv::Vec3f>& b,
                          const Bounds& boxB, double margin);

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
