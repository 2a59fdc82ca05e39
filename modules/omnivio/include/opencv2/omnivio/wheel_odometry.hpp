// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_WHEEL_ODOMETRY_HPP
#define OPENCV_OMNIVIO_WHEEL_ODOMETRY_HPP

#include "opencv2/omnidata/wheels.hpp"
#include "opencv2/omnieval/trajectory.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Options of the wheel-odometry fusion (fuseWheelSpeeds, wheelVelocityMeasurement) and of the
dead-reckoning baseline (WheelOdometry). validate() names the first bad field. */
struct CV_EXPORTS WheelFusionOptions {
    double trackWidth = 0.30;        //!< distance between the wheel contacts (m, > 0)
    double forwardSigma = 0.02;      //!< sigma of the forward speed from the wheels (m/s, > 0) ...
    double forwardSlipSigma = 0.05;  //!< ... plus this fraction of the speed (unmodelled slip, >= 0)
    double lateralSigma = 0.05;   //!< sigma of the zero lateral body velocity (m/s, > 0): the non-holonomic constraint
    double verticalSigma = 0.02;  //!< sigma of the zero vertical body velocity (m/s, > 0)
    bool planar = true;           //!< also hold the body at the height it started at (flat ground)
    double heightSigma = 0.02;    //!< sigma of that height (m, > 0)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief The wheel measurement of the error-state EKF (ImuEkf's public error state, 16 columns).

Rows 0-2: the body velocity in the body frame, z = (forward speed (left + right) / 2, 0, 0), prediction
R_WB^T v_W; with R_WB = R_est Exp(dtheta): H_dv = R_est^T, H_dtheta = [R_est^T v_est]_x. The body frame must
have x forward and z up above the axle centre (the IMU mounted on the axle's vertical line, so the yaw rate
adds no velocity there). Row 3 (planar only): the body height p_z = 0 (the EKF's start is the origin).
R is diagonal: forwardSigma + forwardSlipSigma |v|, lateralSigma, verticalSigma, heightSigma (squared).
Throws StsBadArg for a non-finite sample.
@param state the EKF state the measurement is linearised at.
@param sample the wheel rim speeds.
@param options noise and geometry.
@param residual output m x 1 CV_64F (z - h(x)).
@param H output m x 16 CV_64F.
@param R output m x m CV_64F. */
CV_EXPORTS void wheelVelocityMeasurement(const ImuEkfState& state, const omnidata::WheelSample& sample,
                                         const WheelFusionOptions& options, Mat& residual, Mat& H, Mat& R);

/** @brief Fuses one wheel sample into an ImuEkf at its current time (wheelVelocityMeasurement + ImuEkf::update).
@return false if the EKF's chi-square gate rejected it. Throws StsError if the EKF is not initialised. */
CV_EXPORTS bool fuseWheelSpeeds(ImuEkf& ekf, const omnidata::WheelSample& sample, const WheelFusionOptions& options);

/** @brief Dead reckoning from the wheels alone (the baseline of the WheelPi table): unicycle kinematics with
v = (left + right) / 2 and omega = (right - left) / trackWidth, each sample's speeds held over the interval
that ends at its time (the encoder's counting interval) and integrated exactly along the arc.

The pose starts at the origin with yaw 0 at the first sample, or at the pose given to reset(). */
class CV_EXPORTS WheelOdometry {
public:
    /** @brief Validates the options (only trackWidth is used). */
    explicit WheelOdometry(const WheelFusionOptions& options = WheelFusionOptions());

    /** @brief Starts again at (x, y, yaw) at time t (all finite, StsBadArg otherwise). */
    void reset(double t, const Vec3d& planarPose);
    /** @brief Integrates a sample. Times must increase strictly and speeds be finite (StsBadArg naming the value). */
    void feed(const omnidata::WheelSample& sample);

    /** @brief True after the first sample (or reset()). */
    bool started() const { return started_; }
    /** @brief Time of the last sample. */
    double time() const { return t_; }
    /** @brief (x, y, yaw) in the odometry frame. */
    Vec3d planarPose() const { return pose_; }
    /** @brief Forward speed and yaw rate of the last sample. */
    Vec2d rates() const { return rates_; }
    /** @brief Body pose at height bodyHeight (roll and pitch zero). */
    omnieval::StampedPose bodyPose(double bodyHeight = 0) const;
    /** @brief Distance driven (m, sum of |v| dt). */
    double distance() const { return distance_; }

private:
    WheelFusionOptions options_;
    bool started_ = false;
    double t_ = 0, distance_ = 0;
    Vec3d pose_;
    Vec2d rates_;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
