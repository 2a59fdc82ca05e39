// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Robust absolute pose from bearing vectors and known 3-D points (issue #17: the relocalisation after a blackout).
#ifndef OPENCV_OMNIVIO_ABSOLUTE_POSE_HPP
#define OPENCV_OMNIVIO_ABSOLUTE_POSE_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnivio {
namespace detail {

/** A camera pose found from bearing-point correspondences. */
struct AbsolutePose {
    Matx33d R_WC = Matx33d::eye();  //!< camera-to-world rotation
    Vec3d c_W;                      //!< camera centre in the world
    std::vector<uchar> inliers;     //!< 1 for each correspondence within the threshold
    int inlierCount = 0;
    /** 6x6 covariance (rotation in the camera frame, right perturbation, then the centre in the world) of the
        inliers' bearing noise of `sigmaRad` per axis (the Gauss-Newton information inverted). */
    Matx66d covariance;
};

/** P3P (Kneip) RANSAC on unit bearings (any direction: valid beyond 180 degrees of field of view, unlike a
    pinhole PnP) against world points, then a non-linear refinement on the inliers, which are classified again.
    thresholdRad: the angle between a bearing and its point's direction (in (0, pi/2)); sigmaRad: the bearing
    noise for the covariance (> 0). Throws StsBadArg for sizes that differ, fewer than 4 correspondences, a
    bearing that is not a finite unit vector, a point that is not finite, or a bad threshold, sigma or
    iteration count. Returns false without a model with >= 4 inliers. */
CV_EXPORTS bool estimateAbsolutePose(const std::vector<Vec3d>& bearings, const std::vector<Vec3d>& points,
                                     double thresholdRad, double sigmaRad, int maxIterations, AbsolutePose& result);

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
