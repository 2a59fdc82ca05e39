// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_STANDSTILL_HPP
#define ROBOVISION_WHEELPI_STANDSTILL_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnidata/wheels.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"

namespace rv {
namespace apps {

/** @brief Options of the standstill updates (StandstillDetector, zeroRateMeasurement, zeroVelocityMeasurement);
validate() names the first bad field. */
struct StandstillOptions {
    //! fuse the updates at all (wheels+imu and all); the detector needs both the wheels and the IMU
    bool enabled = true;
    //! a wheel sample is still when both |rim speeds| are at most this (m/s); a turning wheel of the simulated
    //! encoder reads at least one tick per sample, 0.015 m/s, and a wheel at rest reads 0
    double wheelSpeed = 1e-3;
    double window = 0.5;  //!< seconds of stillness per update (s, > 0); a longer stop gives one update per window
    //! the IMU is still when the RMS scatter of the gyro about its window mean is at most this (rad/s): a robot
    //! that is carried or shaken with its wheels at rest is not taken as still (a 200 Hz gyro at rest scatters
    //! by sqrt(3 * 200) x its noise density: 0.004 rad/s for the 'good' IMU, 0.021 for the 'cheap' one)
    double maxGyroScatter = 0.05;
    bool zeroRate = true;  //!< zero angular rate: the window's mean gyro reading is the gyro bias
    //! zero velocity: the body velocity is 0 with this sigma (m/s, > 0) per window; 0 switches it off
    double velocitySigma = 0.0;

    /** @brief Throws StsBadArg naming the first bad field. */
    void validate() const;
};

/** @brief Finds windows in which the robot stands still: every wheel sample of the window reads (nearly) zero
on both wheels and the gyro's scatter over the window is that of a gyro at rest. Feed the IMU and the wheel
samples in time order (an IMU sample at time t belongs to the wheel sample whose counting interval holds t,
i.e. the next wheel sample at or after t). The zero-rate update then observes the gyro bias at every stop, which
nothing else on a ground robot does (the heading is the gyro's integral). */
class StandstillDetector {
public:
    /** @brief Validates the options. */
    explicit StandstillDetector(const StandstillOptions& options = StandstillOptions());

    /** @brief An IMU sample (its gyro counts towards the window once the next wheel sample shows rest). */
    void addImu(const cv::omnidata::ImuSample& sample);
    /** @brief A wheel sample. Returns true when it completes a still window: then meanGyro is the mean gyro of
    the window's IMU samples and seconds the window length (the next window starts empty). A moving wheel
    sample or a shaking IMU drops the partial window. */
    bool addWheels(const cv::omnidata::WheelSample& sample, cv::Vec3d& meanGyro, double& seconds);
    /** @brief Still windows found so far. */
    int windows() const { return windows_; }

private:
    StandstillOptions options_;
    cv::Vec3d pendingSum_, pendingSq_, sum_, sq_;  // gyro sums since the last wheel sample, and of the window
    int pendingCount_ = 0, count_ = 0, windows_ = 0;
    double start_ = 0, lastWheelT_ = 0;
    bool haveWheels_ = false, open_ = false;
    void reset();
};

/** @brief The zero-angular-rate row (3 x 16) of a still window: the mean gyro reading of the window equals the
gyro bias (the body does not turn), residual = meanGyro - state.bg on the gyro bias error (columns 9-11), sigma
gyroNoise / sqrt(seconds) per axis (the mean of white noise of that density; at least 1e-7 rad/s). Throws
StsBadArg for seconds <= 0, a negative or non-finite gyroNoise or a non-finite mean. */
void zeroRateMeasurement(const cv::omnivio::ImuEkfState& state, const cv::Vec3d& meanGyro, double seconds,
                         double gyroNoise, cv::Mat& residual, cv::Mat& H, cv::Mat& R);

/** @brief The zero-velocity row (3 x 16): the world-frame body velocity is 0 with the given sigma (m/s, > 0;
StsBadArg otherwise), residual = -state.v on the velocity error (columns 3-5). */
void zeroVelocityMeasurement(const cv::omnivio::ImuEkfState& state, double sigma, cv::Mat& residual, cv::Mat& H,
                             cv::Mat& R);

}  // namespace apps
}  // namespace rv

#endif
