// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OmniVisualOdometry: tracking, initialisation, the window estimator, IMU fusion and the cloud (thesis 2.2.3).
#include "precomp.hpp"
#include "fusion_restart_policy.hpp"
#include "option_check.hpp"
#include "so3.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "feature_window.hpp"
#include "frame_to_frame_odometry.hpp"

namespace cv {
namespace omnivio {

std::string voStateName(VoState state) {
    switch (state) {
        case VoState::INITIALIZING: return "initializing";
        case VoState::TRACKING: return "tracking";
        case VoState::LOST: return "lost";
    }
    return "unknown";
}

namespace {

double deg2rad(double d) { return d * CV_PI / 180.0; }

// The initialisation refines the two-view RANSAC model only when the model's median parallax reaches this share
// of initParallaxDeg (the unrefined rotation is within a small fraction of the threshold of the refined one).
const double kUnrefinedParallaxShare = 0.8;
// ... and runs the RANSAC only once the best pure rotation leaves a median ray angle of this share of it.
const double kRotationOnlyShare = 0.25;

ImuEkfOptions gatedEkfOptions(ImuEkfOptions o) {
    if (o.chi2Gate == 0) o.chi2Gate = 22.46;  // 99.9 % for 6 degrees of freedom
    return o;
}

double msSince(int64 tick) { return (double)(getTickCount() - tick) * 1000.0 / getTickFrequency(); }

/** A similarity taking the coordinates of one VO segment (initialisation to loss) to the output frame. */
struct SegmentTransform {
    Matx33d R = Matx33d::eye();
    Vec3d t;
    double s = 1;
    StampedPose apply(double time, const Matx33d& Rc, const Vec3d& c) const {
        return StampedPose::fromRotation(time, s * (R * c) + t, R * Rc);
    }
};

}  // namespace

void OmniVoOptions::validate() const {
    const detail::OptionCheck check("OmniVoOptions");
    tracker.validate();
    window.validate();
    check(method == VoMethod::WINDOW || method == VoMethod::FRAME_TO_FRAME, "method", (int)method,
          "WINDOW or FRAME_TO_FRAME");
    check.positive("keyframeParallaxDeg", keyframeParallaxDeg);
    check.positive("triangulationParallaxDeg", triangulationParallaxDeg);
    check(keyframeFeatureRatio >= 0 && keyframeFeatureRatio <= 1, "keyframeFeatureRatio", keyframeFeatureRatio,
          "in [0, 1]");
    check.positive("initParallaxDeg", initParallaxDeg);
    check.positive("ransacThresholdPx", ransacThresholdPx);
    check.positive("maxFrameGap", maxFrameGap);
    check.positive("imuInitSeconds", imuInitSeconds);
    check.positive("visionCovarianceScale", visionCovarianceScale);
    check.positive("relativeUpdateScaleSigma", relativeUpdateScaleSigma);
    check(visionDriftRate >= 0, "visionDriftRate", visionDriftRate, ">= 0");
    check(visionRotationDrift >= 0, "visionRotationDrift", visionRotationDrift, ">= 0");
    check.positive("cloudParallaxDeg", cloudParallaxDeg);
    check(initMinInliers >= 8, "initMinInliers", initMinInliers, ">= 8");
    check(ransacIterations >= 1, "ransacIterations", ransacIterations, ">= 1");
    check(minTracks >= 6, "minTracks", minTracks, ">= 6");
    check(darkFrameLevel >= 0 && darkFrameLevel < 255, "darkFrameLevel", darkFrameLevel, "in [0, 255)");
    check(refineKeyframeInterval >= 0 && refineKeyframeInterval <= 1000, "refineKeyframeInterval",
          refineKeyframeInterval, "in [0, 1000]");
    check(maxGatedUpdates >= 1, "maxGatedUpdates", maxGatedUpdates, ">= 1");
    check(maxFusionRestarts >= 0, "maxFusionRestarts", maxFusionRestarts, ">= 0");
    check.positive("fusionRestartWindow", fusionRestartWindow);
    check(maxCloudPoints >= 1, "maxCloudPoints", maxCloudPoints, ">= 1");
    if (useImu) ekf.validate();
}

struct OmniVisualOdometry::Impl {
    Impl(const CameraModel& cam, const OmniVoOptions& o, const Mat& mask)
        : camera(cam.clone()), options(o), fusingImu(o.useImu), tracker(o.tracker, mask), estimator(*camera, o.window), ekf(gatedEkfOptions(o.ekf)),
          cloud(o.maxCloudPoints) {
        const int capacity = 2 * o.tracker.maxFeatures + 64;
        window.reset(capacity, o.window.windowLength, options.keepAnchors);
        bearings.reserve(capacity);
        outlierIds.reserve(capacity);
        imuInit.reserve((size_t)(o.imuInitSeconds * 1000) + 16);
        result.backfill.reserve(1);
        f2f.configure(deg2rad(o.initParallaxDeg), o.ransacThresholdPx * estimator.radiansPerPixel(),
                      o.ransacIterations, o.initMinInliers, capacity);
    }

