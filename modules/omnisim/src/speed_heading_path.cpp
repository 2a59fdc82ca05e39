// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed-and-heading phases (issue #19): see speed_heading_path.hpp.
#include "speed_heading_path.hpp"
#include "smoothstep.hpp"
#include <algorithm>
#include <cmath>

namespace cv {
namespace omnisim {
namespace detail {

namespace {
const double kTableStep = 0.05;  // s between tabulated positions; 5-point Gauss-Legendre within a step
const double kGaussNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
const double kGaussWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                 0.2369268850561891};
}  // namespace

SpeedHeadingPath::SpeedHeadingPath(const Vec3d& start, double heading) : start_(start), heading0_(heading) {}

void SpeedHeadingPath::add(double duration, double speed, double turn) {
    CV_Assert(duration > 0 && speed >= 0 && table_.empty());
    Phase p;
    p.start = this->duration();
    p.duration = duration;
    p.speed0 = this->speed();
    p.speed1 = speed;
    p.heading0 = heading();
    p.heading1 = p.heading0 + turn;
    phases_.push_back(p);
}

void SpeedHeadingPath::profile(double t, double& u, double& du, double& psi, double& dpsi, double& ddpsi) const {
    // The phase holding t (binary search on the start times; t is clamped to the path).
    auto it =
        std::upper_bound(phases_.begin(), phases_.end(), t, [](double v, const Phase& ph) { return v < ph.start; });
    const Phase& p = it == phases_.begin() ? phases_.front() : *(it - 1);
    const double x = std::min(1.0, std::max(0.0, (t - p.start) / p.duration));
    const double s = smoothstep(x), ds = smoothstepSlope(x) / p.duration,
                 dds = smoothstepCurvature(x) / (p.duration * p.duration);
    u = p.speed0 + (p.speed1 - p.speed0) * s;
    du = (p.speed1 - p.speed0) * ds;
    psi = p.heading0 + (p.heading1 - p.heading0) * s;
    dpsi = (p.heading1 - p.heading0) * ds;
    ddpsi = (p.heading1 - p.heading0) * dds;
}

Vec3d SpeedHeadingPath::velocity(double t) const {
    double u, du, psi, dpsi, ddpsi;
    profile(t, u, du, psi, dpsi, ddpsi);
    return Vec3d(u * std::cos(psi), u * std::sin(psi), 0);
}

Vec3d SpeedHeadingPath::acceleration(double t) const {
    double u, du, psi, dpsi, ddpsi;
    profile(t, u, du, psi, dpsi, ddpsi);
    const double c = std::cos(psi), s = std::sin(psi);
    return Vec3d(du * c - u * dpsi * s, du * s + u * dpsi * c, 0);
}

Vec3d SpeedHeadingPath::headingVector(double t) const {
    double u, du, psi, dpsi, ddpsi;
    profile(t, u, du, psi, dpsi, ddpsi);
    return Vec3d(std::cos(psi), std::sin(psi), 0);
}

Vec3d SpeedHeadingPath::integrate(double t0, double t1) const {
    const double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1);
    Vec3d sum;
    for (int k = 0; k < 5; ++k) sum += kGaussWeights[k] * velocity(mid + half * kGaussNodes[k]);
    return sum * half;
}

void SpeedHeadingPath::finish() {
    CV_Assert(!phases_.empty() && table_.empty());
    const int n = (int)std::ceil(duration() / kTableStep);
    table_.resize(n + 1);
    table_[0] = start_;
    for (int i = 0; i < n; ++i) table_[i + 1] = table_[i] + integrate(i * kTableStep, (i + 1) * kTableStep);
}

Vec3d SpeedHeadingPath::position(double t) const {
    CV_Assert(!table_.empty());
    t = std::min(std::max(t, 0.0), duration());
    const int i = std::min((int)table_.size() - 1, (int)std::floor(t / kTableStep));
    return table_[i] + integrate(i * kTableStep, t);
}

double SpeedHeadingPath::length() const {
    double sum = 0;
    for (const Phase& p : phases_) sum += p.duration * 0.5 * (p.speed0 + p.speed1);  // the smoothstep's mean is 1/2
    return sum;
}

}  // namespace detail
}  // namespace omnisim
}  // namespace cv
