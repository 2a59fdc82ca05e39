// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_WHEEL_CALIBRATION_HPP
#define OPENCV_OMNIVIO_WHEEL_CALIBRATION_HPP

#include "opencv2/omnivio/wheel_odometry.hpp"

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief The wheel calibration the EKF estimates online: true rim speed = scale x reported rim speed, per wheel
(a wrong configured radius, tyre wear, a constant longitudinal slip), and the effective track width. */
struct CV_EXPORTS WheelCalibration {
    double leftScale = 1;     //!< true / reported left rim speed
    double rightScale = 1;    //!< true / reported right rim speed
    double trackWidth = 0.3;  //!< distance between the wheel contacts (m)

    /** @brief The calibration held in an EKF's first three parameter states (WheelCalibrationOptions::addStatesTo);
    throws StsBadArg if the EKF has fewer than three. */
    static WheelCalibration fromEkf(const ImuEkf& ekf);
};

/** @brief Options of the online wheel calibration (wheel-VIO style: the calibration as EKF states, made observable
by the gyro's yaw rate and the VO's or IMU's metric velocity). validate() names the first bad field. */
struct CV_EXPORTS WheelCalibrationOptions {
    bool enabled = true;              //!< estimate the calibration (else the wheels are taken as configured)
    double scaleSigma = 0.05;         //!< prior sigma of each wheel's speed scale (relative, > 0)
    double trackWidthSigma = 0.03;    //!< prior sigma of the track width, relative to the configured one (> 0)
    double scaleRandomWalk = 1e-4;    //!< random walk of each scale per sqrt(s) (>= 0)
    double trackWidthRandomWalk = 0;  //!< random walk of the track width per sqrt(s), metres (>= 0)
    //! sigma of the wheels' yaw rate (right - left) / trackWidth against the gyro (rad/s, > 0): encoder noise and
    //! lateral slip; the gyro's own white noise over the wheel interval is added to it
    double yawRateSigma = 0.02;
    bool useYawRate = true;  //!< fuse the yaw-rate row (off: the track width is not observed)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
    /** @brief Sets ekf's parameter states to (left scale 1, right scale 1, trackWidth) with the prior sigmas and
    random walks above; throws StsBadArg if ekf already has parameter states or trackWidth is not > 0. */
    void addStatesTo(ImuEkfOptions& ekf, double trackWidth) const;
};

/** @brief The wheel measurement with the calibration states: wheelVelocityMeasurement's rows on the corrected rim
speeds (leftScale l, rightScale r), plus (useYawRate, interval > 0) the yaw-rate row

  0 = rightScale r - leftScale l - trackWidth (gyro_z - b_g,z),

the wheels' speed difference against the one the mean body-z gyro reading over the wheel sample's interval
predicts (the body z axis is the axle's vertical; the IMU heading itself stays the gyro's: this row corrects the
gyro bias and the calibration, not the attitude). Written as a speed difference so that the track width's
Jacobian holds the precise gyro rate, not the noisy wheel yaw rate (which biases the track width upwards).
R of that row: trackWidth^2 (yawRateSigma^2 + gyroNoise^2 / interval).
H has 16 + 3 columns: the EKF's public error state, then the three calibration states (left, right, track).
@param state, calibration the EKF state and its calibration states (WheelCalibration::fromEkf).
@param sample the reported rim speeds.
@param gyroMean mean gyro reading over the sample's interval (rad/s, body frame).
@param interval that interval (s); 0: no yaw-rate row.
@param gyroNoise the IMU's gyro noise density (rad/s/sqrt(Hz), ImuNoise::gyroNoise).
@param fusion wheelVelocityMeasurement's noise options; @param options the calibration's.
@param residual, H, R outputs as for wheelVelocityMeasurement.
Throws StsBadArg for a non-finite input, a negative interval or a non-positive calibrated track width. */
CV_EXPORTS void calibratedWheelMeasurement(const ImuEkfState& state, const WheelCalibration& calibration,
                                           const omnidata::WheelSample& sample, const Vec3d& gyroMean, double interval,
                                           double gyroNoise, const WheelFusionOptions& fusion,
                                           const WheelCalibrationOptions& options, Mat& residual, Mat& H, Mat& R);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
