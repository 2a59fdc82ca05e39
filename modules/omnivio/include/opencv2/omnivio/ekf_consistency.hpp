// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_EKF_CONSISTENCY_HPP
#define OPENCV_OMNIVIO_EKF_CONSISTENCY_HPP

#include "opencv2/omnivio/imu_ekf.hpp"

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Normalised estimation error squared (NEES) of an ImuEkf state against the truth, in the filter's own
error-state convention (ImuEkf class description): position error dp = p_true - p_est and velocity error
dv = v_true - v_est in the world, attitude error dtheta = Log(R_est^T R_true) in the body frame. Each value is
e^T P^-1 e with the matching block of the 16x16 covariance; for a consistent filter it is chi-square distributed
with 3 (position, velocity, attitude) or 9 (all three together, with their cross-covariances) degrees of freedom,
so its average over N independent runs lies in omnieval::chiSquareMeanInterval(dof N, N) at 95 % of the times.
The truth must be given in the filter's world frame (its origin and yaw at initialisation). */
struct CV_EXPORTS EkfNees {
    double position = 0;       //!< NEES of dp (3 dof)
    double velocity = 0;       //!< NEES of dv (3 dof)
    double attitude = 0;       //!< NEES of dtheta (3 dof)
    double pose = 0;           //!< NEES of (dp, dv, dtheta) jointly (9 dof)
    double positionError = 0;  //!< |dp| (m), for reading the NEES
    double attitudeError = 0;  //!< |dtheta| (rad)
    double velocityError = 0;  //!< |dv| (m/s)
};

/** @brief The NEES of estimate (with covariance, ImuEkf::state() and ImuEkf::covariance()) against the true body
position, body-to-world rotation and world velocity. Throws StsBadArg naming the argument for non-finite input, a
trueRotation that is not a rotation, or a covariance block that is not symmetric positive definite (e.g. the
position block of a filter initialised with initialPositionSigma 0 before its first propagation step). */
CV_EXPORTS EkfNees ekfNees(const ImuEkfState& estimate, const Matx<double, 16, 16>& covariance,
                           const Vec3d& truePosition, const Matx33d& trueRotation, const Vec3d& trueVelocity);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
