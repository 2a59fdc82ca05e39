// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// PID position controller with yaw: commanded acceleration -> thrust + attitude, limits, anti-windup.
#include "flypi/controller.hpp"

#include <cmath>

namespace rv {
namespace apps {

namespace {

bool finite(const cv::Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void requireGains(const char* name, const cv::Vec3d& g) {
    if (!finite(g) || g[0] < 0 || g[1] < 0 || g[2] < 0)
        CV_Error_(cv::Error::StsBadArg,
                  ("FlyPiControllerGains::%s must be finite and >= 0, got (%g, %g, %g)", name, g[0], g[1], g[2]));
}

}  // namespace

void FlyPiControllerGains::validate() const {
    requireGains("kp", kp);
    requireGains("kd", kd);
    requireGains("ki", ki);
    if (!(maxIntegral >= 0) || !std::isfinite(maxIntegral))
        CV_Error_(cv::Error::StsBadArg, ("FlyPiControllerGains::maxIntegral must be >= 0, got %g", maxIntegral));
    if (!(maxTiltDeg > 0 && maxTiltDeg < 80))
        CV_Error_(cv::Error::StsBadArg, ("FlyPiControllerGains::maxTiltDeg must be in (0, 80), got %g", maxTiltDeg));
    if (!(gravity > 0) || !std::isfinite(gravity))
        CV_Error_(cv::Error::StsBadArg, ("FlyPiControllerGains::gravity must be > 0, got %g", gravity));
    if (!(maxUpAcc > 0) || !std::isfinite(maxUpAcc))
        CV_Error_(cv::Error::StsBadArg, ("FlyPiControllerGains::maxUpAcc must be > 0, got %g", maxUpAcc));
    if (!(maxDownAcc > 0 && maxDownAcc < gravity))
        CV_Error_(cv::Error::StsBadArg,
                  ("FlyPiControllerGains::maxDownAcc must be in (0, gravity), got %g", maxDownAcc));
}

FlyPiController::FlyPiController(const FlyPiControllerGains& gains) : gains_(gains) { gains_.validate(); }

cv::Vec3d FlyPiController::limit(const cv::Vec3d& a, bool& saturated, cv::Vec3b& axis) const {
    cv::Vec3d out = a;
    axis = cv::Vec3b(0, 0, 0);
    if (out[2] > gains_.maxUpAcc || out[2] < -gains_.maxDownAcc) {
        out[2] = std::min(std::max(out[2], -gains_.maxDownAcc), gains_.maxUpAcc);
        axis[2] = 1;
    }
    // Horizontal acceleration the tilt limit allows with this vertical thrust component.
    const double maxXY = (gains_.gravity + out[2]) * std::tan(gains_.maxTiltDeg * CV_PI / 180);
    const double xy = std::hypot(out[0], out[1]);
    if (xy > maxXY) {
        out[0] *= maxXY / xy;
        out[1] *= maxXY / xy;
        axis[0] = axis[1] = 1;
    }
    saturated = axis[0] || axis[2];
    return out;
}

void FlyPiController::thrustAndAttitude(const cv::Vec3d& a, double yaw, double gravity, double& thrust,
                                        cv::Matx33d& attitude) {
    const cv::Vec3d f = a + cv::Vec3d(0, 0, gravity);
    thrust = cv::norm(f);
    const cv::Vec3d z = thrust > 1e-9 ? f / thrust : cv::Vec3d(0, 0, 1);
    // Body x as close to the heading as the thrust axis allows (the usual differential-flatness choice).
    const cv::Vec3d heading(std::cos(yaw), std::sin(yaw), 0);
    cv::Vec3d y = z.cross(heading);
    if (cv::norm(y) < 1e-9) y = z.cross(cv::Vec3d(1, 0, 0));  // thrust axis horizontal along the heading
    y /= cv::norm(y);
    const cv::Vec3d x = y.cross(z);
    attitude = cv::Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
}

ControlOutput FlyPiController::update(const ControlReference& r, const cv::Vec3d& p, const cv::Vec3d& v, double dt) {
    if (!(dt > 0 && dt <= 1))
        CV_Error_(cv::Error::StsBadArg, ("FlyPiController::update: dt must be in (0, 1] s, got %g", dt));
    if (!finite(r.position) || !finite(r.velocity) || !finite(r.acceleration) || !std::isfinite(r.yaw))
        CV_Error(cv::Error::StsBadArg, "FlyPiController::update: the reference must be finite");
    if (!finite(p) || !finite(v))
        CV_Error(cv::Error::StsBadArg, "FlyPiController::update: the estimated position and velocity must be finite");
    const cv::Vec3d e = r.position - p, ev = r.velocity - v;
    cv::Vec3d a;
    for (int i = 0; i < 3; ++i)
        a[i] = r.acceleration[i] + gains_.kp[i] * e[i] + gains_.kd[i] * ev[i] + gains_.ki[i] * integral_[i];
    ControlOutput out;
    cv::Vec3b axis;
    out.acceleration = limit(a, out.saturated, axis);
    // Conditional integration: an axis pushing against its limit in the direction of its error does not wind up.
    for (int i = 0; i < 3; ++i) {
        const bool windingUp = axis[i] && (e[i] * (a[i] - out.acceleration[i]) > 0);
        if (!windingUp)
            integral_[i] = std::min(std::max(integral_[i] + e[i] * dt, -gains_.maxIntegral), gains_.maxIntegral);
    }
    out.integral = integral_;
    thrustAndAttitude(out.acceleration, r.yaw, gains_.gravity, out.thrust, out.attitude);
    return out;
}

}  // namespace apps
}  // namespace rv
