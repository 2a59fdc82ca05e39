// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Camera-IMU time offset from rotation rates (see time_offset.hpp).
#include "precomp.hpp"
#include "so3.hpp"
#include "opencv2/omnivio/time_offset.hpp"

namespace cv {
namespace omnivio {

namespace {

const double kGridStep = 5e-4;     // s
const double kMaxInterval = 0.25;  // s: longer camera intervals (drops, a lost VO) are not compared
const double kSpan = 0.1;          // s: the rates are compared over spans of about this many seconds
const int kMinIntervals = 10;
const double kMinRateRms = 0.05;  // rad/s

/** The gyro's running integral: the mean rate over any time span in O(log n), exact for piecewise-linear rates. */
class GyroIntegral {
public:
    explicit GyroIntegral(const std::vector<ImuSample>& imu) : imu_(imu), sum_(imu.size()) {
        for (size_t i = 1; i < imu.size(); ++i)
            sum_[i] = sum_[i - 1] + 0.5 * (imu[i].t - imu[i - 1].t) * (imu[i].gyro + imu[i - 1].gyro);
    }
    double begin() const { return imu_.front().t; }
    double end() const { return imu_.back().t; }
    Vec3d meanRate(double a, double b) const { return (at(b) - at(a)) * (1.0 / (b - a)); }

private:
    Vec3d at(double t) const {  // integral from the first sample to t (begin() <= t <= end())
        const auto next =
            std::upper_bound(imu_.begin(), imu_.end(), t, [](double x, const ImuSample& s) { return x < s.t; });
        if (next == imu_.end()) return sum_.back();
        const size_t i = (size_t)(next - imu_.begin()) - 1;
        const double dt = t - imu_[i].t, span = imu_[i + 1].t - imu_[i].t;
        const Vec3d rate = imu_[i].gyro + (imu_[i + 1].gyro - imu_[i].gyro) * (dt / span);
        return sum_[i] + 0.5 * dt * (imu_[i].gyro + rate);
    }
    const std::vector<ImuSample>& imu_;
    std::vector<Vec3d> sum_;
};

struct Interval {
    double t0, t1;
    Vec3d rate;  // the camera's mean rotation rate in the body frame
};

/** Mean squared rate difference at an offset, the constant part (gyro bias) removed; -1 if too few overlap. */
double cost(const std::vector<Interval>& intervals, const GyroIntegral& gyro, double offset, int* used = nullptr) {
    Vec3d sum;
    double sumSq = 0;
    int n = 0;
    for (const Interval& iv : intervals) {
        const double a = iv.t0 + offset, b = iv.t1 + offset;
        if (a < gyro.begin() || b > gyro.end()) continue;
        const Vec3d d = gyro.meanRate(a, b) - iv.rate;
        sum += d;
        sumSq += d.dot(d);
        ++n;
    }
    if (used) *used = n;
    if (n < kMinIntervals) return -1;
    const Vec3d mean = sum * (1.0 / n);
    return sumSq / n - mean.dot(mean);
}

void checkInput(const Trajectory& poses, const std::vector<ImuSample>& imu, const Matx33d& R_BC, double maxOffset) {
    if (!(std::isfinite(maxOffset) && maxOffset > 0))
        CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: maxOffset must be > 0, got %g", maxOffset));
    const double orthoError = norm(R_BC.t() * R_BC - Matx33d::eye(), NORM_INF);
    if (!(orthoError < 1e-6) || !(determinant(R_BC) > 0))
        CV_Error(Error::StsBadArg, "estimateImuTimeOffset: R_BC must be a rotation matrix");
    if (poses.size() < (size_t)kMinIntervals + 1)
        CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: cameraPoses needs >= %d poses, got %d", kMinIntervals + 1,
                                     (int)poses.size()));
    for (size_t i = 0; i < poses.size(); ++i) {
        const StampedPose& p = poses[i];
        if (!std::isfinite(p.t) || !detail::isFinite(p.position) || !std::isfinite(p.orientation.w) ||
            !std::isfinite(p.orientation.x) || !std::isfinite(p.orientation.y) || !std::isfinite(p.orientation.z))
            CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: cameraPoses[%d] is not finite", (int)i));
        if (i > 0 && !(p.t > poses[i - 1].t))
            CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: cameraPoses times must increase (pose %d)", (int)i));
    }
    if (imu.size() < 2) CV_Error(Error::StsBadArg, "estimateImuTimeOffset: imu needs >= 2 samples");
    for (size_t i = 0; i < imu.size(); ++i) {
        if (!std::isfinite(imu[i].t) || !detail::isFinite(imu[i].gyro))
            CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: imu[%d] is not finite", (int)i));
        if (i > 0 && !(imu[i].t > imu[i - 1].t))
            CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: imu times must increase (sample %d)", (int)i));
    }
}

}  // namespace

