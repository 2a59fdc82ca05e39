// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Wheel odometry of a differential-drive robot: the EKF's body-velocity and planar measurement, and dead
// reckoning (issue #13, WheelPi; thesis 2.2.1's wheeled robot).
#include "precomp.hpp"
#include "opencv2/omnivio/wheel_odometry.hpp"
#include "option_check.hpp"
#include "so3.hpp"

namespace cv {
namespace omnivio {

namespace {
void requireFiniteSample(const WheelSample& s, const char* caller) {
    if (!std::isfinite(s.t) || !std::isfinite(s.left) || !std::isfinite(s.right))
        CV_Error_(Error::StsBadArg,
                  ("%s: wheel sample t=%g left=%g right=%g must be finite", caller, s.t, s.left, s.right));
}
}  // namespace

void WheelFusionOptions::validate() const {
    const detail::OptionCheck check("WheelFusionOptions");
    check.positive("trackWidth", trackWidth);
    check.positive("forwardSigma", forwardSigma);
    check(forwardSlipSigma >= 0 && std::isfinite(forwardSlipSigma), "forwardSlipSigma", forwardSlipSigma, ">= 0");
    check.positive("lateralSigma", lateralSigma);
    check.positive("verticalSigma", verticalSigma);
    check.positive("heightSigma", heightSigma);
}

void wheelVelocityMeasurement(const ImuEkfState& state, const WheelSample& sample, const WheelFusionOptions& options,
                              Mat& residual, Mat& H, Mat& R) {
    requireFiniteSample(sample, "wheelVelocityMeasurement");
    const int m = options.planar ? 4 : 3;
    const Matx33d Rt = state.q.toRotMat3x3().t();
    const Vec3d vBody = Rt * state.v;
    const double forward = 0.5 * (sample.left + sample.right);
    residual = Mat::zeros(m, 1, CV_64F);
    H = Mat::zeros(m, ImuEkf::kErrorDim, CV_64F);
    R = Mat::zeros(m, m, CV_64F);
    const Vec3d z(forward, 0, 0);
    // d(R^T v)/d(dtheta) = [R^T v]_x for R = R_est Exp(dtheta).
    const Matx33d skewV = detail::skew(vBody);
    for (int i = 0; i < 3; ++i) {
        residual.at<double>(i) = z[i] - vBody[i];
        for (int j = 0; j < 3; ++j) {
            H.at<double>(i, ImuEkf::kVelocityIndex + j) = Rt(i, j);
            H.at<double>(i, ImuEkf::kAttitudeIndex + j) = skewV(i, j);
        }
    }
    const double sf = options.forwardSigma + options.forwardSlipSigma * std::abs(forward);
    R.at<double>(0, 0) = sf * sf;
    R.at<double>(1, 1) = options.lateralSigma * options.lateralSigma;
    R.at<double>(2, 2) = options.verticalSigma * options.verticalSigma;
    if (options.planar) {
        residual.at<double>(3) = -state.p[2];
        H.at<double>(3, ImuEkf::kPositionIndex + 2) = 1;
        R.at<double>(3, 3) = options.heightSigma * options.heightSigma;
    }
}

bool fuseWheelSpeeds(ImuEkf& ekf, const WheelSample& sample, const WheelFusionOptions& options) {
    if (!ekf.isInitialized()) CV_Error(Error::StsError, "fuseWheelSpeeds: the EKF is not initialised");
    Mat residual, H, R;
    wheelVelocityMeasurement(ekf.state(), sample, options, residual, H, R);
    return ekf.update(residual, H, R);
}

WheelOdometry::WheelOdometry(const WheelFusionOptions& options) : options_(options) { options_.validate(); }

void WheelOdometry::reset(double t, const Vec3d& planarPose) {
    if (!std::isfinite(t) || !std::isfinite(planarPose[0]) || !std::isfinite(planarPose[1]) ||
        !std::isfinite(planarPose[2]))
        CV_Error_(Error::StsBadArg, ("WheelOdometry::reset: t=%g and pose (%g, %g, %g) must be finite", t,
                                     planarPose[0], planarPose[1], planarPose[2]));
    t_ = t;
    pose_ = planarPose;
    rates_ = Vec2d();
    started_ = true;
}

void WheelOdometry::feed(const WheelSample& s) {
    requireFiniteSample(s, "WheelOdometry::feed");
    const double v = 0.5 * (s.left + s.right), w = (s.right - s.left) / options_.trackWidth;
    rates_ = Vec2d(v, w);
    if (!started_) {
        reset(s.t, Vec3d());
        return;
    }
    if (!(s.t > t_))
        CV_Error_(Error::StsBadArg, ("WheelOdometry::feed: t=%.9f does not increase (previous %.9f)", s.t, t_));
    const double h = s.t - t_, yaw = pose_[2], dyaw = w * h;
    // Exact arc for constant v and omega; the chord form (sin(x)/x) stays accurate for small turns.
    const double half = 0.5 * dyaw, sinc = std::abs(half) < 1e-6 ? 1 - half * half / 6 : std::sin(half) / half;
    const double chord = v * h * sinc;
    pose_[0] += chord * std::cos(yaw + half);
    pose_[1] += chord * std::sin(yaw + half);
    pose_[2] = yaw + dyaw;
    distance_ += std::abs(v) * h;
    t_ = s.t;
}

StampedPose WheelOdometry::bodyPose(double bodyHeight) const {
    const double c = std::cos(pose_[2]), sn = std::sin(pose_[2]);
    return StampedPose::fromRotation(t_, Vec3d(pose_[0], pose_[1], bodyHeight), Matx33d(c, -sn, 0, sn, c, 0, 0, 0, 1));
}

}  // namespace omnivio
}  // namespace cv