    Ptr<CameraModel> camera;
    const OmniVoOptions options;  // as the user gave them; run-time state is below (fusingImu)
    bool fusingImu;                // the IMU is fused now: options.useImu until the fusion is abandoned
    FeatureTracker tracker;
    WindowEstimator estimator;
    ImuEkf ekf;
    PointCloudBuffer cloud;
    detail::FeatureWindow window;
    detail::FrameToFrameOdometry f2f;
    std::vector<Vec3d> bearings;
    std::vector<int64> outlierIds;
    std::vector<ImuSample> imuInit;
    VoFrameResult result;

    VoState state = VoState::INITIALIZING;
    int64 frameCount = 0;
    double lastImageTime = -std::numeric_limits<double>::infinity(), lastImuTime = -std::numeric_limits<double>::infinity();
    bool newestIsKeyframe = true;
    int keyframesSinceRefine = 0;      // keyframes kept since the last window refinement (refineKeyframeInterval)
    SegmentTransform segment;          // segment -> output (VO only)
    bool firstSegment = true;
    // Output-frame motion of the last tracked frames, for the prediction and for continuing after a loss.
    StampedPose lastOut, prevOut;
    int goodOut = 0;
    StampedPose refEkfCamera;    // EKF camera pose at the reference frame (IMU)
    Matx66d lastCovariance;

    // --- frame entry -----------------------------------------------------------------------------------
    const VoFrameResult& feed(double t, const Mat& image) {
        const int64 t0 = getTickCount();
        checkImage(t, image);
        result = VoFrameResult();
        result.frame = frameCount++;
        result.t = t;
        const double gap = t - lastImageTime;
        lastImageTime = t;
        fuseImuTo(t);
        if (isDark(image)) {
            setEvent(VoEventType::DARK_FRAME_SKIPPED, "dark frame skipped");
            finishFrame(t, t0, false);
            return result;
        }
        if (gap > options.maxFrameGap && state != VoState::INITIALIZING) {
            setEvent(VoEventType::FRAME_GAP, format("frame gap %.3f s: restarting", gap));
            lostThisFrame = true;
            loseTracking(true);
        }
        const std::vector<TrackedFeature>& tracked = tracker.track(image);
        const TrackerFrameStats& ts = tracker.lastStats();
        result.timing.featuresMs = ts.detectMs;
        result.timing.flowMs = ts.flowMs;
        computeBearings(tracked);
        bool posed = false;
        if (options.method == VoMethod::FRAME_TO_FRAME) posed = frameToFrame(t, tracked);
        else if (state == VoState::TRACKING) posed = trackWindow(t, tracked);
        else posed = initialize(t, tracked);
        finishFrame(t, t0, posed);
        return result;
    }

    void checkImage(double t, const Mat& image) const {
        if (!std::isfinite(t)) CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImage: t is not finite");
        if (!(t > lastImageTime))
            CV_Error_(Error::StsBadArg, ("OmniVisualOdometry::feedImage: t=%.9f does not increase (previous %.9f)", t,
                                         lastImageTime));
        if (image.empty()) CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImage: image is empty");
        if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
            CV_Error_(Error::StsUnsupportedFormat, ("OmniVisualOdometry::feedImage: image type must be CV_8UC1 or "
                                                    "CV_8UC3, got %s", typeToString(image.type()).c_str()));
        if (image.size() != camera->imageSize())
            CV_Error_(Error::StsBadSize, ("OmniVisualOdometry::feedImage: image is %dx%d, the camera %dx%d", image.cols,
                                          image.rows, camera->imageSize().width, camera->imageSize().height));
    }

    bool isDark(const Mat& image) const {
        Scalar mean, stddev;
        meanStdDev(image, mean, stddev);
        return mean[0] < options.darkFrameLevel || stddev[0] < options.darkFrameLevel;
    }

