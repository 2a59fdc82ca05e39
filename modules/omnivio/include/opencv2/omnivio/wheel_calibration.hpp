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
    bool useYawRate = true;        //!< fuse the yaw-rate row (off: the track width is not observed)
    double yawRateInterval = 0.5;  //!< length of the yaw-rate row's interval of wheel samples (s, > 0)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
    /** @brief Sets ekf's parameter states to (left scale 1, right scale 1, trackWidth) with the prior sigmas and
    random walks above; throws StsBadArg if ekf already has parameter states or trackWidth is not > 0. */
    void addStatesTo(ImuEkfOptions& ekf, double trackWidth) const;
};

/** @brief The wheel measurement with the calibration states: wheelVelocityMeasurement's rows on the corrected rim
speeds (leftScale l, rightScale r); H has 16 + 3 columns: the EKF's public error state, then the three
calibration states (left, right, track; the scales enter the forward row with H = -l/2, -r/2).
@param state the EKF state; @param calibration its calibration states (WheelCalibration::fromEkf).
@param sample the reported rim speeds. @param fusion wheelVelocityMeasurement's noise options.
@param residual, H, R outputs as for wheelVelocityMeasurement.
Throws StsBadArg for a non-finite sample or calibration or a non-positive track width. */
CV_EXPORTS void calibratedWheelMeasurement(const ImuEkfState& state, const WheelCalibration& calibration,
                                           const omnidata::WheelSample& sample, const WheelFusionOptions& fusion,
                                           Mat& residual, Mat& H, Mat& R);

/** @brief The yaw-rate row of the calibration over an interval of wheel samples (preintegrated, as wheel-VIO does):

  0 = rightScale r - leftScale l - trackWidth (gyro_z - b_g,z),

with l, r the MEAN reported rim speeds and gyro_z the mean body-z gyro reading over the interval (the body z axis
is the axle's vertical). The IMU heading stays the gyro's: this row corrects the gyro bias and the calibration,
not the attitude. Why an interval and this form: the encoder noise sits in the regressors of this homogeneous
row; per 20 ms sample it pulled the scales and the track width towards zero together (measured: scales 0.4-0.6
on the 200 m loop), and with the wheels' yaw rate in the track width's Jacobian it biased the track width up
(+9 %); over WheelCalibrationOptions::yawRateInterval the (tick) noise of the means is many times smaller.
R: trackWidth^2 (yawRateSigma^2 + gyroNoise^2 / interval). H: 1 x (16 + 3) as above.
@param state, calibration as for calibratedWheelMeasurement.
@param meanSample the mean rim speeds over the interval (t: its end).
@param gyroMean mean gyro reading over the interval (rad/s, body frame). @param interval its length (s, > 0).
@param gyroNoise the IMU's gyro noise density (rad/s/sqrt(Hz), ImuNoise::gyroNoise).
@param options the calibration's options (yawRateSigma).
@param residual, H, R 1 x 1, 1 x 19, 1 x 1 CV_64F.
Throws StsBadArg for a non-finite input, an interval <= 0 or a non-positive track width. */
CV_EXPORTS void wheelYawRateMeasurement(const ImuEkfState& state, const WheelCalibration& calibration,
                                        const omnidata::WheelSample& meanSample, const Vec3d& gyroMean, double interval,
                                        double gyroNoise, const WheelCalibrationOptions& options, Mat& residual, Mat& H,
                                        Mat& R);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
