// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// A planar differential-drive vehicle driven by speed / yaw-rate commands (issue #13, WheelPi).
#include "precomp.hpp"
#include "option_check.hpp"

namespace cv {
namespace omnisim {

namespace {
double clampAbs(double x, double limit) { return std::max(-limit, std::min(limit, x)); }
}  // namespace

void GroundVehicleOptions::validate() const {
    const detail::OptionCheck check("GroundVehicleOptions");
    check.positive("trackWidth", trackWidth);
    check.positive("bodyHeight", bodyHeight);
    check.positive("responseTime", responseTime);
    check.positive("maxAcceleration", maxAcceleration);
    check.positive("maxSpeed", maxSpeed);
    check.positive("maxYawRate", maxYawRate);
    check(lateralSlip >= 0 && lateralSlip <= 1, "lateralSlip", lateralSlip, "in [0, 1] s");
    check(step > 0 && step <= 0.01, "step", step, "in (0, 0.01] s");
}

GroundVehicle::GroundVehicle(const GroundVehicleOptions& options, const Vec2d& start, double yaw) : options_(options) {
    options_.validate();
    if (!std::isfinite(start[0]) || !std::isfinite(start[1]) || !std::isfinite(yaw))
        CV_Error_(Error::StsBadArg,
                  ("GroundVehicle: start (%g, %g) and yaw %g must be finite", start[0], start[1], yaw));
    steps_.push_back(Step{0, start[0], start[1], yaw, 0, 0, 0, 0, 0, 0, 0});
}

double GroundVehicle::time() const { return steps_.back().t; }

void GroundVehicle::drive(const GroundCommand& command, double dt) {
    if (!std::isfinite(command.speed) || !std::isfinite(command.yawRate))
        CV_Error_(Error::StsBadArg,
                  ("GroundVehicle::drive: command (%g m/s, %g rad/s) must be finite", command.speed, command.yawRate));
    if (!(dt > 0) || !std::isfinite(dt))
        CV_Error_(Error::StsBadArg, ("GroundVehicle::drive: dt must be > 0, got %g", dt));
    const GroundVehicleOptions& o = options_;
    const double vCmd = clampAbs(command.speed, o.maxSpeed), wCmd = clampAbs(command.yawRate, o.maxYawRate);
    const double tEnd = time() + dt;
    while (time() < tEnd - 1e-12) {
        Step s = steps_.back();
        const double h = std::min(o.step, tEnd - s.t);
        // Critically damped second-order response towards the command: acceleration and angular acceleration
        // stay continuous (an IMU integrated with the trapezoidal rule sees no jumps), within the limit.
        const double wn = 1 / o.responseTime;
        const double jerk = wn * wn * (vCmd - s.v) - 2 * wn * s.dv;
        const double dAlpha = wn * wn * (wCmd - s.omega) - 2 * wn * s.domega;
        Step n = s;
        n.t = s.t + h;
        n.dv = clampAbs(s.dv + jerk * h, o.maxAcceleration);
        n.domega = s.domega + dAlpha * h;
        n.v = s.v + 0.5 * (s.dv + n.dv) * h;
        n.omega = s.omega + 0.5 * (s.domega + n.domega) * h;
        // Midpoint rule for heading and position; the skid slides the body to the outside of the turn.
        const double vm = 0.5 * (s.v + n.v), wm = 0.5 * (s.omega + n.omega);
        const double yawMid = s.yaw + 0.5 * wm * h;
        const double lateral = -o.lateralSlip * vm * wm;
        n.yaw = s.yaw + wm * h;
        n.x = s.x + (vm * std::cos(yawMid) - lateral * std::sin(yawMid)) * h;
        n.y = s.y + (vm * std::sin(yawMid) + lateral * std::cos(yawMid)) * h;
        n.left = s.left + (vm - 0.5 * o.trackWidth * wm) * h;
        n.right = s.right + (vm + 0.5 * o.trackWidth * wm) * h;
        n.path = s.path + std::hypot(vm, lateral) * h;
        steps_.push_back(n);
    }
}

GroundVehicle::Step GroundVehicle::interpolate(double t) const {
    if (!(t >= 0 && t <= time() + 1e-9))
        CV_Error_(Error::StsBadArg, ("GroundVehicle::state: t=%g outside [0, %g]", t, time()));
    t = std::min(t, time());
    // Steps are uniform except the last step of each drive() call: binary search.
    auto it = std::lower_bound(steps_.begin(), steps_.end(), t, [](const Step& s, double x) { return s.t < x; });
    if (it == steps_.begin()) return *it;
    const Step& b = *it;
    const Step& a = *(it - 1);
    const double w = (t - a.t) / (b.t - a.t);
    auto mix = [w](double x, double y) { return x + w * (y - x); };
    return Step{t,
                mix(a.x, b.x),
                mix(a.y, b.y),
                mix(a.yaw, b.yaw),
                mix(a.v, b.v),
                mix(a.omega, b.omega),
                mix(a.dv, b.dv),
                mix(a.domega, b.domega),
                mix(a.left, b.left),
                mix(a.right, b.right),
                mix(a.path, b.path)};
}

FlightState GroundVehicle::state(double t) const {
    const Step s = interpolate(t);
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw), k = options_.lateralSlip;
    const double lateral = -k * s.v * s.omega, dLateral = -k * (s.dv * s.omega + s.v * s.domega);
    // Body-frame velocity (v, lateral); its world derivative adds omega x velocity.
    const Vec2d vb(s.v, lateral), ab(s.dv - s.omega * lateral, dLateral + s.omega * s.v);
    FlightState st;
    st.t = s.t;
    st.position = Vec3d(s.x, s.y, options_.bodyHeight);
    st.R = Matx33d(c, -sn, 0, sn, c, 0, 0, 0, 1);
    st.velocity = Vec3d(c * vb[0] - sn * vb[1], sn * vb[0] + c * vb[1], 0);
    st.acceleration = Vec3d(c * ab[0] - sn * ab[1], sn * ab[0] + c * ab[1], 0);
    st.omegaBody = Vec3d(0, 0, s.omega);
    return st;
}

Vec3d GroundVehicle::planarPose(double t) const {
    const Step s = interpolate(t);
    return Vec3d(s.x, s.y, s.yaw);
}

Vec2d GroundVehicle::wheelDistances(double t) const {
    const Step s = interpolate(t);
    return Vec2d(s.left, s.right);
}

double GroundVehicle::pathLength() const { return steps_.back().path; }

Trajectory GroundVehicle::sample(double rate) const {
    if (!(rate > 0)) CV_Error_(Error::StsBadArg, ("GroundVehicle::sample: rate must be > 0, got %g", rate));
    Trajectory traj;
    const long n = (long)std::floor(time() * rate + 1e-9);
    for (long i = 0; i <= n; ++i) {
        const FlightState st = state(i / rate);
        traj.push_back(StampedPose::fromRotation(st.t, st.position, st.R));
    }
    return traj;
}

}  // namespace omnisim
}  // namespace cv