    void computeBearings(const std::vector<TrackedFeature>& tracked) {
        bearings.resize(tracked.size());
        for (size_t i = 0; i < tracked.size(); ++i) {
            Vec3d b;
            bearings[i] = camera->unproject(Point2d(tracked[i].pixel), b) ? b : Vec3d();
        }
    }

    // --- initialisation -----------------------------------------------------------------------------
    /** Reference frame = first frame of window.frames; the newest frame is replaced until the parallax suffices. */
    bool initialize(double t, const std::vector<TrackedFeature>& tracked) {
        if (fusingImu && !ekf.isInitialized()) {
            if (result.events.empty()) setWaitingForImuEvent();
            return false;
        }
        WindowFrame frame;
        frame.t = t;
        if (window.frames.size() == 2) window.popNewestFrame();
        window.pushFrame(frame, tracked, bearings, [](const WindowFeature&) {});
        if (window.frames.size() == 1) {
            if (fusingImu) refEkfCamera = ekf.cameraPose();
            return false;
        }
        // Correspondences reference <-> current.
        std::vector<Vec3d>& b1 = scratch1;
        std::vector<Vec3d>& b2 = scratch2;
        b1.clear();
        b2.clear();
        scratchIdx.clear();
        for (size_t j = 0; j < window.features.size(); ++j) {
            const WindowFeature& f = window.features[j];
            if (f.count == 2 && f.obs[0].frame == 0) {
                b1.push_back(f.obs[0].bearing);
                b2.push_back(f.obs[1].bearing);
                scratchIdx.push_back((int)j);
            }
        }
        if ((int)b1.size() < options.initMinInliers) {
            if ((int)b1.size() < options.initMinInliers / 2) restartInitialization(t, tracked);
            return false;
        }
        RelativePose rp;
        const double threshold = options.ransacThresholdPx * estimator.radiansPerPixel();
        const int64 ransacStart = getTickCount();
        // While the camera has barely moved, a rotation alone explains the rays, the RANSAC finds no consensus
        // and runs all its iterations (3-8 ms on the indoor flight's first frames). Skip it while the residual of
        // the best rotation is far below the parallax the test below needs: a translation that would reach it
        // moves the omni rays in a pattern (expansion and contraction) a rotation cannot absorb.
        if (rotationOnlyResidual(b1, b2) < kRotationOnlyShare * deg2rad(options.initParallaxDeg)) {
            result.timing.motionMs = msSince(ransacStart);
            return false;
        }
        // The refinement costs several times the RANSAC, and most initialisation frames fail the parallax test:
        // refine only when the RANSAC model's median parallax is near the threshold (its rotation is within a
        // fraction of a degree of the refined one), then decide on the refined model.
        bool found = estimateRelativePose(b1, b2, threshold, options.ransacIterations, rp, false) &&
                     rp.inlierCount >= options.initMinInliers &&
                     medianParallax(b1, b2, rp) >= kUnrefinedParallaxShare * deg2rad(options.initParallaxDeg);
        found = found && refineRelativePose(b1, b2, threshold, rp);
        result.timing.motionMs = msSince(ransacStart);  // the two-view RANSAC is the motion stage here
        if (!found || rp.inlierCount < options.initMinInliers) return false;
        if (medianParallax(b1, b2, rp) < deg2rad(options.initParallaxDeg)) return false;

        // Segment frame = the current camera; the reference camera sits at x_ref = R_12 x_cur + t_12.
        WindowFrame& ref = window.frames[0];
        ref.R = rp.R_12.t();
        ref.c = -(rp.R_12.t() * rp.t_12);
        WindowFrame& cur = window.frames[1];
        cur.R = Matx33d::eye();
        cur.c = Vec3d();
        int triangulated = 0;
        for (size_t i = 0; i < scratchIdx.size(); ++i) {
            WindowFeature& f = window.features[scratchIdx[i]];
            if (!rp.inliers[i]) {
                f.outlier = true;
                continue;
            }
            double d = 0, parallax = 0;
            if (triangulateMidpoint(b1[i], b2[i], rp.R_12, rp.t_12, d, parallax) &&
                parallax > deg2rad(options.triangulationParallaxDeg)) {
                f.inverseDepth = 1.0 / d;
                ++triangulated;
            }
        }
        if (triangulated < options.minTracks) return false;
        window.removeOutliers(outlierIds);
        tracker.remove(outlierIds);
        result.outliers = (int)outlierIds.size();
        startSegment(t, ref);
        state = VoState::TRACKING;
        newestIsKeyframe = true;
        addEvent(VoEventType::INITIALIZED, "initialized");
        result.inWindow = triangulated;
        lastCovariance = Matx66d::eye() * 1e-4;
        return true;
    }

