// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Closed-loop quadrotor dynamics: thrust along body z, first-order attitude response, drag, wind, floor.
#include "precomp.hpp"
#include "opencv2/omnisim/quadrotor.hpp"
#include "random_draws.hpp"

namespace cv {
namespace omnisim {

namespace {

const double kGravity = 9.81;

Matx33d expSO3(const Vec3d& w) {
    Matx33d R;
    Rodrigues(w, R);
    return R;
}

bool finite(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

bool finite(const Matx33d& m) {
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(m.val[i])) return false;
    return true;
}

void requirePositive(const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v))
        CV_Error_(Error::StsBadArg, ("QuadrotorParams::%s must be > 0, got %g", name, v));
}

/** The rotation R with its body z axis tilted back towards world z so that the tilt is at most maxTilt. */
Matx33d limitTilt(const Matx33d& R, double maxTilt) {
    const Vec3d z(R(0, 2), R(1, 2), R(2, 2));
    const double tilt = std::acos(std::min(1.0, std::max(-1.0, z[2])));
    if (tilt <= maxTilt) return R;
    const Vec3d axis = Vec3d(0, 0, 1).cross(z);
    const double n = cv::norm(axis);
    // Straight down or up-side down without a defined axis: fall back to the x axis.
    const Vec3d u = n > 1e-9 ? axis / n : Vec3d(1, 0, 0);
    return expSO3(u * (maxTilt - tilt)) * R;
}

}  // namespace

void QuadrotorParams::validate() const {
    requirePositive("attitudeTimeConstant", attitudeTimeConstant);
    requirePositive("maxBodyRate", maxBodyRate);
    requirePositive("maxThrust", maxThrust);
    requirePositive("gustTimeConstant", gustTimeConstant);
    requirePositive("maxStep", maxStep);
    if (!(drag >= 0) || !std::isfinite(drag))
        CV_Error_(Error::StsBadArg, ("QuadrotorParams::drag must be >= 0, got %g", drag));
    if (!(gustSigma >= 0) || !std::isfinite(gustSigma))
        CV_Error_(Error::StsBadArg, ("QuadrotorParams::gustSigma must be >= 0, got %g", gustSigma));
    if (!(maxTiltDeg > 0 && maxTiltDeg < 90))
        CV_Error_(Error::StsBadArg, ("QuadrotorParams::maxTiltDeg must be in (0, 90), got %g", maxTiltDeg));
    if (!finite(wind) || !std::isfinite(groundHeight))
        CV_Error(Error::StsBadArg, "QuadrotorParams: wind and groundHeight must be finite");
    if (maxStep > 0.1) CV_Error_(Error::StsBadArg, ("QuadrotorParams::maxStep must be <= 0.1 s, got %g", maxStep));
}

QuadrotorModel::QuadrotorModel(const QuadrotorParams& params, const FlightState& initial)
    : params_(params), state_(initial), rng_(params.seed) {
    params_.validate();
    if (!std::isfinite(initial.t) || !finite(initial.position) || !finite(initial.velocity) || !finite(initial.R) ||
        !finite(initial.acceleration) || !finite(initial.omegaBody))
        CV_Error(Error::StsBadArg, "QuadrotorModel: the initial state must be finite");
    if (initial.position[2] < params.groundHeight - 1e-9)
        CV_Error_(Error::StsBadArg,
                  ("QuadrotorModel: the initial z %g is below the floor %g", initial.position[2], params.groundHeight));
    state_.R = StampedPose::fromRotation(0, Vec3d(), initial.R).rotation();  // re-orthonormalised
    onGround_ = initial.position[2] <= params.groundHeight + 1e-9 && cv::norm(initial.velocity) == 0;
}

QuadrotorCommand QuadrotorModel::limited(const QuadrotorCommand& c) const {
    QuadrotorCommand out;
    out.thrust = std::min(std::max(c.thrust, 0.0), params_.maxThrust);
    out.attitude =
        limitTilt(StampedPose::fromRotation(0, Vec3d(), c.attitude).rotation(), params_.maxTiltDeg * CV_PI / 180);
    return out;
}

void QuadrotorModel::step(const QuadrotorCommand& command, double dt) {
    if (!(dt > 0 && dt <= 1)) CV_Error_(Error::StsBadArg, ("QuadrotorModel::step: dt must be in (0, 1] s, got %g", dt));
    if (!std::isfinite(command.thrust) || !finite(command.attitude))
        CV_Error(Error::StsBadArg, "QuadrotorModel::step: the command must be finite");
    const QuadrotorCommand c = limited(command);
    const int n = (int)std::ceil(dt / params_.maxStep - 1e-9);
    for (int i = 0; i < n; ++i) subStep(c, dt / n);
}

void QuadrotorModel::subStep(const QuadrotorCommand& c, double dt) {
    FlightState& s = state_;
    // Inner attitude loop: rate towards the commanded attitude, first order, rate-limited.
    Vec3d w = logSO3(s.R.t() * c.attitude) * (1.0 / params_.attitudeTimeConstant);
    const double rate = cv::norm(w);
    if (rate > params_.maxBodyRate) w *= params_.maxBodyRate / rate;
    s.omegaBody = w;
    s.R = s.R * expSO3(w * dt);

    if (params_.gustSigma > 0) {  // Ornstein-Uhlenbeck gusts, stationary sigma gustSigma
        const double T = params_.gustTimeConstant, k = params_.gustSigma * std::sqrt(2 * dt / T);
        gust_ += -gust_ * (dt / T) + detail::gaussianVec3(rng_, k);
    }
    const Vec3d thrustAxis(s.R(0, 2), s.R(1, 2), s.R(2, 2));
    Vec3d a = thrustAxis * c.thrust - Vec3d(0, 0, kGravity) - params_.drag * (s.velocity - air());
    if (onGround_ && a[2] <= 0) a = Vec3d();  // resting: the floor carries the weight
    s.velocity += a * dt;
    s.position += s.velocity * dt;
    s.t += dt;
    s.acceleration = a;
    onGround_ = false;
    if (s.position[2] <= params_.groundHeight) {  // touched the floor: it stops the body (landing gear, friction)
        s.position[2] = params_.groundHeight;
        s.velocity = Vec3d();
        s.acceleration = Vec3d();
        onGround_ = true;
    }
}

}  // namespace omnisim
}  // namespace cv
