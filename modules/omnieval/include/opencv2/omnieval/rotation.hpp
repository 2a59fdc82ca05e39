// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_ROTATION_HPP
#define OPENCV_OMNIEVAL_ROTATION_HPP

#include <opencv2/core.hpp>
#include <cmath>

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @brief Rotation vector of the rotation matrix R (the SO(3) log map), accurate for small angles.
cv::Rodrigues returns zero below 1e-5 rad, too coarse for angular rates from finite differences. */
inline Vec3d logSO3(const Matx33d& R) {
    const Vec3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
    const double s = cv::norm(v), c = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1);
    const double theta = std::atan2(s, c);
    if (s < 1e-12) return v;  // theta ~ s; (theta near pi does not occur for the small steps used here)
    return v * (theta / s);
}

//! @}

}  // namespace omnieval
}  // namespace cv

#endif