    /** Median rotation-compensated angle between the inlier rays of a relative pose (radians). */
    double medianParallax(const std::vector<Vec3d>& b1, const std::vector<Vec3d>& b2, const RelativePose& rp) {
        std::vector<double>& angles = scratchAngles;
        angles.clear();
        for (size_t i = 0; i < b1.size(); ++i)
            if (rp.inliers[i]) angles.push_back(std::acos(std::min(1.0, b1[i].dot(rp.R_12 * b2[i]))));
        if (angles.empty()) return 0;
        std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
        return angles[angles.size() / 2];
    }

    /** Chooses the output similarity (VO) or the EKF vision frame (IMU) of a new segment. */
    void startSegment(double t, const WindowFrame& ref) {
        const double baseline = norm(ref.c);  // 1 by construction
        segmentPath = 0;
        segmentFrames = 0;
        lastSegmentPosition = Vec3d();
        if (fusingImu) {
            const double metric = norm(ekf.cameraPose().position - refEkfCamera.position);
            ekf.setVisionFrame(metric > 0.01 ? baseline / metric : 0.0);
            segmentScale = ekf.state().scale;
            visionKeyR = Matx33d::eye();  // the segment frame is the current camera
            visionKeyC = Vec3d();
            relativeStarted = false;
        } else if (firstSegment) {
            segment = SegmentTransform();
        } else {
            // Continue from the last tracked pose with the last velocity: the reference camera is put where that
            // motion predicts it, and the unit baseline gets the length the speed covers in the initialisation.
            Vec3d velocity;
            if (goodOut >= 2) velocity = (lastOut.position - prevOut.position) * (1.0 / std::max(1e-6, lastOut.t - prevOut.t));
            const double speed = goodOut >= 2 ? norm(velocity) : 1.0;
            segment.s = std::max(1e-6, speed * (t - ref.t)) / baseline;
            segment.R = lastOut.rotation() * ref.R.t();
            const Vec3d refOut = lastOut.position + velocity * (ref.t - lastOut.t);
            segment.t = refOut - segment.s * (segment.R * ref.c);
        }
        firstSegment = false;
        result.backfill.clear();
        result.backfill.push_back(outputPose(ref.t, ref.R, ref.c));
    }

    void restartInitialization(double t, const std::vector<TrackedFeature>& tracked) {
        window.reset(2 * options.tracker.maxFeatures + 64, options.window.windowLength, options.keepAnchors);
        WindowFrame frame;
        frame.t = t;
        window.pushFrame(frame, tracked, bearings, [](const WindowFeature&) {});
        if (fusingImu) refEkfCamera = ekf.cameraPose();
    }

    bool lostThisFrame = false;
    void loseTracking(bool resetTracker) {
        state = VoState::INITIALIZING;
        window.reset(2 * options.tracker.maxFeatures + 64, options.window.windowLength, options.keepAnchors);
        if (resetTracker) tracker.reset();
        f2fStarted = false;
    }

    // --- tracking ----------------------------------------------------------------------------------------
    bool trackWindow(double t, const std::vector<TrackedFeature>& tracked) {
        int64 tick = getTickCount();
        if (!newestIsKeyframe) {
            window.popNewestFrame();
        } else {
            if ((int)window.frames.size() == options.window.windowLength) window.dropOldestFrame();
            ++keyframesSinceRefine;
        }
        WindowFrame frame = predict(t);
        window.pushFrame(frame, tracked, bearings, [this](const WindowFeature& f) { retire(f); });
        const double bookkeepingMs = msSince(tick);

        tick = getTickCount();
        // The amortised bundle adjustment: after every k-th new keyframe this frame's solve frees the window poses.
        // Not with the IMU: the EKF cloned the keyframes' poses (see refineKeyframeInterval).
        const bool refineNow = !fusingImu && options.refineKeyframeInterval > 0 &&
                               keyframesSinceRefine >= options.refineKeyframeInterval;
        if (refineNow) keyframesSinceRefine = 0;
        WindowSolution sol = refineNow ? estimator.refine(window.frames, window.features)
                                       : estimator.solve(window.frames, window.features);
        result.timing.motionMs = msSince(tick);
        tick = getTickCount();
        result.inWindow = sol.features - sol.outliers;
        result.outliers = sol.outliers;
        result.rmsPx = sol.finalRmsPx;
        if (!sol.success || result.inWindow < options.minTracks) {
            setEvent(VoEventType::LOST, format("lost: %d features in the motion problem", result.inWindow));
            lostThisFrame = true;
            loseTracking(false);
            restartInitialization(t, tracked);  // this frame becomes the new reference
            result.timing.depthMs = bookkeepingMs + msSince(tick);
            return false;
        }
        lastCovariance = sol.covariance;
        window.removeOutliers(outlierIds);
        tracker.remove(outlierIds);
        triangulateNewFeatures();
        const int n = (int)window.frames.size();
        newestIsKeyframe = n < 2 || window.medianParallax(n - 2, n - 1) > deg2rad(options.keyframeParallaxDeg) ||
                           result.inWindow < options.keyframeFeatureRatio * (double)tracked.size();
        result.timing.depthMs = bookkeepingMs + msSince(tick);
        return true;
    }

