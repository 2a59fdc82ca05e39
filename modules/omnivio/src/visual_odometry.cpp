// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OmniVisualOdometry (thesis 2.2.3): the facade over the pipeline's parts (issue #16): the tracker, the
// initialiser, the window tracking, the vision-IMU fusion, the vision-only output trajectory, the baseline.
#include "precomp.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "frame_report.hpp"
#include "frame_to_frame_odometry.hpp"
#include "option_check.hpp"
#include "output_trajectory.hpp"
#include "relocalizer.hpp"
#include "revisit_anchors.hpp"
#include "so3.hpp"
#include "vision_imu_fusion.hpp"
#include "vo_initializer.hpp"
#include "window_tracking.hpp"

namespace cv {
namespace omnivio {

std::string voStateName(VoState state) {
    switch (state) {
        case VoState::INITIALIZING:
            return "initializing";
        case VoState::TRACKING:
            return "tracking";
        case VoState::LOST:
            return "lost";
    }
    return "unknown";
}

std::string voTrackingStatusName(VoTrackingStatus status) {
    switch (status) {
        case VoTrackingStatus::INITIALIZING:
            return "initializing";
        case VoTrackingStatus::TRACKING:
            return "tracking";
        case VoTrackingStatus::LOST:
            return "lost";
        case VoTrackingStatus::IMU_BRIDGING:
            return "imu-bridging";
        case VoTrackingStatus::REINITIALIZING:
            return "reinitialising";
        case VoTrackingStatus::REJECTED:
            return "rejected";
    }
    return "unknown";
}

std::string voEventTypeName(VoEventType type) {
    switch (type) {
        case VoEventType::DARK_FRAME_SKIPPED:
            return "dark-frame-skipped";
        case VoEventType::FRAME_GAP:
            return "frame-gap";
        case VoEventType::WAITING_FOR_IMU:
            return "waiting-for-imu";
        case VoEventType::IMU_NOT_AT_REST:
            return "imu-not-at-rest";
        case VoEventType::INITIALIZED:
            return "initialized";
        case VoEventType::LOST:
            return "lost";
        case VoEventType::IMU_GAP:
            return "imu-gap";
        case VoEventType::SCALE_RESTART:
            return "scale-restart";
        case VoEventType::VO_UPDATE_GATED:
            return "vo-update-gated";
        case VoEventType::FUSION_INCONSISTENT:
            return "fusion-inconsistent";
        case VoEventType::FUSION_ABANDONED:
            return "fusion-abandoned";
        case VoEventType::FRAME_REJECTED:
            return "frame-rejected";
        case VoEventType::IMU_SAMPLE_REJECTED:
            return "imu-sample-rejected";
        case VoEventType::IMU_SATURATED:
            return "imu-saturated";
        case VoEventType::RELOCALIZED:
            return "relocalized";
        case VoEventType::VI_ALIGNED:
            return "vi-aligned";
    }
    return "unknown";
}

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
    check(restartCheckpointSeconds >= 0, "restartCheckpointSeconds", restartCheckpointSeconds, ">= 0 (0: off)");
    check(relocalizationSeconds >= 0, "relocalizationSeconds", relocalizationSeconds, ">= 0 (0: off)");
    check(relocalizationMinInliers >= 6, "relocalizationMinInliers", relocalizationMinInliers, ">= 6");
    if (revisit.enabled) revisit.validate();
    check(maxCloudPoints >= 1 && maxCloudPoints <= kMaxCloudPoints, "maxCloudPoints", maxCloudPoints,
          "in [1, kMaxCloudPoints=16777216]");
    check.positive("imuMaxGyro", imuMaxGyro);
    check.positive("imuMaxAcc", imuMaxAcc);
    check(imuGyroRange >= 0, "imuGyroRange", imuGyroRange, ">= 0 (0: unknown)");
    check(imuAccRange >= 0, "imuAccRange", imuAccRange, ">= 0 (0: unknown)");
    check(viInitSeconds > 0 && std::isfinite(viInitSeconds), "viInitSeconds", viInitSeconds, "> 0");
    if (useImu) ekf.validate();
    if (useImu && visualInertialInit) viInit.validate();
}

namespace {

/** A VO pose of the current segment: rotation and centre of the camera, 6x6 covariance (rotation first). */
struct VoPose {
    Matx33d R;
    Vec3d c;
    Matx66d covariance;
};

void checkImuSample(double t, const Vec3d& gyro, const Vec3d& acc) {
    if (!std::isfinite(t) || !std::isfinite(cv::norm(gyro)) || !std::isfinite(cv::norm(acc)))
        CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImu: t, gyro and acc must be finite");
}

bool atRange(const Vec3d& v, double range) {
    return range > 0 && (std::abs(v[0]) >= range || std::abs(v[1]) >= range || std::abs(v[2]) >= range);
}

/** Throws for input no frame can come with (a non-finite time, a wrong image); a time going back is not an error
    of the caller but of the sensor, and is rejected per frame (OmniVisualOdometry::Impl::reject). */
void checkImage(double t, const Mat& image, const Size& cameraSize) {
    if (!std::isfinite(t)) CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImage: t is not finite");
    if (image.empty()) CV_Error(Error::StsBadArg, "OmniVisualOdometry::feedImage: image is empty");
    if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
        CV_Error_(Error::StsUnsupportedFormat, ("OmniVisualOdometry::feedImage: image type must be CV_8UC1 or "
                                                "CV_8UC3, got %s",
                                                typeToString(image.type()).c_str()));
    if (image.size() != cameraSize)
        CV_Error_(Error::StsBadSize, ("OmniVisualOdometry::feedImage: image is %dx%d, the camera %dx%d", image.cols,
                                      image.rows, cameraSize.width, cameraSize.height));
}

}  // namespace

/** The pipeline of one frame: IMU propagation, dark-frame and gap checks, tracking and bearings, then one of
    initialisation, window tracking or the baseline, then fusion and output. Each part owns its state. */
struct OmniVisualOdometry::Impl {
    Impl(const CameraModel& cam, const OmniVoOptions& o, const Mat& mask)
        : camera(cam.clone()),
          options(o),
          tracker(o.tracker, mask),
          tracking(*camera, options),
          initializer(options, tracking.radiansPerPixel()),
          fusion(options),
          relocalizer(*camera, 3 * o.ransacThresholdPx * tracking.radiansPerPixel(), 2 * tracking.radiansPerPixel(),
                      o.relocalizationMinInliers, o.ransacIterations),
          revisit(*camera, options.revisit, 3 * o.ransacThresholdPx * tracking.radiansPerPixel(),
                  2 * tracking.radiansPerPixel(), o.ransacIterations),
          cloud(o.maxCloudPoints),
          validMask(mask),
          validPixels(std::max(1, countNonZero(mask))) {
        const int capacity = detail::WindowTracking::featureCapacity(options);
        bearings.reserve(capacity);
        outlierIds.reserve(capacity);
        result.backfill.reserve(1);
        baseline.configure(detail::deg2rad(o.initParallaxDeg), o.ransacThresholdPx * tracking.radiansPerPixel(),
                           o.ransacIterations, o.initMinInliers, capacity);
    }

