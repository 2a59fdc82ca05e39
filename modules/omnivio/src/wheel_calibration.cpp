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

void calibratedWheelMeasurement(const ImuEkfState& state, const WheelCalibration& c, const WheelSample& sample,
                                const Vec3d& gyroMean, double interval, double gyroNoise,
                                const WheelFusionOptions& fusion, const WheelCalibrationOptions& options, Mat& residual,
                                Mat& H, Mat& R) {
    if (!std::isfinite(c.leftScale) || !std::isfinite(c.rightScale) || !(c.trackWidth > 0) ||
        !std::isfinite(c.trackWidth))
        CV_Error_(Error::StsBadArg, ("calibratedWheelMeasurement: calibration (%g, %g, track %g) must be finite with a "
                                     "positive track width",
                                     c.leftScale, c.rightScale, c.trackWidth));
    if (!std::isfinite(interval) || interval < 0 || !std::isfinite(gyroNoise) || gyroNoise < 0 ||
        !(std::isfinite(gyroMean[0]) && std::isfinite(gyroMean[1]) && std::isfinite(gyroMean[2])))
        CV_Error_(Error::StsBadArg,
                  ("calibratedWheelMeasurement: interval %g and gyroNoise %g must be finite and >= 0, "
                   "gyroMean (%g, %g, %g) finite",
                   interval, gyroNoise, gyroMean[0], gyroMean[1], gyroMean[2]));
    const WheelSample corrected{sample.t, c.leftScale * sample.left, c.rightScale * sample.right};
    Mat r0, H0, R0;
    wheelVelocityMeasurement(state, corrected, fusion, r0, H0, R0);  // also rejects a non-finite sample
    const bool yawRow = options.useYawRate && interval > 0;
    const int m0 = r0.rows, m = m0 + (yawRow ? 1 : 0), n = ImuEkf::kErrorDim + kCalibration;
    residual = Mat::zeros(m, 1, CV_64F);
    H = Mat::zeros(m, n, CV_64F);
    R = Mat::zeros(m, m, CV_64F);
    r0.copyTo(residual.rowRange(0, m0));
    H0.copyTo(H(Rect(0, 0, ImuEkf::kErrorDim, m0)));
    R0.copyTo(R(Rect(0, 0, m0, m0)));
    // Row 0 is z - h with z = (leftScale l + rightScale r) / 2: the scales enter the measured side, so dh/dk = -dz/dk.
    H.at<double>(0, ImuEkf::kErrorDim + kLeft) = -0.5 * sample.left;
    H.at<double>(0, ImuEkf::kErrorDim + kRight) = -0.5 * sample.right;
    if (!yawRow) return;
    // The yaw-rate row as a wheel-speed difference predicted from the gyro: 0 = k_r r - k_l l - b (gyro_z - b_g,z).
    // Written this way the track width's Jacobian holds the (precise) gyro rate; with the noisy wheels' yaw rate
    // in it, as in gyro_z = b_g,z + (k_r r - k_l l) / b, the encoder noise biases b upwards (errors in variables:
    // measured +9 % in the convergence test).
    const double gyroRate = gyroMean[2] - state.bg[2];
    residual.at<double>(m0) = c.trackWidth * gyroRate - (corrected.right - corrected.left);
    H.at<double>(m0, kGyroBiasZ) = c.trackWidth;
    H.at<double>(m0, ImuEkf::kErrorDim + kLeft) = -sample.left;
    H.at<double>(m0, ImuEkf::kErrorDim + kRight) = sample.right;
    H.at<double>(m0, ImuEkf::kErrorDim + kTrack) = -gyroRate;
    R.at<double>(m0, m0) =
        c.trackWidth * c.trackWidth * (options.yawRateSigma * options.yawRateSigma + gyroNoise * gyroNoise / interval);
}

}  // namespace omnivio
}  // namespace cv
