// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPi's estimator: wheel dead reckoning, omni VO, VO + IMU, or VO + IMU + wheels in one error-state EKF.
#include "wheelpi/pipeline.hpp"
#include <opencv2/core/utility.hpp>
#include <cmath>

namespace rv {
namespace apps {

using namespace cv;
using namespace cv::omnivio;
using cv::omnieval::StampedPose;

namespace {
double msSince(int64 tick) { return 1e3 * (double)(getTickCount() - tick) / getTickFrequency(); }

StampedPose compose(const StampedPose& a, const Matx33d& R, const Vec3d& t) {
    return StampedPose::fromRotation(a.t, a.position + a.rotation() * t, a.rotation() * R);
}
}  // namespace

WheelPiSensors parseWheelPiSensors(const std::string& name) {
    if (name == "wheels") return WheelPiSensors::WHEELS;
    if (name == "vo") return WheelPiSensors::VO;
    if (name == "vo+imu") return WheelPiSensors::VO_IMU;
    if (name == "all") return WheelPiSensors::ALL;
    CV_Error_(Error::StsBadArg, ("sensors must be wheels, vo, vo+imu or all, got '%s'", name.c_str()));
}

std::string wheelPiSensorsName(WheelPiSensors s) {
    switch (s) {
    case WheelPiSensors::WHEELS: return "wheels";
    case WheelPiSensors::VO: return "vo";
    case WheelPiSensors::VO_IMU: return "vo+imu";
    default: return "all";
    }
}

void WheelPiOptions::validate() const {
    vo.validate();
    wheels.validate();
    if (!(maxWheelGap > 0) || !std::isfinite(maxWheelGap))
        CV_Error_(Error::StsBadArg, ("WheelPiOptions: maxWheelGap must be > 0 s, got %g", maxWheelGap));
}

struct WheelPiPipeline::Impl {
    WheelPiOptions options;
    std::unique_ptr<OmniVisualOdometry> vo;  // null for WHEELS
    WheelOdometry deadReckoning;
    WheelPiEstimate estimate;
    double lastWheelT = -HUGE_VAL, lastImuT = -HUGE_VAL, wheelMs = 0;
    int gaps = 0, updates = 0, rejected = 0;

    Impl(const omnicam::CameraModel& camera, const WheelPiOptions& o, const Mat& mask)
        : options(o), deadReckoning(o.wheels) {
        options.vo.useImu = o.sensors == WheelPiSensors::VO_IMU || o.sensors == WheelPiSensors::ALL;
        options.validate();
        if (o.sensors != WheelPiSensors::WHEELS) vo.reset(new OmniVisualOdometry(camera, options.vo, mask));
    }

    bool fusesWheels() const { return options.sensors == WheelPiSensors::ALL && vo && vo->isFusingImu(); }

    void feedWheels(double t, double left, double right) {
        if (!std::isfinite(t) || !std::isfinite(left) || !std::isfinite(right))
            CV_Error_(Error::StsBadArg, ("WheelPiPipeline::feedWheels: t=%g left=%g right=%g must be finite", t, left, right));
        if (!(t > lastWheelT))
            CV_Error_(Error::StsBadArg, ("WheelPiPipeline::feedWheels: t=%.9f does not increase (previous %.9f)", t,
                                         lastWheelT));
        const int64 tick = getTickCount();
        if (t - lastWheelT > options.maxWheelGap && std::isfinite(lastWheelT)) ++gaps;
        lastWheelT = t;
        const omnidata::WheelSample s{t, left, right};
        deadReckoning.feed(s);
        if (fusesWheels() && vo->ekf().isInitialized()) {
            Mat residual, H, R;
            wheelVelocityMeasurement(vo->ekf().state(), s, options.wheels, residual, H, R);
            ++updates;
            if (!vo->updateEkf(residual, H, R)) ++rejected;
        }
        wheelMs += msSince(tick);
    }

    const WheelPiEstimate& feedImage(double t, const Mat& image) {
        const int64 tick = getTickCount();
        WheelPiEstimate e;
        e.t = t;
        Matx33d R_BC = options.vo.ekf.R_BC;
        Vec3d t_BC = options.vo.ekf.t_BC;
        if (vo) {
            const VoFrameResult& r = vo->feedImage(t, image);
            e.timing.voMs = r.timing.totalMs;
            e.valid = r.poseValid;
            e.camera = r.pose;
            e.covariance = r.covariance;
            e.state = voStateName(r.state);
            e.events = r.eventText();
            if (vo->isFusingImu() && vo->ekf().isInitialized()) e.velocity = vo->ekf().state().v;
        } else {
            e.valid = deadReckoning.started();
            e.camera = compose(deadReckoning.bodyPose(), R_BC, t_BC);
            e.state = e.valid ? "dead-reckoning" : "no-wheels";
            const Vec2d rates = deadReckoning.rates();
            const double yaw = deadReckoning.planarPose()[2];
            e.velocity = Vec3d(rates[0] * std::cos(yaw), rates[0] * std::sin(yaw), 0);
        }
        e.camera.t = t;
        e.body = compose(e.camera, R_BC.t(), -(R_BC.t() * t_BC));
        if (options.sensors == WheelPiSensors::ALL && !std::isfinite(lastWheelT))
            e.events += std::string(e.events.empty() ? "" : "; ") + "no wheel samples yet";
        e.timing.wheelsMs = wheelMs;
        e.timing.totalMs = msSince(tick) + wheelMs;
        wheelMs = 0;
        estimate = e;
        return estimate;
    }

    StampedPose bodyPoseNow(bool& valid) const {
        if (vo && vo->isFusingImu() && vo->ekf().isInitialized()) {
            valid = true;
            return vo->ekf().bodyPose();
        }
        if (!vo) {
            valid = deadReckoning.started();
            return deadReckoning.bodyPose();
        }
        valid = estimate.valid;
        return estimate.body;
    }
};

WheelPiPipeline::WheelPiPipeline(const omnicam::CameraModel& camera, const WheelPiOptions& options, const Mat& mask)
    : impl_(new Impl(camera, options, mask)) {}
WheelPiPipeline::~WheelPiPipeline() = default;

void WheelPiPipeline::feedImu(const omnidata::ImuSample& s) {
    if (!(s.t > impl_->lastImuT))
        CV_Error_(Error::StsBadArg, ("WheelPiPipeline::feedImu: t=%.9f does not increase (previous %.9f)", s.t,
                                     impl_->lastImuT));
    impl_->lastImuT = s.t;
    if (impl_->vo) impl_->vo->feedImu(s.t, s.gyro, s.acc);  // ignored by the VO unless it fuses the IMU
}
void WheelPiPipeline::feedWheels(double t, double left, double right) { impl_->feedWheels(t, left, right); }
const WheelPiEstimate& WheelPiPipeline::feedImage(double t, const Mat& image) { return impl_->feedImage(t, image); }
const WheelPiEstimate& WheelPiPipeline::last() const { return impl_->estimate; }
StampedPose WheelPiPipeline::bodyPoseNow(bool& valid) const { return impl_->bodyPoseNow(valid); }
int WheelPiPipeline::wheelGaps() const { return impl_->gaps; }
int WheelPiPipeline::wheelUpdates() const { return impl_->updates; }
int WheelPiPipeline::wheelRejected() const { return impl_->rejected; }
const OmniVisualOdometry* WheelPiPipeline::visualOdometry() const { return impl_->vo.get(); }
const WheelPiOptions& WheelPiPipeline::options() const { return impl_->options; }

}  // namespace apps
}  // namespace rv