    Ptr<CameraModel> camera;
    const OmniVoOptions options;  // as the user gave them; the parts keep references to this copy
    FeatureTracker tracker;
    detail::WindowTracking tracking;
    detail::VoInitializer initializer;
    detail::VisionImuFusion fusion;
    detail::Relocalizer relocalizer;  // after a frame gap while fusing (OmniVoOptions::relocalizationSeconds)
    detail::RevisitAnchors revisit;   // anchor maps matched again on revisits (OmniVoOptions::revisit)
    detail::OutputTrajectory output;
    detail::FrameToFrameOdometry baseline;
    PointCloudBuffer cloud;

    VoState state = VoState::INITIALIZING;
    VoFrameResult result;
    bool lostThisFrame = false;  // reported as LOST in this frame's result (the state is INITIALIZING again)
    int64 frameCount = 0;
    double lastImageTime = -std::numeric_limits<double>::infinity();
    double lastImuTime = -std::numeric_limits<double>::infinity();
    std::vector<Vec3d> bearings;  // of the tracker's features in this frame
    std::vector<int64> outlierIds;
    const Mat validMask;  // the mirror area, for the over-exposure test
    const int validPixels;
    Mat grey, saturated;  // buffers of the image tests
    int segment = -1;     // the current VO segment (VoFrameResult::segment)
    double lastTrackedTime = -std::numeric_limits<double>::infinity();  // the last frame with a usable image
    // IMU samples since the last frame: dropped (time not increasing, spike) and at the full scale.
    int imuOutOfOrder = 0, imuSpikes = 0, imuSaturated = 0;
    // The relocalisation: the last tracked image, the map taken from it at a gap, the end of the attempts.
    Mat lastTrackedImage;
    std::vector<Point2f> mapPixels;
    std::vector<Vec3d> mapPoints;
    double relocalizeUntil = -std::numeric_limits<double>::infinity();

