// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Smooth quadrotor flights of the omni_sim scenes (issue #4; office figure-of-eight after thesis Fig. 2.21).
#include "precomp.hpp"
#include "smoothstep.hpp"
#include "speed_heading_path.hpp"
#include "urban_loop_route.hpp"

namespace cv {
namespace omnisim {

namespace {
const double kGravity = 9.81;
const double kTwoPi = 2 * CV_PI;
using detail::smoothstep;
using detail::smoothstepIntegral;
using detail::smoothstepSlope;
}  // namespace

SceneType parseScene(const std::string& name) {
    if (name == "urban_canyon") return SceneType::URBAN_CANYON;
    if (name == "indoor") return SceneType::INDOOR;
    if (name == "office_eight") return SceneType::OFFICE_EIGHT;
    if (name == "urban_loop") return SceneType::URBAN_LOOP;
    if (name == "fast_yaw") return SceneType::FAST_YAW;
    CV_Error_(Error::StsBadArg,
              ("scene must be urban_canyon, indoor, office_eight, urban_loop or fast_yaw, got '%s'", name.c_str()));
}

std::string sceneName(SceneType scene) {
    switch (scene) {
        case SceneType::URBAN_CANYON:
            return "urban_canyon";
        case SceneType::INDOOR:
            return "indoor";
        case SceneType::URBAN_LOOP:
            return "urban_loop";
        case SceneType::FAST_YAW:
            return "fast_yaw";
        default:
            return "office_eight";
    }
}

double Flight::Axis::eval(double s, int derivative) const {
    double v = derivative == 0 ? offset + linear * s : (derivative == 1 ? linear : 0);
    for (const Vec3d& w : waves) {
        const double a = w[0], f = w[1], ph = f * s + w[2];
        const double fk = std::pow(f, derivative);
        // d^k/ds^k sin(f s + ph) = f^k sin(f s + ph + k pi / 2)
        v += a * fk * std::sin(ph + derivative * CV_PI / 2);
    }
    return v;
}

Vec3d Flight::curve(double s, int derivative) const {
    return Vec3d(axes_[0].eval(s, derivative), axes_[1].eval(s, derivative), axes_[2].eval(s, derivative));
}

Flight::Flight(SceneType scene) : scene_(scene) {
    switch (scene) {
        case SceneType::URBAN_CANYON:
            // Along the street (x), weaving 1.5 m sideways and 0.5 m in height; 400 m in 82 s.
            axes_[0].linear = 400;
            axes_[1].waves = {Vec3d(1.5, kTwoPi * 5, 0), Vec3d(0.6, kTwoPi * 13, 1.0)};
            axes_[2].offset = 4;
            axes_[2].waves = {Vec3d(0.5, kTwoPi * 3, 0.5)};
            duration_ = 82;
            ramp_ = 3;
            scaleToLength(400);
            break;
        case SceneType::INDOOR:
            // Circle of 3 m diameter flown three times at 1.2 m height (28.27 m), 30 s.
            axes_[0].waves = {Vec3d(1.5, 3 * kTwoPi, CV_PI / 2)};
            axes_[0].offset = -1.5;  // starts at the origin
            axes_[1].waves = {Vec3d(1.5, 3 * kTwoPi, 0)};
            axes_[2].offset = 1.2;
            duration_ = 30;
            ramp_ = 2;
            break;
        case SceneType::URBAN_LOOP:
            route_ = std::make_shared<const detail::SpeedHeadingPath>(detail::urbanLoopRoute());
            duration_ = route_->duration();
            break;
        case SceneType::OFFICE_EIGHT:
        case SceneType::FAST_YAW:
            // Figure-of-eight (Gerono lemniscate) crossing at the start, 1.0 m height; 19.4 m in 38.4 s.
            axes_[0].waves = {Vec3d(1.0, kTwoPi, 0)};
            axes_[1].waves = {Vec3d(0.5, 2 * kTwoPi, 0)};
            axes_[2].offset = 1.0;
            duration_ = 38.4;
            ramp_ = 3;
            scaleToLength(19.4);
            if (scene == SceneType::FAST_YAW) addFastYawTurns();
            break;
    }
}

void Flight::addFastYawTurns() {
    // Peak rate of a turn 1.875 angle / duration (smoothstep): 168 deg/s on top of the path's own yaw rate
    // where the turn peaks, so the body rate reaches 180 deg/s (measured); the turns add up to zero.
    const double peak = 168.0;
    const double starts[] = {5, 10, 17, 25, 31}, angles[] = {180, -270, 360, -180, -90};
    for (int i = 0; i < 5; ++i) addYawTurn(starts[i], 1.875 * std::abs(angles[i]) / peak, angles[i] * CV_PI / 180);
}

void Flight::scaleToLength(double length) {
    // The horizontal shape is scaled uniformly; a few fixed-point steps since the height waves do not scale.
    for (int it = 0; it < 30; ++it) {
        const double f = length / pathLength();
        if (std::abs(f - 1) < 1e-12) break;
        for (int a = 0; a < 2; ++a) {
            axes_[a].linear *= f;
            axes_[a].offset *= f;
            for (Vec3d& w : axes_[a].waves) w[0] *= f;
        }
    }
}

double Flight::pathLength() const {
    if (route_) return route_->length();
    const int n = 200000;
    double length = 0;
    for (int i = 0; i < n; ++i) length += norm(curve((i + 0.5) / n, 1)) / n;  // midpoint rule on |c'|
    return length;
}

// s(t) in [0, 1] with ds/dt = c h(t), h rising over [0, ramp] and falling over [T - ramp, T].
void Flight::timeWarp(double t, double& s, double& ds, double& dds) const {
    const double T = duration_, r = ramp_, c = 1.0 / (T - r);
    if (t < r) {
        s = c * r * smoothstepIntegral(t / r);
        ds = c * smoothstep(t / r);
        dds = c * smoothstepSlope(t / r) / r;
    } else if (t > T - r) {
        const double u = (T - t) / r;
        s = 1 - c * r * smoothstepIntegral(u);
        ds = c * smoothstep(u);
        dds = -c * smoothstepSlope(u) / r;
    } else {
        s = c * (0.5 * r + (t - r));
        ds = c;
        dds = 0;
    }
}

void Flight::motion(double t, Vec3d& position, Vec3d& velocity, Vec3d& acceleration, Vec3d& tangent) const {
    if (route_) {
        position = route_->position(t);
        velocity = route_->velocity(t);
        acceleration = route_->acceleration(t);
        tangent = route_->headingVector(t);  // defined at rest too (the stop)
        return;
    }
    double s, ds, dds;
    timeWarp(t, s, ds, dds);
    position = curve(s, 0);
    velocity = curve(s, 1) * ds;
    acceleration = curve(s, 2) * ds * ds + curve(s, 1) * dds;
    tangent = curve(s, 1);
}

Matx33d Flight::attitude(double t) const {
    Vec3d position, velocity, acc, tangent;
    motion(t, position, velocity, acc, tangent);
    Vec3d z = acc + Vec3d(0, 0, kGravity);
    z /= norm(z);
    Vec3d heading(tangent[0], tangent[1], 0);
    heading /= norm(heading);
    Vec3d y = z.cross(heading);
    y /= norm(y);
    const Vec3d x = y.cross(z);
    double turn = 0;  // the added yaw turns, about the body z axis
    for (const Vec3d& w : yawTurns_) turn += w[2] * smoothstep(std::min(1.0, std::max(0.0, (t - w[0]) / w[1])));
    const double ct = std::cos(turn), st = std::sin(turn);
    return Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]) * Matx33d(ct, -st, 0, st, ct, 0, 0, 0, 1);
}

