// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Online wheel calibration (issue #13, WheelPi): per-wheel speed scales and the track width as EKF parameter
// states, seen through the forward speed (against the VO / IMU velocity) and the yaw rate (against the gyro).
#include "precomp.hpp"
#include "opencv2/omnivio/wheel_calibration.hpp"
#include "option_check.hpp"

namespace cv {
namespace omnivio {

namespace {
enum : int { kLeft = 0, kRight = 1, kTrack = 2, kCalibration = 3 };
const int kGyroBiasZ = 11;  // public error state: dbg is 9-11
}  // namespace

WheelCalibration WheelCalibration::fromEkf(const ImuEkf& ekf) {
    if (ekf.parameterCount() < kCalibration)
        CV_Error_(Error::StsBadArg, ("WheelCalibration::fromEkf: the EKF has %d parameter states, needs 3 "
                                     "(WheelCalibrationOptions::addStatesTo)",
                                     ekf.parameterCount()));
    const Mat p = ekf.parameters();
    WheelCalibration c;
    c.leftScale = p.at<double>(kLeft);
    c.rightScale = p.at<double>(kRight);
    c.trackWidth = p.at<double>(kTrack);
    return c;
}

void WheelCalibrationOptions::validate() const {
    const detail::OptionCheck check("WheelCalibrationOptions");
    check.positive("scaleSigma", scaleSigma);
    check.positive("trackWidthSigma", trackWidthSigma);
    check(scaleRandomWalk >= 0 && std::isfinite(scaleRandomWalk), "scaleRandomWalk", scaleRandomWalk, ">= 0");
    check(trackWidthRandomWalk >= 0 && std::isfinite(trackWidthRandomWalk), "trackWidthRandomWalk",
          trackWidthRandomWalk, ">= 0");
    check.positive("yawRateSigma", yawRateSigma);
    check.positive("yawRateInterval", yawRateInterval);
}

void WheelCalibrationOptions::addStatesTo(ImuEkfOptions& ekf, double trackWidth) const {
    validate();
    const detail::OptionCheck check("WheelCalibrationOptions::addStatesTo");
    check.positive("trackWidth", trackWidth);
    check(ekf.parameterInitial.empty(), "ekf.parameterInitial", (double)ekf.parameterInitial.size(),
          "empty (no other parameter states); its size");
    ekf.parameterInitial = {1.0, 1.0, trackWidth};
    ekf.parameterSigma = {scaleSigma, scaleSigma, trackWidthSigma * trackWidth};
    ekf.parameterRandomWalk = {scaleRandomWalk, scaleRandomWalk, trackWidthRandomWalk};
}

namespace {
void requireCalibration(const WheelCalibration& c, const char* caller) {
    if (!std::isfinite(c.leftScale) || !std::isfinite(c.rightScale) || !(c.trackWidth > 0) ||
        !std::isfinite(c.trackWidth))
        CV_Error_(Error::StsBadArg, ("%s: calibration (%g, %g, track %g) must be finite with a positive track width",
                                     caller, c.leftScale, c.rightScale, c.trackWidth));
}
}  // namespace

void calibratedWheelMeasurement(const ImuEkfState& state, const WheelCalibration& c, const WheelSample& sample,
                                const WheelFusionOptions& fusion, Mat& residual, Mat& H, Mat& R) {
    requireCalibration(c, "calibratedWheelMeasurement");
    const WheelSample corrected{sample.t, c.leftScale * sample.left, c.rightScale * sample.right};
    Mat H0;
    wheelVelocityMeasurement(state, corrected, fusion, residual, H0, R);  // also rejects a non-finite sample
    H = Mat::zeros(H0.rows, ImuEkf::kErrorDim + kCalibration, CV_64F);
    H0.copyTo(H(Rect(0, 0, ImuEkf::kErrorDim, H0.rows)));
    // Row 0 is z - h with z = (leftScale l + rightScale r) / 2: the scales enter the measured side, so dh/dk = -dz/dk.
    H.at<double>(0, ImuEkf::kErrorDim + kLeft) = -0.5 * sample.left;
    H.at<double>(0, ImuEkf::kErrorDim + kRight) = -0.5 * sample.right;
}

void wheelYawRateMeasurement(const ImuEkfState& state, const WheelCalibration& c, const WheelSample& mean,
                             const Vec3d& gyroMean, double interval, double gyroNoise,
                             const WheelCalibrationOptions& options, Mat& residual, Mat& H, Mat& R) {
    requireCalibration(c, "wheelYawRateMeasurement");
    if (!(interval > 0) || !std::isfinite(interval) || !std::isfinite(gyroNoise) || gyroNoise < 0 ||
        !(std::isfinite(gyroMean[0]) && std::isfinite(gyroMean[1]) && std::isfinite(gyroMean[2])) ||
        !std::isfinite(mean.left) || !std::isfinite(mean.right))
        CV_Error_(Error::StsBadArg,
                  ("wheelYawRateMeasurement: interval %g must be > 0, gyroNoise %g >= 0, gyroMean "
                   "(%g, %g, %g) and the speeds (%g, %g) finite",
                   interval, gyroNoise, gyroMean[0], gyroMean[1], gyroMean[2], mean.left, mean.right));
    // 0 = k_r r - k_l l - b (gyro_z - b_g,z): the track width's Jacobian holds the precise gyro rate.
    const double gyroRate = gyroMean[2] - state.bg[2];
    residual = (Mat_<double>(1, 1) << c.trackWidth * gyroRate - (c.rightScale * mean.right - c.leftScale * mean.left));
    H = Mat::zeros(1, ImuEkf::kErrorDim + kCalibration, CV_64F);
    H.at<double>(0, kGyroBiasZ) = c.trackWidth;
    H.at<double>(0, ImuEkf::kErrorDim + kLeft) = -mean.left;
    H.at<double>(0, ImuEkf::kErrorDim + kRight) = mean.right;
    H.at<double>(0, ImuEkf::kErrorDim + kTrack) = -gyroRate;
    R = (Mat_<double>(1, 1) << c.trackWidth * c.trackWidth *
                                   (options.yawRateSigma * options.yawRateSigma + gyroNoise * gyroNoise / interval));
}

}  // namespace omnivio
}  // namespace cv