    // --- the frame ---------------------------------------------------------------------------------------
    const VoFrameResult& feed(double t, const Mat& image) {
        const int64 start = getTickCount();
        checkImage(t, image, camera->imageSize());
        if (!(t > lastImageTime)) return reject(t);
        beginFrame(t);
        fusion.propagateTo(t, result);
        const char* unusable = unusableImage(image);
        if (unusable) {
            detail::setEvent(result, VoEventType::DARK_FRAME_SKIPPED, format("%s frame skipped", unusable));
            finishFrame(t, start, false, VoPose(), true);
            return result;
        }
        // The gap counts from the last usable image: after a blackout the old tracks are stale.
        const double gap = t - lastTrackedTime;
        lastTrackedTime = t;
        if (gap > options.maxFrameGap && state != VoState::INITIALIZING) {
            detail::setEvent(result, VoEventType::FRAME_GAP, format("frame gap %.3f s: restarting", gap));
            rememberMap(t, t - gap);
            loseSegment(true);
        } else if (gap > options.maxFrameGap && std::isfinite(gap)) {
            tracker.reset();  // initialising: the reference frame's tracks are stale, the initialiser starts over
        }
        const detail::TrackedFrame frame{t, trackFeatures(image), bearings};
        if (state == VoState::INITIALIZING) relocalize(t, image);    // before the new segment takes the EKF's frame
        if (state == VoState::TRACKING) reviseAgainstAnchor(image);  // before this frame's VO pose is fused
        keepForRelocalization(image);
        VoPose pose;
        bool posed = false;
        if (options.method == VoMethod::FRAME_TO_FRAME)
            posed = frameToFrame(frame, pose);
        else if (state == VoState::TRACKING)
            posed = trackWindow(frame, pose);
        else
            posed = initialize(frame, pose);
        finishFrame(t, start, posed, pose);
        if (posed) storeAnchor(image);  // rare (RevisitOptions::maxAnchors): outside the frame's timing
        return result;
    }

    /** Starts this frame's result. */
    void beginFrame(double t) {
        result = VoFrameResult();
        result.frame = frameCount++;
        result.t = t;
        result.segment = segment;
        lastImageTime = t;
    }

    /** A frame whose time does not increase: reported, nothing else changes (the IMU counts stay for the next). */
    const VoFrameResult& reject(double t) {
        const double previous = lastImageTime;
        result = VoFrameResult();
        result.frame = frameCount++;
        result.t = t;
        result.state = state;
        result.status = VoTrackingStatus::REJECTED;
        result.segment = segment;
        result.tracks = (int)tracker.features().size();
        detail::setEvent(result, VoEventType::FRAME_REJECTED,
                         format("timestamp %.6f does not increase (previous %.6f): frame rejected", t, previous));
        return result;
    }

    /** "dark", "blank" or "over-exposed" for an image that cannot be tracked, else nullptr. Over-exposed: more
        than half of the mirror area saturated (>= 250). */
    const char* unusableImage(const Mat& image) {
        Scalar mean, stddev;
        meanStdDev(image, mean, stddev);
        if (mean[0] < options.darkFrameLevel) return "dark";
        if (stddev[0] < options.darkFrameLevel) return "blank";
        const Mat* g = &image;
        if (image.channels() == 3) {
            cvtColor(image, grey, COLOR_BGR2GRAY);
            g = &grey;
        }
        compare(*g, 250, saturated, CMP_GE);
        bitwise_and(saturated, validMask, saturated);
        return countNonZero(saturated) * 2 > validPixels ? "over-exposed" : nullptr;
    }

