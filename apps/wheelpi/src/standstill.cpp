// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Standstill updates of WheelPi: zero angular rate (the gyro bias) and zero velocity while the robot stands still.
#include "wheelpi/standstill.hpp"
#include <cmath>

namespace rv {
namespace apps {

using namespace cv;

void StandstillOptions::validate() const {
    if (!(wheelSpeed >= 0) || !std::isfinite(wheelSpeed))
        CV_Error_(Error::StsBadArg, ("StandstillOptions: wheelSpeed must be >= 0 m/s, got %g", wheelSpeed));
    if (!(window > 0) || !std::isfinite(window))
        CV_Error_(Error::StsBadArg, ("StandstillOptions: window must be > 0 s, got %g", window));
    if (!(maxGyroScatter > 0) || !std::isfinite(maxGyroScatter))
        CV_Error_(Error::StsBadArg, ("StandstillOptions: maxGyroScatter must be > 0 rad/s, got %g", maxGyroScatter));
    if (!(velocitySigma >= 0) || !std::isfinite(velocitySigma))
        CV_Error_(Error::StsBadArg,
                  ("StandstillOptions: velocitySigma must be >= 0 m/s (0: off), got %g", velocitySigma));
}

StandstillDetector::StandstillDetector(const StandstillOptions& options) : options_(options) { options_.validate(); }

void StandstillDetector::addImu(const omnidata::ImuSample& s) {
    pendingSum_ += s.gyro;
    pendingSq_ += s.gyro.mul(s.gyro);
    ++pendingCount_;
}

void StandstillDetector::reset() {
    sum_ = sq_ = Vec3d();
    count_ = 0;
    open_ = false;
}

bool StandstillDetector::addWheels(const omnidata::WheelSample& s, Vec3d& meanGyro, double& seconds) {
    const bool still =
        haveWheels_ && std::abs(s.left) <= options_.wheelSpeed && std::abs(s.right) <= options_.wheelSpeed;
    // The sample's counting interval (previous sample, s.t] holds the pending IMU samples.
    if (!still) {
        reset();
    } else {
        if (!open_) start_ = lastWheelT_;
        open_ = true;
        sum_ += pendingSum_;
        sq_ += pendingSq_;
        count_ += pendingCount_;
    }
    haveWheels_ = true;
    lastWheelT_ = s.t;
    pendingSum_ = pendingSq_ = Vec3d();
    pendingCount_ = 0;
    if (!open_ || s.t - start_ < options_.window - 1e-9 || count_ < 2) return false;  // 1e-9: sums of periods
    const Vec3d mean = sum_ * (1.0 / count_);
    const Vec3d var = sq_ * (1.0 / count_) - mean.mul(mean);
    const double scatter = std::sqrt(std::max(0.0, var[0] + var[1] + var[2]));
    const double length = s.t - start_;
    reset();
    if (scatter > options_.maxGyroScatter) return false;  // the wheels rest but the body moves
    meanGyro = mean;
    seconds = length;
    ++windows_;
    return true;
}

void zeroRateMeasurement(const omnivio::ImuEkfState& state, const Vec3d& meanGyro, double seconds, double gyroNoise,
                         Mat& residual, Mat& H, Mat& R) {
    if (!(seconds > 0) || !std::isfinite(seconds) || !(gyroNoise >= 0) || !std::isfinite(gyroNoise) ||
        !std::isfinite(meanGyro[0]) || !std::isfinite(meanGyro[1]) || !std::isfinite(meanGyro[2]))
        CV_Error_(Error::StsBadArg, ("zeroRateMeasurement: seconds %g must be > 0, gyroNoise %g >= 0, the mean finite",
                                     seconds, gyroNoise));
    const double sigma = std::max(1e-7, gyroNoise / std::sqrt(seconds));
    residual = Mat(meanGyro - state.bg).clone();
    H = Mat::zeros(3, omnivio::ImuEkf::kErrorDim, CV_64F);
    for (int i = 0; i < 3; ++i) H.at<double>(i, omnivio::ImuEkf::kGyroBiasIndex + i) = 1;
    R = Mat::eye(3, 3, CV_64F) * (sigma * sigma);
}

void zeroVelocityMeasurement(const omnivio::ImuEkfState& state, double sigma, Mat& residual, Mat& H, Mat& R) {
    if (!(sigma > 0) || !std::isfinite(sigma))
        CV_Error_(Error::StsBadArg, ("zeroVelocityMeasurement: sigma must be > 0 m/s, got %g", sigma));
    residual = Mat(-state.v).clone();
    H = Mat::zeros(3, omnivio::ImuEkf::kErrorDim, CV_64F);
    for (int i = 0; i < 3; ++i) H.at<double>(i, omnivio::ImuEkf::kVelocityIndex + i) = 1;
    R = Mat::eye(3, 3, CV_64F) * (sigma * sigma);
}

}  // namespace apps
}  // namespace rv