    /** Initial guess of the new frame: constant velocity in the segment, rotation from the EKF when fused. */
    WindowFrame predict(double t) const {
        WindowFrame f;
        f.t = t;
        const int n = (int)window.frames.size();
        const WindowFrame& a = window.frames[n - 1];
        f.R = a.R;
        f.c = a.c;
        if (n >= 2) {
            const WindowFrame& b = window.frames[n - 2];
            const double k = (t - a.t) / std::max(1e-9, a.t - b.t);
            f.c = a.c + k * (a.c - b.c);
            const Vec3d w = detail::logSO3(b.R.t() * a.R);
            Matx33d dR;
            Rodrigues(Vec3d(w * k), dR);
            f.R = a.R * dR;
        }
        if (fusingImu && ekf.isInitialized() && haveEkfRotation) {
            // The gyro's rotation since the last frame; the EKF's absolute attitude is not needed, so an EKF error
            // cannot leak into the VO's initial guess.
            f.R = a.R * (lastEkfRotation.t() * ekf.cameraPose().rotation());
        }
        return f;
    }

    void triangulateNewFeatures() {
        const int last = (int)window.frames.size() - 1;
        const double minParallax = deg2rad(options.triangulationParallaxDeg);
        for (WindowFeature& f : window.features) {
            if (f.inverseDepth > 0 || f.count < 2 || f.obs[f.count - 1].frame != last) continue;
            const WindowFrame& a = anchorFrameOf(window.frames, f);
            const WindowFrame& b = window.frames[last];
            const Matx33d R_ab = a.R.t() * b.R;
            const Vec3d t_ab = a.R.t() * (b.c - a.c);
            if (norm(t_ab) < 1e-9) continue;
            double d = 0, parallax = 0;
            if (triangulateMidpoint(f.obs[0].bearing, f.obs[f.count - 1].bearing, R_ab, t_ab, d, parallax) &&
                parallax > minParallax)
                f.inverseDepth = 1.0 / d;
        }
    }

    /** A feature the tracker lost: into the cloud if it was well triangulated. */
    void retire(const WindowFeature& f) {
        if (f.inverseDepth <= 0 || f.count < 3 || f.outlier) return;
        const WindowFrame& a = anchorFrameOf(window.frames, f);
        const WindowFrame& b = window.frames[f.obs[f.count - 1].frame];
        const Vec3d X = window.point(f);
        const double parallax = std::acos(std::min(1.0, normalize(X - a.c).dot(normalize(X - b.c))));
        if (parallax < deg2rad(options.cloudParallaxDeg)) return;
        const Vec3d w = outputPoint(X);
        cloud.add(Point3f((float)w[0], (float)w[1], (float)w[2]));
    }