    /** Tracks the features and lifts them to bearings through the calibrated model (zero: no bearing). */
    const std::vector<TrackedFeature>& trackFeatures(const Mat& image) {
        const std::vector<TrackedFeature>& tracked = tracker.track(image);
        result.timing.featuresMs = tracker.lastStats().detectMs;
        result.timing.flowMs = tracker.lastStats().flowMs;
        bearings.resize(tracked.size());
        for (size_t i = 0; i < tracked.size(); ++i) {
            Vec3d b;
            bearings[i] = camera->unproject(Point2d(tracked[i].pixel), b) ? b : Vec3d();
        }
        return tracked;
    }

    /** The VO segment ends: the next frames initialise a new one (resetTracker: the tracks are lost too). */
    void loseSegment(bool resetTracker) {
        lostThisFrame = true;
        state = VoState::INITIALIZING;
        tracking.clear();
        if (resetTracker) tracker.reset();
        baseline.stop();
    }

    // --- relocalisation after a frame gap (OmniVoOptions::relocalizationSeconds) ----------------------------
    bool relocalizing() const { return options.relocalizationSeconds > 0 && fusion.isFusing(); }

    void keepForRelocalization(const Mat& image) {
        if (relocalizing() && options.method == VoMethod::WINDOW) image.copyTo(lastTrackedImage);
    }

    /** At a gap (time t, the last tracked image at mapTime): the window's well-triangulated features that the
        tracker still had in that image, in the EKF's world. */
    void rememberMap(double t, double mapTime) {
        if (!relocalizing() || !fusion.outputsEkfPose() || lastTrackedImage.empty()) return;
        collectMap();
        relocalizer.remember(mapTime, lastTrackedImage, mapPixels, mapPoints);
        relocalizeUntil = t + options.relocalizationSeconds;
    }

    /** mapPixels, mapPoints: the tracker's pixels of the window's well-triangulated features, in the EKF's world. */
    void collectMap() {
        const std::vector<WindowFeature>& features = tracking.window().features;  // sorted by id
        mapPixels.clear();
        mapPoints.clear();
        for (const TrackedFeature& tf : tracker.features()) {
            const auto f = std::lower_bound(features.begin(), features.end(), tf.id,
                                            [](const WindowFeature& w, int64 id) { return w.id < id; });
            Vec3d X;
            if (f == features.end() || f->id != tf.id || !tracking.cloudPoint(*f, X)) continue;
            mapPixels.push_back(tf.pixel);
            mapPoints.push_back(fusion.outputPoint(X));
        }
    }

    /** While the new segment initialises: the frame against the map, an absolute pose update of the EKF. */
    void relocalize(double t, const Mat& image) {
        if (!relocalizer.hasMap()) return;
        if (t > relocalizeUntil || !fusion.isPropagating()) return relocalizer.forget();
        detail::Relocalization found;
        if (!relocalizer.relocalize(image, fusion.ekf().cameraPose(), found)) return;
        const Vec3d before = fusion.ekf().cameraPose().position;
        if (!fusion.updateCameraPose(found.pose.R_WC, found.pose.c_W, found.pose.covariance)) return;
        detail::addEvent(result, VoEventType::RELOCALIZED,
                         format("relocalized against the map of t=%.3f: %d inliers of %d matches (%d predicted), "
                                "position corrected by %.3f m",
                                relocalizer.mapTime(), found.pose.inlierCount, found.matched, found.predicted,
                                cv::norm(fusion.ekf().cameraPose().position - before)));
    }

    // --- map reuse on revisits (OmniVoOptions::revisit) ---------------------------------------------------------
    bool usesAnchors() const {
        return options.revisit.enabled && options.method == VoMethod::WINDOW && fusion.outputsEkfPose();
    }

    /** A tracked, fused frame while the EKF is still certain: its map becomes an anchor. */
    void storeAnchor(const Mat& image) {
        if (!usesAnchors() || state != VoState::TRACKING) return;
        const StampedPose camera = fusion.ekf().cameraPose();
        const Matx66d covariance = fusion.cameraCovariance();
        if (!revisit.wantsAnchor(camera, covariance)) return;
        collectMap();
        if (!revisit.addAnchor(image, camera, covariance, mapPixels, mapPoints)) return;
        detail::addEvent(result, VoEventType::RELOCALIZED,
                         format("revisit anchor %zu stored: %zu points, position sigma %.3f m, rotation sigma %.4f rad",
                                revisit.size() - 1, mapPoints.size(),
                                std::sqrt(covariance(3, 3) + covariance(4, 4) + covariance(5, 5)),
                                std::sqrt(covariance(0, 0) + covariance(1, 1) + covariance(2, 2))));
    }

