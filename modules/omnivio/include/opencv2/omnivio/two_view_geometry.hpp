// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_TWO_VIEW_GEOMETRY_HPP
#define OPENCV_OMNIVIO_TWO_VIEW_GEOMETRY_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Result of estimateRelativePose(). */
struct CV_EXPORTS RelativePose {
    Matx33d R_12 = Matx33d::eye();  //!< rotation of camera 2 into camera 1 (x1 = R_12 x2 + t_12)
    Vec3d t_12;                     //!< position of camera 2 in camera 1, unit length
    std::vector<uchar> inliers;     //!< one flag per correspondence
    int inlierCount = 0;            //!< number of inliers
};

/** @brief Relative pose of two central cameras from corresponding unit bearing vectors, robust to outliers.

Bearings (not x/z-normalised points) keep omnidirectional rays beyond 90 degrees valid. RANSAC over the
5-point solver of Stewenius (OpenGV), deterministic seed, then a non-linear refinement on all inliers. An
inlier's error is 1 - cos of the angle between the bearing and the epipolar-consistent ray.
@param bearings1 unit bearings in camera 1.
@param bearings2 corresponding unit bearings in camera 2 (same size, >= 8).
@param thresholdRad angular inlier threshold (radians, > 0).
@param maxIterations RANSAC iterations (>= 1).
@param result output.
@param refine false: the RANSAC model and its inliers without the refinement (which costs several times the
RANSAC; refineRelativePose() adds it later, e.g. only once a cheap test on the RANSAC model has passed).
@return false if fewer than 8 inliers were found (result then holds the best attempt).
Throws StsBadArg for size mismatch, fewer than 8 correspondences, non-unit or non-finite bearings, bad threshold. */
CV_EXPORTS bool estimateRelativePose(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2,
                                     double thresholdRad, int maxIterations, RelativePose& result, bool refine = true);

/** @brief The non-linear refinement of estimateRelativePose() (Levenberg-Marquardt on the epipolar errors of
result's inliers, OpenGV), started at result, then the inliers re-classified with thresholdRad.
Same input checks as estimateRelativePose(); also StsBadArg if result.inliers does not have one flag per
correspondence. @return false if fewer than 8 inliers remain. */
CV_EXPORTS bool refineRelativePose(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2,
                                   double thresholdRad, RelativePose& result);

/** @brief How well a rotation alone explains corresponding bearings: the median angle between bearings1[i] and
R bearings2[i] for the rotation R that best aligns them (Kabsch: R = U V^T from the SVD of sum b1 b2^T, refitted
once on the half of the pairs it fits best, so outliers do not hold it off).
Near zero while the camera has only rotated; a translation moves omni rays in an expansion-contraction pattern
no rotation absorbs. The odometry's initialisation skips the relative-pose RANSAC while this is far below the
parallax it waits for. Throws StsBadArg for a size mismatch, fewer than 3 pairs, or non-unit bearings.
@param rotation if given, receives R (x1 = R x2).
@return the median angle in radians. */
CV_EXPORTS double rotationOnlyResidual(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2,
                                       Matx33d* rotation = nullptr);

/** @brief Triangulates one point seen along bearing b1 from camera 1 (at the origin, identity) and along b2 from
camera 2 (x1 = R_12 x2 + t_12) by the midpoint of the closest points of the two rays.
@param depth1 output distance of the point from camera 1 along b1.
@param parallaxRad output angle between the two rays at the point.
@return false if the rays are (nearly) parallel or the point lies behind either camera. */
CV_EXPORTS bool triangulateMidpoint(const Vec3d& b1, const Vec3d& b2, const Matx33d& R_12, const Vec3d& t_12,
                                    double& depth1, double& parallaxRad);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
