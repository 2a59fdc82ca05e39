// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "vision_imu_fusion.hpp"
#include "frame_report.hpp"

namespace cv {
namespace omnivio {
namespace detail {

namespace {

// The EKF extrapolates its pose to a frame's time at most 0.25 s (ImuEkf::updateVisionPose); a little less here.
constexpr double kMaxCameraTimeSpan = 0.2;

ImuEkfOptions gatedEkfOptions(ImuEkfOptions o) {
    if (o.chi2Gate == 0) o.chi2Gate = 22.46;  // 99.9 % for 6 degrees of freedom
    return o;
}

/** The alignment's options with the EKF's IMU model and rig. */
VisualInertialInitializerOptions alignerOptions(const OmniVoOptions& o) {
    VisualInertialInitializerOptions a = o.viInit;
    a.noise = o.ekf.noise;
    a.R_BC = o.ekf.R_BC;
    a.t_BC = o.ekf.t_BC;
    a.gravity = o.ekf.gravity;
    return a;
}

/** Keyframes of the alignment at least this far apart (s): the IMU must see some acceleration between them. */
constexpr double kAlignmentKeyframeInterval = 0.1;

}  // namespace

VisionImuFusion::VisionImuFusion(const OmniVoOptions& options)
    : options_(options),
      fusing_(options.useImu),
      ekf_(gatedEkfOptions(options.ekf)),
      restartPolicy_(options.maxFusionRestarts, options.fusionRestartWindow),
      checkpoint_(options.restartCheckpointSeconds),
      aligner_(alignerOptions(options), kAlignmentKeyframeInterval) {}

void VisionImuFusion::propagate(const ImuSample& sample) {
    const int gaps = ekf_.imuGaps();
    ekf_.propagate(sample);
    checkpoint_.propagate(sample);
    lastSample_ = sample;
    if (aligning_) aligner_.addImu(sample);
    pendingImuGap_ = pendingImuGap_ || ekf_.imuGaps() > gaps;
}

void VisionImuFusion::propagateTo(double t, VoFrameResult& result) {
    frameTime_ = t;
    if (!isPropagating()) return;
    const int gaps = ekf_.imuGaps();
    if (t > ekf_.state().t) ekf_.propagateTo(t);
    checkpoint_.propagateTo(t);
    if (ekf_.imuGaps() > gaps || pendingImuGap_) setEvent(result, VoEventType::IMU_GAP, "imu gap");
    pendingImuGap_ = false;
}

void VisionImuFusion::noteReferenceFrame() {
    if (fusing_) referenceCamera_ = ekf_.cameraPose();
}

void VisionImuFusion::startSegment(double baseline) {
    pathSinceVisionFrame_ = 0;
    framesSinceVisionFrame_ = 0;
    lastSegmentPosition_ = Vec3d();
    const double metric = cv::norm(ekf_.cameraPose().position - referenceCamera_.position);
    ekf_.setVisionFrame(metric > 0.01 ? baseline / metric : 0.0, cameraTime());
    segmentScale_ = ekf_.state().scale;
    if (useCheckpoint() && !checkpoint_.valid()) checkpoint_.reset(ekf_);  // the first segment
    visionKeyR_ = Matx33d::eye();                                          // the segment frame is the current camera
    visionKeyC_ = Vec3d();
    relativeStarted_ = false;
    aligning_ = options_.visualInertialInit;
    alignStart_ = frameTime_;
    aligner_.clear();
}

bool VisionImuFusion::rotationSinceLastFrame(Matx33d& R_prevCur) const {
    if (!isPropagating() || !haveLastRotation_) return false;
    R_prevCur = lastCameraRotation_.t() * ekf_.cameraPose().rotation();
    return true;
}

FusionOutcome VisionImuFusion::fuseVisionPose(double t, const Matx33d& R, const Vec3d& c,
                                              const Matx66d& windowCovariance, bool keyframe, VoFrameResult& result) {
    if (aligning_ && waitForAlignment(R, c, result)) return FusionOutcome::PENDING;
    Matx66d cov = visionCovariance(windowCovariance * options_.visionCovarianceScale);
    addDriftAllowance(c, cov);  // the path and frames since the vision frame count skipped frames too
    if (options_.fuseKeyframesOnly && !keyframe) return FusionOutcome::SKIPPED;
    const Quatd q = Quatd::createFromRotMat(visionKeyR_.t() * R);
    const bool accepted = ekf_.updateVisionPose(toVisionFrame(c), q, cov, cameraTime());
    const double lambda = ekf_.state().scale;
    if (!(lambda > segmentScale_ / 3 && lambda < segmentScale_ * 3) || !std::isfinite(cv::norm(ekf_.state().p))) {
        // The scale ran away from its initial value (the VO broke or the fusion diverged): restart.
        addEvent(result, VoEventType::SCALE_RESTART,
                 format("scale %.3g left [%.3g, %.3g]: restarting", lambda, segmentScale_ / 3, segmentScale_ * 3));
        return restart(t, result);
    }
    if (accepted) {
        gatedInARow_ = 0;
        moveVisionKeyframe(R, c, keyframe);
        if (useCheckpoint()) checkpoint_.noteHealthy(ekf_);
        return FusionOutcome::FUSED;
    }
    addEvent(result, VoEventType::VO_UPDATE_GATED, "vo update gated");
    if (++gatedInARow_ < options_.maxGatedUpdates) return FusionOutcome::GATED;
    // VO and EKF disagree for too long: start a new VO segment (and vision frame) from here.
    addEvent(result, VoEventType::FUSION_INCONSISTENT, "vo and imu inconsistent: restarting");
    return restart(t, result);
}

/** OmniVoOptions::visualInertialInit: the pose joins the segment's alignment window; true while the segment still
    waits (the pose is not fused). On success the EKF restarts from the aligned state at this pose; after
    viInitSeconds the segment goes on with the provisional scale. */
bool VisionImuFusion::waitForAlignment(const Matx33d& R, const Vec3d& c, VoFrameResult& result) {
    ViKeyframe k;
    k.t = frameTime_ + ekf_.timeOffset();  // the IMU's clock
    k.R_VC = R;
    k.p_VC = c;
    if (aligner_.addKeyframe(k)) {
        const ViAlignment a = aligner_.tryAlign();
        if (a.status == ViAlignmentStatus::OK) {
            addEvent(result, VoEventType::VI_ALIGNED,
                     format("visual-inertial alignment over %.2f s (%d keyframes): scale %.4g (sigma %.2f %%, "
                            "provisional %.4g), gravity sigma %.2f deg, acc bias %.3f m/s^2",
                            aligner_.duration(), (int)aligner_.keyframes().size(), a.scale, 100 * a.scaleSigma,
                            segmentScale_, a.gravitySigma * 180 / CV_PI, cv::norm(a.accBias)));
            restartFromAlignment(a, R, c);
            return true;
        }
    }
    if (frameTime_ - alignStart_ <= options_.viInitSeconds) return true;
    aligning_ = false;  // no alignment in time: the provisional scale from here
    aligner_.clear();
    return false;
}

/** The EKF restarts at the current frame (segment pose R, c) from the alignment: the vision frame's gravity
    direction, the metric segment positions, the velocity, the biases and the scale with their sigmas. The
    vision frame's origin and yaw in the world stay. */
void VisionImuFusion::restartFromAlignment(const ViAlignment& a, const Matx33d& R, const Vec3d& c) {
    const StampedPose V = ekf_.visionFrame();
    // Level the vision frame: the smallest rotation taking its gravity direction onto the world's -z.
    const Vec3d down = V.rotation() * (a.gravity * (1.0 / cv::norm(a.gravity)));
    const Vec3d axis = down.cross(Vec3d(0, 0, -1));
    const double angle = std::atan2(cv::norm(axis), -down[2]);
    Matx33d level = Matx33d::eye();
    if (cv::norm(axis) > 1e-12) Rodrigues(axis * (angle / cv::norm(axis)), level);
    const Matx33d R_WV = level * V.rotation();
    const Matx33d R_WB = R_WV * R * options_.ekf.R_BC.t();
    ImuEkfState state;
    state.t = ekf_.state().t;
    state.p = V.position + R_WV * (c * (1.0 / a.scale)) - R_WB * options_.ekf.t_BC;
    state.v = R_WV * a.velocities.back();
    state.q = Quatd::createFromRotMat(R_WB);
    state.bg = a.gyroBias;
    state.ba = a.accBias;
    state.scale = a.scale;
    ImuEkfOptions o = ekf_.options();
    o.initialScaleSigma = a.scaleSigma;
    o.initialVelocitySigma = std::sqrt(std::max(1e-6, cv::trace(a.lastVelocityCovariance) / 3));
    o.initialAttitudeSigma = std::max(1e-3, a.gravitySigma);
    o.initialGyroBiasSigma = std::max(1e-4, cv::norm(a.gyroBiasSigma));
    o.initialAccBiasSigma = std::max(1e-3, std::max(a.accBiasSigma[0], std::max(a.accBiasSigma[1], a.accBiasSigma[2])));
    o.initialTimeOffset = ekf_.timeOffset();
    ImuEkf aligned(o);
    aligned.initialize(state);
    ImuSample held = lastSample_;  // the next propagation starts from the last measurement, as the old filter's
    held.t = state.t;
    aligned.propagate(held);
    aligned.setVisionFrame(a.scale);  // at the filter time: the frame's (no extrapolation without a rate history)
    ekf_ = aligned;
    visionKeyR_ = R;
    visionKeyC_ = c;
    relativeStarted_ = false;
    pathSinceVisionFrame_ = 0;
    framesSinceVisionFrame_ = 0;
    lastSegmentPosition_ = c;
    segmentScale_ = a.scale;
    aligning_ = false;
    aligner_.clear();
    if (useCheckpoint()) checkpoint_.reset(ekf_);
}

/** The frame's stamp for the EKF's vision calls (ImuEkf::updateVisionPose: the camera at the stamp plus the time
    offset), or NaN (the filter time) when that is further from the filter time than the EKF extrapolates (an IMU
    clock jump). */
double VisionImuFusion::cameraTime() const {
    const double span = frameTime_ + ekf_.timeOffset() - ekf_.state().t;
    return std::abs(span) <= kMaxCameraTimeSpan ? frameTime_ : std::numeric_limits<double>::quiet_NaN();
}

/** The window covariance (rotation in the camera frame, position in segment coordinates) in the vision frame. */
Matx66d VisionImuFusion::visionCovariance(const Matx66d& windowCovariance) const {
    Matx66d J = Matx66d::eye();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) J(3 + i, 3 + j) = visionKeyR_(j, i);
    return J * windowCovariance * J.t();
}

/** The VO drifts: visionDriftRate of the path and visionRotationDrift per sqrt(frame) since the vision frame. */
void VisionImuFusion::addDriftAllowance(const Vec3d& c, Matx66d& covariance) {
    pathSinceVisionFrame_ += cv::norm(c - lastSegmentPosition_);
    lastSegmentPosition_ = c;
    ++framesSinceVisionFrame_;
    const double rotDrift = options_.visionRotationDrift * options_.visionRotationDrift * framesSinceVisionFrame_;
    const double posDrift = std::pow(options_.visionDriftRate * pathSinceVisionFrame_, 2);
    for (int i = 0; i < 3; ++i) {
        covariance(i, i) += rotDrift;
        covariance(3 + i, 3 + i) += posDrift;
    }
}

/** With relativeVisionUpdates, a frame the window keeps fixed becomes the EKF's vision frame (a clone), once the
    segment's scale is known to relativeUpdateScaleSigma. */
void VisionImuFusion::moveVisionKeyframe(const Matx33d& R, const Vec3d& c, bool keyframe) {
    if (!options_.relativeVisionUpdates || !keyframe) return;
    if (!relativeStarted_ && !(std::sqrt(ekf_.covariance()(15, 15)) < options_.relativeUpdateScaleSigma)) return;
    relativeStarted_ = true;
    ekf_.setVisionKeyframe(cameraTime());
    visionKeyR_ = R;
    visionKeyC_ = c;
    pathSinceVisionFrame_ = 0;  // the drift allowance counts from the reference
    framesSinceVisionFrame_ = 0;
}

/** Counts a fusion restart; too many in fusionRestartWindow seconds end the fusion (see maxFusionRestarts). */
FusionOutcome VisionImuFusion::restart(double t, VoFrameResult& result) {
    gatedInARow_ = 0;
    if (!restartPolicy_.noteRestart(t)) {
        fallBackToCheckpoint(result);
        return FusionOutcome::RESTART;
    }
    addEvent(result, VoEventType::FUSION_ABANDONED,
             format("imu fusion abandoned after %d restarts in %.1f s: vision only from here",
                    restartPolicy_.restarts(), restartPolicy_.burstSeconds(t)));
    fusing_ = false;
    return FusionOutcome::ABANDONED;
}

/** The next segment starts from the IMU-only checkpoint, not from the state the failing segment left; the
    restart's event (the last one) says so. */
void VisionImuFusion::fallBackToCheckpoint(VoFrameResult& result) {
    if (!useCheckpoint() || !checkpoint_.valid()) return;
    const ImuEkf& fallback = checkpoint_.older();
    const double dv = cv::norm(ekf_.state().v - fallback.state().v);
    const double dp = cv::norm(ekf_.state().p - fallback.state().p);
    ekf_ = fallback;
    checkpoint_.reset(ekf_);
    if (!result.events.empty())
        result.events.back().message +=
            format(" from the IMU-only checkpoint (velocity %.3f m/s, position %.3f m away)", dv, dp);
}

bool VisionImuFusion::updateCameraPose(const Matx33d& R_WC, const Vec3d& c_W, const Matx66d& covariance) {
    if (!isPropagating()) return false;
    const StampedPose before = ekf_.cameraPose();
    // Camera rotation R_WB Exp(dtheta) R_BC = R_WC Exp(R_BC^T dtheta); centre p + R_WB Exp(dtheta) t_BC.
    Vec3d rotationResidual;
    Rodrigues(before.rotation().t() * R_WC, rotationResidual);
    const Matx33d R_BCt = options_.ekf.R_BC.t();
    const Matx33d R_WB = ekf_.state().q.toRotMat3x3();
    const Vec3d& t = options_.ekf.t_BC;
    const Matx33d centreOnAttitude = R_WB * Matx33d(0, t[2], -t[1], -t[2], 0, t[0], t[1], -t[0], 0);  // -R [t]x
    const Vec3d centreResidual = c_W - before.position;
    Mat residual(6, 1, CV_64F), H = Mat::zeros(6, ImuEkf::kErrorDim, CV_64F);
    for (int i = 0; i < 3; ++i) {
        residual.at<double>(i) = rotationResidual[i];
        residual.at<double>(3 + i) = centreResidual[i];
        H.at<double>(3 + i, ImuEkf::kPositionIndex + i) = 1;
        for (int j = 0; j < 3; ++j) {
            H.at<double>(i, ImuEkf::kAttitudeIndex + j) = R_BCt(i, j);
            H.at<double>(3 + i, ImuEkf::kAttitudeIndex + j) = centreOnAttitude(i, j);
        }
    }
    if (!ekf_.update(residual, H, Mat(covariance))) return false;
    referenceCamera_.position += ekf_.cameraPose().position - before.position;
    if (useCheckpoint()) checkpoint_.reset(ekf_);
    return true;
}

StampedPose VisionImuFusion::outputPose(double t, const Matx33d& R, const Vec3d& c) const {
    const StampedPose V = ekf_.visionFrame();
    const double lambda = ekf_.state().scale;
    return StampedPose::fromRotation(t, V.position + V.rotation() * (toVisionFrame(c) * (1.0 / lambda)),
                                     V.rotation() * (visionKeyR_.t() * R));
}

Vec3d VisionImuFusion::outputPoint(const Vec3d& X) const {
    const StampedPose V = ekf_.visionFrame();
    return V.position + V.rotation() * (toVisionFrame(X) * (1.0 / ekf_.state().scale));
}

Matx66d VisionImuFusion::cameraCovariance() const {
    // Body attitude error (body frame) -> camera frame; the position error of the body stands for the camera's.
    const Matx<double, 16, 16> P = ekf_.covariance();
    const Matx33d& R_BC = options_.ekf.R_BC;
    Matx66d J = Matx66d::zeros(), Pb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int a = ImuEkf::kAttitudeIndex, p = ImuEkf::kPositionIndex;
            Pb(i, j) = P(a + i, a + j);
            Pb(i, 3 + j) = P(a + i, p + j);
            Pb(3 + i, j) = P(p + i, a + j);
            Pb(3 + i, 3 + j) = P(p + i, p + j);
            J(i, j) = R_BC(j, i);
            J(3 + i, 3 + j) = i == j ? 1 : 0;
        }
    return J * Pb * J.t();
}

void VisionImuFusion::endFrame() {
    if (!isPropagating()) return;
    lastCameraRotation_ = ekf_.cameraPose().rotation();
    haveLastRotation_ = true;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