    /** Near an old anchor: the frame against its map, an absolute pose update of the EKF behind the NIS gate. */
    void reviseAgainstAnchor(const Mat& image) {
        if (!usesAnchors()) return;
        const StampedPose predicted = fusion.ekf().cameraPose();
        const int anchor = revisit.nearAnchor(predicted);
        detail::RevisitMeasurement m;
        if (anchor < 0 || !revisit.attemptDue(frameCount) || !revisit.relocalize(anchor, image, predicted, m)) return;
        const double nis = detail::poseNis(predicted, fusion.cameraCovariance(), m.R_WC, m.c_W, m.covariance);
        const bool fused = revisit.passesGate(nis) && fusion.updateCameraPose(m.R_WC, m.c_W, m.covariance);
        revisit.count(nis, fused);
        detail::addEvent(result, VoEventType::RELOCALIZED,
                         format("revisit anchor %d %s: NIS %.1f, %d inliers of %d matches, position corrected by "
                                "%.3f m",
                                anchor, fused ? "fused" : "rejected", nis, m.inliers, m.matched,
                                fused ? cv::norm(fusion.ekf().cameraPose().position - predicted.position) : 0.0));
    }

    // --- initialisation ------------------------------------------------------------------------------------
    bool initialize(const detail::TrackedFrame& frame, VoPose& pose) {
        if (fusion.isWaitingForImu()) {
            if (result.events.empty()) initializer.reportWaitingForImu(result);
            return false;
        }
        int triangulated = 0;
        if (!initializer.tryInitialize(frame, tracking.window(), fusion, outlierIds, triangulated, result))
            return false;
        tracker.remove(outlierIds);
        result.outliers = (int)outlierIds.size();
        startSegment(frame.t, tracking.window().frames[0]);
        state = VoState::TRACKING;
        detail::addEvent(result, VoEventType::INITIALIZED, "initialized");
        result.inWindow = triangulated;
        pose = newestWindowPose(Matx66d::eye() * 1e-4);
        return true;
    }

    /** The new segment's output frame: the EKF's vision frame (IMU) or a similarity continuing the last motion. */
    void startSegment(double t, const WindowFrame& ref) {
        const double baseline = cv::norm(ref.c);  // 1 by construction
        if (fusion.isFusing()) {
            fusion.startSegment(baseline);
            output.startFusedSegment();
        } else {
            output.startSegment(t, ref, baseline);
        }
        result.segment = ++segment;
        tracking.startSegment();
        relocalizer.forget();  // the new segment has its frame
        result.backfill.assign(1, outputPose(ref.t, ref.R, ref.c));
    }

    // --- window tracking -------------------------------------------------------------------------------------
    bool trackWindow(const detail::TrackedFrame& frame, VoPose& pose) {
        int64 tick = getTickCount();
        Matx33d gyroRotation;
        const bool haveGyro = fusion.rotationSinceLastFrame(gyroRotation);
        tracking.addFrame(frame, haveGyro ? &gyroRotation : nullptr,
                          [this](const WindowFeature& f) { retireToCloud(f); });
        const double bookkeepingMs = detail::msSince(tick);
        tick = getTickCount();
        const WindowSolution sol = tracking.solve(!fusion.isFusing());
        result.timing.motionMs = detail::msSince(tick);
        tick = getTickCount();
        result.inWindow = sol.features - sol.outliers;
        result.outliers = sol.outliers;
        result.rmsPx = sol.finalRmsPx;
        if (!sol.success || result.inWindow < options.minTracks) {
            detail::setEvent(result, VoEventType::LOST,
                             format("lost: %d features in the motion problem", result.inWindow));
            loseSegment(false);
            initializer.restartFrom(frame, tracking.window(), fusion);  // this frame becomes the new reference
            result.timing.depthMs = bookkeepingMs + detail::msSince(tick);
            return false;
        }
        tracking.removeOutliers(outlierIds);
        tracker.remove(outlierIds);  // frame.tracked is the tracker's list: the keyframe test counts what is left
        tracking.completeFrame(result.inWindow, frame.tracked.size());
        result.timing.depthMs = bookkeepingMs + detail::msSince(tick);
        pose = newestWindowPose(sol.covariance);
        return true;
    }

