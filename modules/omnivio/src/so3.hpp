// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The SO(3) helpers of the estimator in one place (issue #16): hat operator, exp and log maps, the right
// Jacobian, on Eigen types for the EKF and the Ceres residuals; the cv::Matx log map (accurate for the small
// rotations of rates, shared with the simulator) comes from omnieval/rotation.hpp.
#ifndef OPENCV_OMNIVIO_SO3_HPP
#define OPENCV_OMNIVIO_SO3_HPP

#include "opencv2/omnieval/rotation.hpp"
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace cv {
namespace omnivio {
namespace detail {

/** OpenCV <-> Eigen for the small fixed-size types the estimator's Eigen code exchanges with its cv:: API. */
inline Eigen::Vector3d toEigen(const Vec3d& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
inline Vec3d toCv(const Eigen::Vector3d& v) { return Vec3d(v.x(), v.y(), v.z()); }
inline Eigen::Matrix3d toEigen(const Matx33d& m) {
    Eigen::Matrix3d e;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e(r, c) = m(r, c);
    return e;
}

using omnieval::logSO3;  // cv::Matx33d -> rotation vector

inline double deg2rad(double degrees) { return degrees * CV_PI / 180.0; }

/** Hat operator: skew(w) v = w x v. */
inline Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
    Eigen::Matrix3d S;
    S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return S;
}

/** The same hat operator on cv::Matx, for the measurement Jacobians built on OpenCV types. */
inline Matx33d skew(const Vec3d& w) { return Matx33d(0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0); }

/** Exp map of SO(3) as a rotation matrix (first order below 1e-12 rad). */
inline Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/** Exp map of SO(3) as a unit quaternion (first order below 1e-12 rad). */
inline Eigen::Quaterniond expQuat(const Eigen::Vector3d& w) {
    const double theta = w.norm();
    if (theta < 1e-12) return Eigen::Quaterniond(1, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
    const Eigen::Vector3d axis = w / theta;
    return Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis));
}

/** Log map of SO(3) (angle-axis; for the EKF's residuals). */
inline Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

/** Right Jacobian of SO(3): Exp(w + dw) ~ Exp(w) Exp(Jr(w) dw). */
inline Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& w) {
    const double a = w.norm();
    const Eigen::Matrix3d W = skew(w);
    if (a < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * W;
    return Eigen::Matrix3d::Identity() - (1 - std::cos(a)) / (a * a) * W + (a - std::sin(a)) / (a * a * a) * W * W;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