    // --- the baseline ----------------------------------------------------------------------------------
    bool f2fStarted = false;
    bool frameToFrame(double t, const std::vector<TrackedFeature>& tracked) {
        if (fusingImu && !ekf.isInitialized()) {
            setWaitingForImuEvent();
            return false;
        }
        const int64 tick = getTickCount();
        if (!f2fStarted) {
            Matx33d R = Matx33d::eye();
            Vec3d c;
            double unit = 1;
            if (goodOut >= 2) {  // continue after a loss
                R = lastOut.rotation();
                c = lastOut.position;
                unit = norm(lastOut.position - prevOut.position);
            }
            f2f.start(tracked, bearings, R, c, std::max(unit, 1e-6));
            f2fStarted = true;
            state = VoState::INITIALIZING;
            f2fPose = StampedPose::fromRotation(t, c, R);
            return false;
        }
        Matx33d R;
        Vec3d c;
        int inliers = 0;
        const bool ok = f2f.track(tracked, bearings, R, c, inliers, outlierIds);
        result.timing.motionMs = msSince(tick);
        result.inWindow = inliers;
        result.outliers = (int)outlierIds.size();
        tracker.remove(outlierIds);
        if (!ok) {
            if (state == VoState::TRACKING) {
                setEvent(VoEventType::LOST, format("lost: %d relative-pose inliers", inliers));
                lostThisFrame = true;
                loseTracking(false);
            }
            return false;
        }
        state = VoState::TRACKING;
        f2fPose = StampedPose::fromRotation(t, c, R);
        lastCovariance = Matx66d::eye() * 1e-4;  // the baseline has no covariance model
        return true;
    }
    StampedPose f2fPose;

    // --- output and fusion -----------------------------------------------------------------------------
    StampedPose outputPose(double t, const Matx33d& R, const Vec3d& c) const {
        if (fusingImu) {
            const StampedPose V = ekf.visionFrame();
            const double lambda = ekf.state().scale;
            return StampedPose::fromRotation(t, V.position + V.rotation() * (toVisionFrame(c) * (1.0 / lambda)),
                                             V.rotation() * (visionKeyR.t() * R));
        }
        return segment.apply(t, R, c);
    }

    Vec3d outputPoint(const Vec3d& X) const {
        if (fusingImu) {
            const StampedPose V = ekf.visionFrame();
            return V.position + V.rotation() * (toVisionFrame(X) * (1.0 / ekf.state().scale));
        }
        return segment.s * (segment.R * X) + segment.t;
    }

    // The EKF's vision frame in the VO segment's coordinates: the segment start, or with relativeVisionUpdates the
    // last keyframe the EKF cloned.
    Matx33d visionKeyR = Matx33d::eye();
    Vec3d visionKeyC;
    bool relativeStarted = false;  // the segment's VO poses go to the EKF relative to keyframes
    Vec3d toVisionFrame(const Vec3d& X) const { return visionKeyR.t() * (X - visionKeyC); }
    /** The window covariance (rotation in the camera frame, position in segment coordinates) in the vision frame. */
    Matx66d visionCovariance(const Matx66d& c) const {
        Matx66d J = Matx66d::eye();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) J(3 + i, 3 + j) = visionKeyR(j, i);
        return J * c * J.t();
    }
    /** With relativeVisionUpdates, a frame the window keeps fixed becomes the EKF's vision frame (a clone). */
    void moveVisionKeyframe(const Matx33d& R, const Vec3d& c) {
        if (!options.relativeVisionUpdates || !newestIsKeyframe) return;
        if (!relativeStarted && !(std::sqrt(ekf.covariance()(15, 15)) < options.relativeUpdateScaleSigma)) return;
        relativeStarted = true;
        ekf.setVisionKeyframe();
        visionKeyR = R;
        visionKeyC = c;
        segmentPath = 0;  // the drift allowance counts from the reference
        segmentFrames = 0;
    }

    bool pendingImuGap = false;  // an IMU gap seen by feedImu, reported with the next frame
    void fuseImuTo(double t) {
        if (!fusingImu || !ekf.isInitialized()) return;
        const int gaps = ekf.imuGaps();
        if (t > ekf.state().t) ekf.propagateTo(t);
        if (ekf.imuGaps() > gaps || pendingImuGap) setEvent(VoEventType::IMU_GAP, "imu gap");
        pendingImuGap = false;
    }

    int gatedInARow = 0;
    double segmentScale = 1;  // EKF scale at the segment start
    double segmentPath = 0;
    int segmentFrames = 0;
    Vec3d lastSegmentPosition;
    bool haveEkfRotation = false;
    Matx33d lastEkfRotation;
    detail::FusionRestartPolicy restartPolicy{options.maxFusionRestarts, options.fusionRestartWindow};
    /** Counts a fusion restart; too many in fusionRestartWindow seconds end the fusion (see maxFusionRestarts). */
    void noteFusionRestart(double t) {
        if (!restartPolicy.noteRestart(t)) return;
        addEvent(VoEventType::FUSION_ABANDONED, format("imu fusion abandoned after %d restarts in %.1f s: vision only "
                                                       "from here", restartPolicy.restarts(), restartPolicy.burstSeconds(t)));
        fusingImu = false;  // the vision-only segment continues from the last output pose
        goodOut = 0;  // ... but not with the fused velocity, which is what went wrong: the VO's own unit scale
    }

