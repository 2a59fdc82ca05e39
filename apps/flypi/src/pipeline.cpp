// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// FlyPi's estimator: causal EPF on the IMU -> VO + EKF -> body pose and velocity.
#include "flypi/pipeline.hpp"
#include "stopwatch.hpp"

#include <opencv2/core/utility.hpp>
#include <cmath>

namespace rv {
namespace apps {

namespace {

bool finite(const cv::Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

struct FlyPiPipeline::Impl {
    FlyPiConfig config;
    ImuPrefilter prefilter;
    cv::omnivio::OmniVisualOdometry vo;
    FlyPiFrameResult result;
    bool haveFiltered = false;
    double pendingFilterMs = 0, pendingFuseMs = 0, pendingCpuMs = 0;
    bool havePrevious = false;
    cv::omnieval::StampedPose previous;

    Impl(const FlyPiConfig& c, const cv::omnicam::CameraModel& camera, const cv::Mat& mask)
        : config(c), prefilter(c.epf), vo(camera, c.vo, mask) {
        config.controller.validate();
    }

    void feedImu(const cv::omnidata::ImuSample& s) {
        const double cpu0 = threadCpuMs();
        int64 tick = cv::getTickCount();
        const bool ready = prefilter.push(s);
        pendingFilterMs += msSince(tick);
        if (!ready) {
            pendingCpuMs += threadCpuMs() - cpu0;
            return;
        }
        haveFiltered = true;
        tick = cv::getTickCount();
        const cv::omnidata::ImuSample& f = prefilter.output();
        vo.feedImu(f.t, f.gyro, f.acc);
        pendingFuseMs += msSince(tick);
        pendingCpuMs += threadCpuMs() - cpu0;
    }

    /** Body pose and velocity from the EKF (IMU fused) or from the camera pose (vision only: differenced). */
    void bodyState(FlyPiFrameResult& r) {
        if (vo.isFusingImu() && vo.ekf().isInitialized()) {
            const cv::omnivio::ImuEkfState s = vo.ekf().state();
            r.bodyPose.t = r.t;
            r.bodyPose.position = s.p;
            r.bodyPose.orientation = s.q;
            r.velocity = s.v;
            r.hasVisionFrame = vo.ekf().hasVisionFrame();
            if (r.hasVisionFrame) {
                r.scale = s.scale;
                r.scaleSigma = std::sqrt(vo.ekf().covariance()(15, 15));  // public error state: log(lambda)
            }
            return;
        }
        const cv::Matx33d R_WC = r.cameraPose.rotation(), R_BC = config.vo.ekf.R_BC;
        const cv::Matx33d R_WB = R_WC * R_BC.t();
        r.bodyPose =
            cv::omnieval::StampedPose::fromRotation(r.t, r.cameraPose.position - R_WB * config.vo.ekf.t_BC, R_WB);
        r.velocity = havePrevious && r.t > previous.t
                         ? (r.bodyPose.position - previous.position) * (1.0 / (r.t - previous.t))
                         : cv::Vec3d();
    }

    const FlyPiFrameResult& predict(double t) {
        FlyPiFrameResult r;
        r.t = t;
        r.timing.imuFilterMs = pendingFilterMs;
        r.timing.imuFuseMs = pendingFuseMs;
        r.timing.totalMs = pendingFilterMs + pendingFuseMs;
        r.timing.cpuMs = pendingCpuMs;
        pendingFilterMs = pendingFuseMs = pendingCpuMs = 0;
        r.voState = vo.state();
        r.fusingImu = vo.isFusingImu() && vo.ekf().isInitialized();
        if (r.fusingImu) {
            bodyState(r);
            const cv::Matx33d R_WB = r.bodyPose.rotation();
            r.cameraPose = cv::omnieval::StampedPose::fromRotation(t, r.bodyPose.position + R_WB * config.vo.ekf.t_BC,
                                                                   R_WB * config.vo.ekf.R_BC);
            const cv::Matx<double, 16, 16> P = vo.ekf().covariance();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const int a = cv::omnivio::ImuEkf::kAttitudeIndex, p = cv::omnivio::ImuEkf::kPositionIndex;
                    r.covariance(i, j) = P(a + i, a + j);  // body attitude error stands for the camera's
                    r.covariance(3 + i, 3 + j) = P(p + i, p + j);
                }
            r.valid = finite(r.bodyPose.position) && finite(r.velocity);
        }
        result = r;
        return result;
    }

    const FlyPiFrameResult& feedImage(double t, const cv::Mat& image) {
        const double cpu0 = threadCpuMs();
        const int64 tick = cv::getTickCount();
        const cv::omnivio::VoFrameResult& v = vo.feedImage(t, image);
        const double cpu = threadCpuMs() - cpu0;
        FlyPiFrameResult r;
        r.t = t;
        r.timing.voMs = msSince(tick);
        r.timing.imuFilterMs = pendingFilterMs;
        r.timing.imuFuseMs = pendingFuseMs;
        r.timing.totalMs = r.timing.voMs + pendingFilterMs + pendingFuseMs;
        r.timing.cpuMs = cpu + pendingCpuMs;
        pendingFilterMs = pendingFuseMs = pendingCpuMs = 0;
        r.voState = v.state;
        r.fusingImu = vo.isFusingImu() && vo.ekf().isInitialized();
        r.tracks = v.tracks;
        r.events = v.eventText();
        r.cameraPose = v.pose;
        r.covariance = v.covariance;
        r.valid = v.poseValid && finite(v.pose.position);
        if (r.valid) {
            bodyState(r);
            r.valid = finite(r.bodyPose.position) && finite(r.velocity);  // never hand a NaN pose on
            previous = r.bodyPose;
            havePrevious = r.valid;
        }
        result = r;
        return result;
    }
};

FlyPiPipeline::FlyPiPipeline(const FlyPiConfig& config, const cv::omnicam::CameraModel& camera, const cv::Mat& mask)
    : impl_(new Impl(config, camera, mask)) {}
FlyPiPipeline::~FlyPiPipeline() = default;
void FlyPiPipeline::feedImu(const cv::omnidata::ImuSample& s) { impl_->feedImu(s); }
const FlyPiFrameResult& FlyPiPipeline::feedImage(double t, const cv::Mat& image) { return impl_->feedImage(t, image); }
const FlyPiFrameResult& FlyPiPipeline::predict(double t) { return impl_->predict(t); }
const FlyPiFrameResult& FlyPiPipeline::lastResult() const { return impl_->result; }
const cv::omnivio::PointCloudBuffer& FlyPiPipeline::cloud() const { return impl_->vo.cloud(); }
cv::omnivio::RevisitStats FlyPiPipeline::revisitStats() const { return impl_->vo.revisitStats(); }
const cv::omnidata::ImuSample& FlyPiPipeline::filteredImu() const { return impl_->prefilter.output(); }
bool FlyPiPipeline::hasFilteredImu() const { return impl_->haveFiltered; }
double FlyPiPipeline::imuFilterLatency(double imuRate) const { return impl_->prefilter.latencySeconds(imuRate); }
const FlyPiConfig& FlyPiPipeline::config() const { return impl_->config; }

}  // namespace apps
}  // namespace rv
