// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_PIPELINE_HPP
#define ROBOVISION_WHEELPI_PIPELINE_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "opencv2/omnivio/wheel_calibration.hpp"
#include "opencv2/omnivio/wheel_odometry.hpp"
#include "wheelpi/standstill.hpp"
#include <memory>
#include <string>

namespace rv {
namespace apps {

/** @brief Which sensors the WheelPi estimator uses (the rows of the WheelPi table). */
enum class WheelPiSensors {
    WHEELS,      //!< dead reckoning from the wheel encoders alone (omnivio::WheelOdometry)
    WHEELS_IMU,  //!< the error-state EKF with the IMU and the wheel measurements, no vision
    VO,          //!< omni visual odometry alone: poses in the VO's own (unknown) scale
    VO_IMU,      //!< visual odometry fused with the IMU in the error-state EKF (metric)
    ALL          //!< VO + IMU + the wheels' body-velocity, non-holonomic and planar constraints in the same EKF
};

/** @brief Parses "wheels", "wheels+imu", "vo", "vo+imu" or "all"; throws StsBadArg naming the value otherwise. */
WheelPiSensors parseWheelPiSensors(const std::string& name);
/** @brief The name parseWheelPiSensors() reads. */
std::string wheelPiSensorsName(WheelPiSensors sensors);

/** @brief The VO / EKF options of a ground robot that starts at rest for a second: the IMU's static initialisation
averages 0.9 s (vo.imuInitSeconds; the quadrotor default 0.05 s) and the gyro bias it finds is trusted to
1e-3 rad/s (vo.ekf.initialGyroBiasSigma; default 0.01), and the VO poses enter the EKF with 10 times their
window covariance (vo.visionCovarianceScale; tuned on the 200 m loop, seed 0: final drift of all three sensors
0.90 m with 10, 1.56 m with 1, 1.65 m with 100). Why the bias sigma: with the wheels the heading is only held by
the gyro (and VO); a bias sigma of 0.01 rad/s let the lateral constraint steer the yaw after the accelerometer
noise, and IMU + wheels ended 34 m off on a drive of the 200 m loop (IMU noise seed 5) instead of 0.42 m.
WheelPiOptions::gyroBiasFromRest (on by default) replaces the 1e-3 by the window mean's own sigma
(restGyroBiasSigma(), 1.8e-4 rad/s for the 'good' IMU over 0.9 s): with 1e-3 the U-turns still pulled the bias
and the heading away (README, "Heading drift"). */
cv::omnivio::OmniVoOptions groundVoOptions();

/** @brief Options of WheelPiPipeline; validate() names the first bad field. */
struct WheelPiOptions {
    WheelPiSensors sensors = WheelPiSensors::ALL;       //!< sensor combination
    cv::omnivio::OmniVoOptions vo = groundVoOptions();  //!< visual odometry and EKF (vo.useImu is set from sensors)
    cv::omnivio::WheelFusionOptions wheels;             //!< wheel geometry and measurement noise
    //! online wheel calibration (per-wheel scales, track width) in the EKF of wheels+imu and all; off by default
    //! (its fixed form was not yet measured on the 200 m loop, see the README)
    cv::omnivio::WheelCalibrationOptions calibration = [] {
        cv::omnivio::WheelCalibrationOptions c;
        c.enabled = false;
        return c;
    }();
    double maxWheelGap = 0.2;  //!< seconds; a longer pause between wheel samples is counted (wheelGaps())
    //! the EKF trusts the gyro bias of its static initialisation to restGyroBiasSigma(vo.ekf.noise,
    //! vo.imuInitSeconds), the sigma of the window's mean, instead of vo.ekf.initialGyroBiasSigma (see the README:
    //! a looser prior lets the turns pull the bias and the heading away)
    bool gyroBiasFromRest = true;
    //! zero-angular-rate (and optionally zero-velocity) updates whenever the wheels and the IMU show a stop
    //! (wheels+imu and all): every stop observes the gyro bias again (README, "Standstill updates")
    StandstillOptions standstill;