    void finishFrame(double t, int64 t0, bool posed) {
        const int64 tick = getTickCount();
        result.state = lostThisFrame ? VoState::LOST : state;
        lostThisFrame = false;
        result.tracks = (int)tracker.features().size();
        if (posed) {
            const bool useWindow = options.method == VoMethod::WINDOW;
            const Matx33d R = useWindow ? window.frames.back().R : f2fPose.rotation();
            const Vec3d c = useWindow ? window.frames.back().c : f2fPose.position;
            if (fusingImu && useWindow && ekf.hasVisionFrame()) {
                Matx66d cov = visionCovariance(lastCovariance * options.visionCovarianceScale);
                segmentPath += norm(c - lastSegmentPosition);
                lastSegmentPosition = c;
                ++segmentFrames;
                const double rotDrift = options.visionRotationDrift * options.visionRotationDrift * segmentFrames;
                const double posDrift = std::pow(options.visionDriftRate * segmentPath, 2);
                for (int i = 0; i < 3; ++i) {
                    cov(i, i) += rotDrift;
                    cov(3 + i, 3 + i) += posDrift;
                }
                const Quatd q = Quatd::createFromRotMat(visionKeyR.t() * R);
                const bool accepted = ekf.updateVisionPose(toVisionFrame(c), q, cov);
                const double lambda = ekf.state().scale;
                if (!(lambda > segmentScale / 3 && lambda < segmentScale * 3) || !std::isfinite(norm(ekf.state().p))) {
                    // The scale ran away from its initial value (the VO broke or the fusion diverged): restart.
                    addEvent(VoEventType::SCALE_RESTART, format("scale %.3g left [%.3g, %.3g]: restarting", lambda,
                                                                segmentScale / 3, segmentScale * 3));
                    lostThisFrame = true;
                    loseTracking(false);
                    gatedInARow = 0;
                    noteFusionRestart(t);
                } else if (accepted) {
                    gatedInARow = 0;
                    moveVisionKeyframe(R, c);
                } else {
                    addEvent(VoEventType::VO_UPDATE_GATED, "vo update gated");
                    if (++gatedInARow >= options.maxGatedUpdates) {
                        // VO and EKF disagree for too long: start a new VO segment (and vision frame) from here.
                        addEvent(VoEventType::FUSION_INCONSISTENT, "vo and imu inconsistent: restarting");
                        lostThisFrame = true;
                        loseTracking(false);
                        gatedInARow = 0;
                        noteFusionRestart(t);
                    }
                }
            }
            result.pose = fusingImu && ekf.hasVisionFrame() ? ekf.cameraPose() : (useWindow ? outputPose(t, R, c) : f2fPose);
            result.pose.t = t;
            result.covariance = fusingImu ? cameraCovariance() : outputCovariance(lastCovariance);
            result.poseValid = true;
            prevOut = lastOut;
            lastOut = result.pose;
            ++goodOut;
        } else if (fusingImu && ekf.isInitialized()) {
            result.pose = ekf.cameraPose();
            result.pose.t = t;
            result.covariance = cameraCovariance();
            result.poseValid = true;
        }
        result.scale = fusingImu ? (ekf.hasVisionFrame() ? ekf.state().scale : 1.0) : 1.0 / segment.s;
        if (fusingImu && ekf.isInitialized()) {
            lastEkfRotation = ekf.cameraPose().rotation();
            haveEkfRotation = true;
        }
        result.timing.fusionMs = fusingImu ? msSince(tick) : 0.0;
        result.timing.totalMs = msSince(t0);
    }

    Matx66d outputCovariance(const Matx66d& c) const {
        // Rotation stays in the camera frame; the position is rotated and scaled into the output frame.
        Matx66d J = Matx66d::eye();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) J(3 + i, 3 + j) = segment.s * segment.R(i, j);
        return J * c * J.t();
    }