void Flight::addYawTurn(double start, double duration, double angle) {
    if (!std::isfinite(angle)) CV_Error(Error::StsBadArg, "Flight::addYawTurn: angle must be finite");
    if (!(duration > 0 && std::isfinite(duration)))
        CV_Error_(Error::StsBadArg, ("Flight::addYawTurn: duration must be > 0, got %g", duration));
    if (!(start >= 0 && start <= duration_))
        CV_Error_(Error::StsBadArg, ("Flight::addYawTurn: start=%g outside [0, %g]", start, duration_));
    yawTurns_.push_back(Vec3d(start, duration, angle));
}

FlightState Flight::state(double t) const {
    if (!(t >= 0 && t <= duration_ + 1e-9))
        CV_Error_(Error::StsBadArg, ("Flight::state: t=%g outside [0, %g]", t, duration_));
    t = std::min(t, duration_);
    FlightState st;
    st.t = t;
    Vec3d tangent;
    motion(t, st.position, st.velocity, st.acceleration, tangent);
    st.R = attitude(t);
    // omega = vee(log(R(t-h)^T R(t+h))) / 2h, one-sided at the ends.
    const double h = 1e-4, t0 = std::max(0.0, t - h), t1 = std::min(duration_, t + h);
    const Matx33d dR = attitude(t0).t() * attitude(t1);
    st.omegaBody = omnieval::logSO3(dR) * (1.0 / (t1 - t0));
    return st;
}

Trajectory Flight::sample(double rate) const {
    if (!(rate > 0)) CV_Error_(Error::StsBadArg, ("Flight::sample: rate must be > 0, got %g", rate));
    Trajectory traj;
    const int n = (int)std::floor(duration_ * rate + 1e-9);
    for (int i = 0; i <= n; ++i) {
        const FlightState st = state(i / rate);
        traj.push_back(StampedPose::fromRotation(st.t, st.position, st.R));
    }
    return traj;
}

double Flight::urbanLoopBlockSize() { return detail::kUrbanBlock; }

void Flight::cameraToBody(Matx33d& R_BC, Vec3d& t_BC) {
    R_BC = Matx33d::eye();
    t_BC = Vec3d(0, 0, 0.08);
}

}  // namespace omnisim
}  // namespace cv
