// The hand as a capsule of known radius fitted to its seen points, so that its contacts are measured to the
// whole gripper, also to the side the camera does not see (a hand pushing an object away from the camera).
#ifndef OPENCV_SECPERC_HAND_MODEL_HPP
#define OPENCV_SECPERC_HAND_MODEL_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** A capsule: the points within @p radius of the segment from @p a to @p b. */
struct CV_EXPORTS Capsule {
    cv::Vec3d a;        //!< one end of the axis segment
    cv::Vec3d b;        //!< the other end (equal to a for a sphere)
    double radius = 0;  //!< radius, metres
    /** Distance from @p p to the capsule's surface (negative inside). */
    double distance(const cv::Vec3d& p) const;
};

/** Fits a capsule of known @p radius to @p points seen on its surface (one view, camera at the origin, as
depthToPoints() gives them): the axis direction is the points' principal axis, its position the centre of
the circle of that radius through the points projected across the axis (fixed-radius circle fit, started
behind the points as seen from the camera), and the axis ends the points' extent along it less the radius
(the hemispherical caps). CV_Error(StsBadArg) naming the argument if @p points has fewer than 10 points,
a non-finite point, or @p radius is not positive and finite. */
CV_EXPORTS Capsule fitCapsule(const std::vector<cv::Vec3f>& points, double radius);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