ImuTimeOffset estimateImuTimeOffset(const Trajectory& cameraPoses, const std::vector<ImuSample>& imu,
                                    const Matx33d& R_BC, double maxOffset) {
    checkInput(cameraPoses, imu, R_BC, maxOffset);
    std::vector<Interval> intervals;
    intervals.reserve(cameraPoses.size());
    double rateSq = 0;
    // Spans of about kSpan seconds: the rate error of noisy poses falls with the span, the offset's signal does not.
    std::vector<double> frameSteps(cameraPoses.size() - 1);
    for (size_t i = 1; i < cameraPoses.size(); ++i) frameSteps[i - 1] = cameraPoses[i].t - cameraPoses[i - 1].t;
    std::vector<double> sorted = frameSteps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const size_t span = std::max<size_t>(1, (size_t)std::lround(kSpan / sorted[sorted.size() / 2]));
    size_t lastGap = 0;  // one past the newest interval longer than kMaxInterval
    for (size_t i = 1; i < cameraPoses.size(); ++i) {
        if (frameSteps[i - 1] > kMaxInterval) lastGap = i;
        if (i < lastGap + span) continue;
        const StampedPose &a = cameraPoses[i - span], &b = cameraPoses[i];
        const double dt = b.t - a.t;
        // R_WC(t1) = R_WC(t0) Exp(omega_C dt); the body sees omega_B = R_BC omega_C.
        const Vec3d rate = R_BC * detail::logSO3(a.rotation().t() * b.rotation()) * (1.0 / dt);
        intervals.push_back({a.t, b.t, rate});
        rateSq += rate.dot(rate);
    }
    ImuTimeOffset result;
    result.rotationRateRms = intervals.empty() ? 0 : std::sqrt(rateSq / intervals.size());
    if (!(result.rotationRateRms >= kMinRateRms))
        CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: cameraPoses barely rotate (RMS rate %g rad/s < %g): the "
                                     "offset is not observable",
                                     result.rotationRateRms, kMinRateRms));
    const GyroIntegral gyro(imu);
    const int steps = (int)std::ceil(maxOffset / kGridStep);
    std::vector<double> costs(2 * steps + 1);
    int best = -1;
    for (int k = -steps; k <= steps; ++k) {
        const double c = cost(intervals, gyro, k * kGridStep);
        if (c < 0)
            CV_Error_(Error::StsBadArg, ("estimateImuTimeOffset: imu covers fewer than %d camera intervals at the "
                                         "offset %g s (the IMU must span the poses +- maxOffset)",
                                         kMinIntervals, k * kGridStep));
        costs[k + steps] = c;
        if (best < 0 || c < costs[best]) best = k + steps;
    }
    double offset = (best - steps) * kGridStep;
    if (best > 0 && best < 2 * steps) {  // parabola through the minimum and its neighbours
        const double l = costs[best - 1], m = costs[best], r = costs[best + 1];
        const double curvature = l - 2 * m + r;
        if (curvature > 0) offset += 0.5 * kGridStep * (l - r) / curvature;
    }
    result.offset = offset;
    result.residualRms = std::sqrt(std::max(0.0, cost(intervals, gyro, offset, &result.intervals)));
    return result;
}

}  // namespace omnivio
}  // namespace cv