    /** @brief Throws StsBadArg naming the first bad field (and the nested options' own checks). */
    void validate() const;
};

/** @brief Sigma (rad/s) of the gyro bias that a static initialisation over `seconds` at rest finds: the mean of
white gyro noise of density noise.gyroNoise over the window, plus the bias walk during it,
sqrt(gyroNoise^2 / seconds + gyroBiasWalk^2 seconds); at least 1e-6. Throws StsBadArg for seconds <= 0 or
negative or non-finite densities. */
double restGyroBiasSigma(const cv::omnidata::ImuNoise& noise, double seconds);

/** @brief Per-frame wall time of the pipeline stages (milliseconds). */
struct WheelPiTiming {
    double voMs = 0;      //!< OmniVisualOdometry::feedImage (features, flow, motion, EKF update)
    double wheelsMs = 0;  //!< wheel fusion since the previous frame (EKF updates or dead reckoning)
    double totalMs = 0;   //!< feedImage() plus the wheel work since the previous frame
};

/** @brief What the pipeline estimates after a frame. */
struct WheelPiEstimate {
    double t = 0;                      //!< frame time (s)
    bool valid = false;                //!< pose holds an estimate
    cv::omnieval::StampedPose camera;  //!< camera-to-odometry-frame pose (metres; VO units for WheelPiSensors::VO)
    cv::omnieval::StampedPose body;    //!< body (IMU, axle centre) pose in the odometry frame
    cv::Vec3d velocity;                //!< body velocity in the odometry frame (m/s; 0 if unknown)
    cv::Matx66d covariance;            //!< camera rotation (rad^2, camera frame) then position; zero if unknown
    std::string state;                 //!< "initializing", "tracking", "lost", "dead-reckoning", "no-wheels"
    std::string events;                //!< the VO's events of the frame and the pipeline's notes
    WheelPiTiming timing;              //!< stage timing
};

/** @brief The WheelPi estimator (thesis 2.2.1's wheeled robot with the omni camera and IMU, issue #13): ROS-free,
no file I/O; the file-mode program, the closed-loop simulation and the ROS node all feed it.

The odometry frame: the body's pose at the start (origin, yaw 0; gravity along -z). Inputs, in time order per
stream: feedImu() (body frame, gyro rad/s, specific force m/s^2), feedWheels() (wheel RIM speeds in m/s, i.e.
encoder rad/s times the wheel radius, mean over the counting interval that ends at t, forward positive) and
feedImage() (grey omni frame), which returns the estimate at the frame time. With WheelPiSensors::ALL each
wheel sample is one EKF update at the filter's time (the last IMU sample): forward speed
(left + right) / 2, zero lateral and vertical body velocity, and the planar constraint (see
omnivio::wheelVelocityMeasurement); with the online calibration (WheelPiOptions::calibration.enabled, for
wheels+imu and all) the EKF also estimates both wheels' speed scales and the track width, and every
calibration.yawRateInterval seconds a yaw-rate row compares the mean wheel speeds with the mean gyro reading
(omnivio::calibratedWheelMeasurement, omnivio::wheelYawRateMeasurement). The
heading itself is always the gyro's (the wheels' yaw rate only corrects the gyro bias and the calibration).
Whenever the wheels and the IMU show a stop (WheelPiOptions::standstill, StandstillDetector), every still window
gives a zero-angular-rate row on the gyro bias (zeroRateMeasurement) in the EKF of wheels+imu and all.
Wheel samples before the EKF's static initialisation only feed the dead reckoning. bodyPoseNow() is the freshest estimate for a controller between frames. */
class WheelPiPipeline {
public:
    /** @brief The camera is copied; mask optional (the camera's valid area otherwise). Validates the options. */
    WheelPiPipeline(const cv::omnicam::CameraModel& camera, const WheelPiOptions& options,
                    const cv::Mat& mask = cv::Mat());
    ~WheelPiPipeline();

    /** @brief An IMU sample; ignored unless the sensors include the IMU. Times must increase (StsBadArg). */
    void feedImu(const cv::omnidata::ImuSample& sample);
    /** @brief A wheel reading (rim speeds, m/s). Non-finite values or a time that does not increase: StsBadArg. */
    void feedWheels(double t, double leftSpeed, double rightSpeed);
    /** @brief A frame (CV_8UC1 or CV_8UC3 of the camera's size; times increase; see OmniVisualOdometry). */
    const WheelPiEstimate& feedImage(double t, const cv::Mat& image);

    /** @brief Estimate after the last frame. */
    const WheelPiEstimate& last() const;
    /** @brief The freshest body pose (EKF at the last IMU sample, dead reckoning at the last wheel sample, else the
    last frame's); valid false before any estimate. */
    cv::omnieval::StampedPose bodyPoseNow(bool& valid) const;
    /** @brief Wheel-stream pauses longer than maxWheelGap. */
    int wheelGaps() const;
    /** @brief Wheel samples fused into the EKF, and rejected by its gate. */
    int wheelUpdates() const;
    int wheelRejected() const;
    /** @brief Standstill windows fused into the EKF (zero rate / zero velocity, WheelPiOptions::standstill). */
    int standstillUpdates() const;
    /** @brief The wheel calibration the EKF estimates now; false (calibration untouched) without one (sensors
    wheels, vo, vo+imu, calibration off, or the EKF not initialised yet). */
    bool wheelCalibration(cv::omnivio::WheelCalibration& calibration) const;
    /** @brief The visual odometry (its EKF, cloud); null for WheelPiSensors::WHEELS and WHEELS_IMU. */
    const cv::omnivio::OmniVisualOdometry* visualOdometry() const;
    /** @brief The options. */
    const WheelPiOptions& options() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apps
}  // namespace rv

#endif