    Matx66d cameraCovariance() const {
        // Body attitude error (body frame) -> camera frame; the position error of the body stands for the camera's.
        const Matx<double, 16, 16> P = ekf.covariance();
        const Matx33d& R_BC = options.ekf.R_BC;
        Matx66d J = Matx66d::zeros(), Pb;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                Pb(i, j) = P(6 + i, 6 + j);
                Pb(i, 3 + j) = P(6 + i, j);
                Pb(3 + i, j) = P(i, 6 + j);
                Pb(3 + i, 3 + j) = P(i, j);
                J(i, j) = R_BC(j, i);
                J(3 + i, 3 + j) = i == j ? 1 : 0;
            }
        return J * Pb * J.t();
    }

    void feedImu(double t, const Vec3d& gyro, const Vec3d& acc) {
        if (!fusingImu) return;
        if (!std::isfinite(t) || !std::isfinite(norm(gyro)) || !std::isfinite(norm(acc)))
            CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImu: t, gyro and acc must be finite");
        if (!(t > lastImuTime))
            CV_Error_(Error::StsBadArg, ("OmniVisualOdometry::feedImu: t=%.9f does not increase (previous %.9f)", t,
                                         lastImuTime));
        lastImuTime = t;
        ImuSample s;
        s.t = t;
        s.gyro = gyro;
        s.acc = acc;
        if (ekf.isInitialized()) {
            const int gaps = ekf.imuGaps();
            ekf.propagate(s);
            pendingImuGap = pendingImuGap || ekf.imuGaps() > gaps;
            return;
        }
        imuInit.push_back(s);
        if (imuInit.back().t - imuInit.front().t < options.imuInitSeconds) return;
        try {
            ekf.initializeAtRest(imuInit);
        } catch (const cv::Exception&) {
            // Not at rest yet: slide the window by half.
            imuInit.erase(imuInit.begin(), imuInit.begin() + imuInit.size() / 2);
            imuNotAtRest = true;
        }
    }
    bool imuNotAtRest = false;
    void setWaitingForImuEvent() {
        if (imuNotAtRest) setEvent(VoEventType::IMU_NOT_AT_REST, "imu not at rest: waiting for the IMU initialisation");
        else setEvent(VoEventType::WAITING_FOR_IMU, "waiting for the IMU initialisation");
    }
    /** The frame's only event (replaces what an earlier stage of the frame reported). */
    void setEvent(VoEventType type, const std::string& message) { result.events.assign(1, VoEvent{type, message}); }
    /** One more event of the frame. */
    void addEvent(VoEventType type, const std::string& message) { result.events.push_back(VoEvent{type, message}); }

    std::vector<Vec3d> scratch1, scratch2;
    std::vector<int> scratchIdx;
    std::vector<double> scratchAngles;
};

OmniVisualOdometry::OmniVisualOdometry(const CameraModel& camera, const OmniVoOptions& options, const Mat& mask) {
    options.validate();
    if (!mask.empty() && mask.size() != camera.imageSize())
        CV_Error_(Error::StsBadSize, ("OmniVisualOdometry: mask is %dx%d, the camera %dx%d", mask.cols, mask.rows,
                                      camera.imageSize().width, camera.imageSize().height));
    impl_.reset(new Impl(camera, options, mask.empty() ? camera.validMask() : mask));
}

OmniVisualOdometry::~OmniVisualOdometry() = default;

const VoFrameResult& OmniVisualOdometry::feedImage(double t, const Mat& image) { return impl_->feed(t, image); }
void OmniVisualOdometry::feedImu(double t, const Vec3d& gyro, const Vec3d& acc) { impl_->feedImu(t, gyro, acc); }
bool OmniVisualOdometry::updateEkf(const Mat& residual, const Mat& H, const Mat& R) {
    if (!impl_->fusingImu || !impl_->ekf.isInitialized()) return false;
    return impl_->ekf.update(residual, H, R);
}
VoState OmniVisualOdometry::state() const { return impl_->state; }
const VoFrameResult& OmniVisualOdometry::lastResult() const { return impl_->result; }
StampedPose OmniVisualOdometry::pose() const { return impl_->result.pose; }
Matx66d OmniVisualOdometry::poseCovariance() const { return impl_->result.covariance; }
const ImuEkf& OmniVisualOdometry::ekf() const { return impl_->ekf; }
const PointCloudBuffer& OmniVisualOdometry::cloud() const { return impl_->cloud; }
const OmniVoOptions& OmniVisualOdometry::options() const { return impl_->options; }

bool VoFrameResult::hasEvent(VoEventType type) const {
    return std::any_of(events.begin(), events.end(), [type](const VoEvent& e) { return e.type == type; });
}

std::string VoFrameResult::eventText() const {
    std::string text;
    for (const VoEvent& e : events) text += (text.empty() ? "" : "; ") + e.message;
    return text;
}
bool OmniVisualOdometry::isFusingImu() const { return impl_->fusingImu; }

}  // namespace omnivio
}  // namespace cv