    VoPose newestWindowPose(const Matx66d& covariance) {
        const WindowFrame& newest = tracking.window().frames.back();
        return VoPose{newest.R, newest.c, covariance};
    }

    /** A feature the tracker lost: into the cloud if it was well triangulated. */
    void retireToCloud(const WindowFeature& f) {
        Vec3d X;
        if (!tracking.cloudPoint(f, X)) return;
        const Vec3d w = outputPoint(X);
        cloud.add(Point3f((float)w[0], (float)w[1], (float)w[2]));
    }

    // --- the baseline (frame to frame) -----------------------------------------------------------------------
    bool frameToFrame(const detail::TrackedFrame& frame, VoPose& pose) {
        if (fusion.isWaitingForImu()) {
            initializer.reportWaitingForImu(result);
            return false;
        }
        const int64 tick = getTickCount();
        if (!baseline.started()) {
            startBaseline(frame);
            return false;
        }
        int inliers = 0;
        const bool ok = baseline.track(frame.tracked, frame.bearings, pose.R, pose.c, inliers, outlierIds);
        result.timing.motionMs = detail::msSince(tick);
        result.inWindow = inliers;
        result.outliers = (int)outlierIds.size();
        tracker.remove(outlierIds);
        if (!ok) {
            if (state == VoState::TRACKING) {
                detail::setEvent(result, VoEventType::LOST, format("lost: %d relative-pose inliers", inliers));
                loseSegment(false);
            }
            return false;
        }
        state = VoState::TRACKING;
        pose.covariance = Matx66d::eye() * 1e-4;  // the baseline has no covariance model
        return true;
    }

    /** The baseline's keyframe is this frame, at the last output pose after a loss (with the last step's length
        as its unit), else at the origin. */
    void startBaseline(const detail::TrackedFrame& frame) {
        Matx33d R = Matx33d::eye();
        Vec3d c;
        double unit = 1;
        output.lastStep(R, c, unit);
        baseline.start(frame.tracked, frame.bearings, R, c, std::max(unit, 1e-6));
        state = VoState::INITIALIZING;
        result.segment = ++segment;
    }

    // --- fusion and output -----------------------------------------------------------------------------------
    void finishFrame(double t, int64 start, bool posed, const VoPose& pose, bool unusable = false) {
        const int64 tick = getTickCount();
        result.state = lostThisFrame ? VoState::LOST : state;
        result.tracks = (int)tracker.features().size();
        if (posed)
            reportPose(t, pose);
        else if (fusion.isPropagating())
            reportEkfPose(t);
        result.status = frameStatus(posed, unusable);
        lostThisFrame = false;
        reportImuSamples();
        result.scale = fusion.isFusing() ? fusion.scale() : output.scale();
        fusion.endFrame();
        result.timing.fusionMs = fusion.isFusing() ? detail::msSince(tick) : 0.0;
        result.timing.totalMs = detail::msSince(start);
    }

    /** A posed frame: fused into the EKF (window poses with the IMU), then the output pose and covariance. */
    void reportPose(double t, const VoPose& pose) {
        const bool useWindow = options.method == VoMethod::WINDOW;
        if (useWindow && fusion.outputsEkfPose()) fuse(t, pose);
        if (fusion.outputsEkfPose())
            result.pose = fusion.ekf().cameraPose();
        else
            result.pose = useWindow ? outputPose(t, pose.R, pose.c) : StampedPose::fromRotation(t, pose.c, pose.R);
        result.pose.t = t;
        result.covariance = fusion.isFusing() ? fusion.cameraCovariance() : output.covariance(pose.covariance);
        result.poseValid = true;
        output.record(result.pose);
    }

    VoTrackingStatus frameStatus(bool posed, bool unusable) const {
        if (lostThisFrame) return VoTrackingStatus::LOST;
        if (posed) return VoTrackingStatus::TRACKING;
        if (unusable && result.poseValid) return VoTrackingStatus::IMU_BRIDGING;
        if (segment < 0) return VoTrackingStatus::INITIALIZING;
        return unusable ? VoTrackingStatus::LOST : VoTrackingStatus::REINITIALIZING;
    }

    /** The IMU samples dropped or saturated since the last frame, as events of this one. */
    void reportImuSamples() {
        if (imuOutOfOrder + imuSpikes > 0)
            detail::addEvent(result, VoEventType::IMU_SAMPLE_REJECTED,
                             format("imu samples rejected: %d with a time not increasing, %d beyond the limits "
                                    "(spikes)",
                                    imuOutOfOrder, imuSpikes));
        if (imuSaturated > 0)
            detail::addEvent(result, VoEventType::IMU_SATURATED, format("imu saturated: %d samples", imuSaturated));
        imuOutOfOrder = imuSpikes = imuSaturated = 0;
    }

    /** Without a VO pose the EKF's prediction is the frame's pose. */
    void reportEkfPose(double t) {
        result.pose = fusion.ekf().cameraPose();
        result.pose.t = t;
        result.covariance = fusion.cameraCovariance();
        result.poseValid = true;
    }

    void fuse(double t, const VoPose& pose) {
        const detail::FusionOutcome outcome =
            fusion.fuseVisionPose(t, pose.R, pose.c, pose.covariance, tracking.newestIsKeyframe(), result);
        if (outcome == detail::FusionOutcome::RESTART || outcome == detail::FusionOutcome::ABANDONED)
            loseSegment(false);  // a new VO segment (and vision frame) from the next frame
        // Vision only from here, continuing from this pose but not with the fused velocity (what went wrong).
        if (outcome == detail::FusionOutcome::ABANDONED) output.forgetMotion();
    }

    StampedPose outputPose(double t, const Matx33d& R, const Vec3d& c) const {
        return fusion.isFusing() ? fusion.outputPose(t, R, c) : output.pose(t, R, c);
    }

    Vec3d outputPoint(const Vec3d& X) const { return fusion.isFusing() ? fusion.outputPoint(X) : output.point(X); }

    // --- other sensors ---------------------------------------------------------------------------------------
    void feedImu(double t, const Vec3d& gyro, const Vec3d& acc) {
        if (!fusion.isFusing()) return;
        checkImuSample(t, gyro, acc);
        // Not after the last sample, or before the frame time the EKF was already propagated to (late).
        if (!(t > lastImuTime) || (fusion.ekf().isInitialized() && t < fusion.ekf().state().t)) {
            ++imuOutOfOrder;
            return;
        }
        lastImuTime = t;
        if (cv::norm(gyro) > options.imuMaxGyro || cv::norm(acc) > options.imuMaxAcc) {
            ++imuSpikes;  // the EKF integrates the previous sample over the hole
            return;
        }
        if (atRange(gyro, options.imuGyroRange) || atRange(acc, options.imuAccRange)) ++imuSaturated;
        ImuSample s;
        s.t = t;
        s.gyro = gyro;
        s.acc = acc;
        if (fusion.ekf().isInitialized())
            fusion.propagate(s);
        else
            initializer.feedImu(s, fusion.ekf());
    }

    bool updateEkf(const Mat& residual, const Mat& H, const Mat& R) {
        return fusion.isPropagating() && fusion.ekf().update(residual, H, R);
    }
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
    return impl_->updateEkf(residual, H, R);
}
VoState OmniVisualOdometry::state() const { return impl_->state; }
const VoFrameResult& OmniVisualOdometry::lastResult() const { return impl_->result; }
StampedPose OmniVisualOdometry::pose() const { return impl_->result.pose; }
Matx66d OmniVisualOdometry::poseCovariance() const { return impl_->result.covariance; }
const ImuEkf& OmniVisualOdometry::ekf() const { return impl_->fusion.ekf(); }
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
bool OmniVisualOdometry::isFusingImu() const { return impl_->fusion.isFusing(); }
RevisitStats OmniVisualOdometry::revisitStats() const { return impl_->revisit.stats(); }

}  // namespace omnivio
}  // namespace cv
