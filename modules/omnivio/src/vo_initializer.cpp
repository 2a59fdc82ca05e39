// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "vo_initializer.hpp"
#include "frame_report.hpp"
#include "so3.hpp"

namespace cv {
namespace omnivio {
namespace detail {

namespace {

// The initialisation refines the two-view RANSAC model only when the model's median parallax reaches this share
// of initParallaxDeg (the unrefined rotation is within a small fraction of the threshold of the refined one).
const double kUnrefinedParallaxShare = 0.8;
// ... and runs the RANSAC only once the best pure rotation leaves a median ray angle of this share of it.
const double kRotationOnlyShare = 0.25;

void pushCandidate(const TrackedFrame& frame, FeatureWindow& window) {
    WindowFrame candidate;
    candidate.t = frame.t;
    window.pushFrame(candidate, frame.tracked, frame.bearings, [](const WindowFeature&) {});
}

}  // namespace

VoInitializer::VoInitializer(const OmniVoOptions& options, double radiansPerPixel)
    : options_(options), threshold_(options.ransacThresholdPx * radiansPerPixel) {
    imuAtRest_.reserve((size_t)(options.imuInitSeconds * 1000) + 16);
}

void VoInitializer::feedImu(const ImuSample& sample, ImuEkf& ekf) {
    imuAtRest_.push_back(sample);
    if (imuAtRest_.back().t - imuAtRest_.front().t < options_.imuInitSeconds) return;
    try {
        ekf.initializeAtRest(imuAtRest_);
    } catch (const cv::Exception&) {
        // Not at rest yet: slide the window by half.
        imuAtRest_.erase(imuAtRest_.begin(), imuAtRest_.begin() + imuAtRest_.size() / 2);
        imuNotAtRest_ = true;
    }
}

void VoInitializer::reportWaitingForImu(VoFrameResult& result) const {
    if (imuNotAtRest_)
        setEvent(result, VoEventType::IMU_NOT_AT_REST, "imu not at rest: waiting for the IMU initialisation");
    else
        setEvent(result, VoEventType::WAITING_FOR_IMU, "waiting for the IMU initialisation");
}

void VoInitializer::restartFrom(const TrackedFrame& frame, FeatureWindow& window, VisionImuFusion& fusion) const {
    window.clear();
    pushCandidate(frame, window);
    fusion.noteReferenceFrame();
}

bool VoInitializer::tryInitialize(const TrackedFrame& frame, FeatureWindow& window, VisionImuFusion& fusion,
                                  std::vector<int64>& outlierIds, int& triangulated, VoFrameResult& result) {
    // The window holds the reference and at most one candidate, which this frame replaces.
    if (window.frames.size() == 2) window.popNewestFrame();
    pushCandidate(frame, window);
    if (window.frames.size() == 1) {
        fusion.noteReferenceFrame();
        return false;
    }
    collectCorrespondences(window);
    if ((int)referenceRays_.size() < options_.initMinInliers) {
        // Too few of the reference's features are left to ever reach the threshold: start over from here.
        if ((int)referenceRays_.size() < options_.initMinInliers / 2) restartFrom(frame, window, fusion);
        return false;
    }
    RelativePose model;
    if (!findTwoViewModel(model, result)) return false;

    // Segment frame = the current camera; the reference camera sits at x_ref = R_12 x_cur + t_12.
    WindowFrame& reference = window.frames[0];
    reference.R = model.R_12.t();
    reference.c = -(model.R_12.t() * model.t_12);
    WindowFrame& current = window.frames[1];
    current.R = Matx33d::eye();
    current.c = Vec3d();
    triangulated = triangulateInliers(model, window);
    if (triangulated < options_.minTracks) return false;
    window.removeOutliers(outlierIds);
    return true;
}

/** The features seen in the reference (frame 0) and the candidate (frame 1). */
void VoInitializer::collectCorrespondences(const FeatureWindow& window) {
    referenceRays_.clear();
    currentRays_.clear();
    featureIndex_.clear();
    for (size_t j = 0; j < window.features.size(); ++j) {
        const WindowFeature& f = window.features[j];
        if (f.count == 2 && f.obs[0].frame == 0) {
            referenceRays_.push_back(f.obs[0].bearing);
            currentRays_.push_back(f.obs[1].bearing);
            featureIndex_.push_back((int)j);
        }
    }
}

/** The refined two-view model if it has enough inliers and initParallaxDeg of median parallax. */
bool VoInitializer::findTwoViewModel(RelativePose& model, VoFrameResult& result) {
    const std::vector<Vec3d>& b1 = referenceRays_;
    const std::vector<Vec3d>& b2 = currentRays_;
    const double minParallax = deg2rad(options_.initParallaxDeg);
    const int64 ransacStart = getTickCount();
    // While the camera has barely moved, a rotation alone explains the rays, the RANSAC finds no consensus
    // and runs all its iterations (3-8 ms on the indoor flight's first frames). Skip it while the residual of
    // the best rotation is far below the parallax the test below needs: a translation that would reach it
    // moves the omni rays in a pattern (expansion and contraction) a rotation cannot absorb.
    if (rotationOnlyResidual(b1, b2) < kRotationOnlyShare * minParallax) {
        result.timing.motionMs = msSince(ransacStart);
        return false;
    }
    // The refinement costs several times the RANSAC, and most initialisation frames fail the parallax test:
    // refine only when the RANSAC model's median parallax is near the threshold (its rotation is within a
    // fraction of a degree of the refined one), then decide on the refined model.
    bool found = estimateRelativePose(b1, b2, threshold_, options_.ransacIterations, model, false) &&
                 model.inlierCount >= options_.initMinInliers &&
                 medianParallax(model) >= kUnrefinedParallaxShare * minParallax;
    found = found && refineRelativePose(b1, b2, threshold_, model);
    result.timing.motionMs = msSince(ransacStart);  // the two-view RANSAC is the motion stage here
    return found && model.inlierCount >= options_.initMinInliers && !(medianParallax(model) < minParallax);
}

/** Median rotation-compensated angle between the inlier rays of the model (radians). */
double VoInitializer::medianParallax(const RelativePose& model) {
    angles_.clear();
    for (size_t i = 0; i < referenceRays_.size(); ++i)
        if (model.inliers[i])
            angles_.push_back(std::acos(std::min(1.0, referenceRays_[i].dot(model.R_12 * currentRays_[i]))));
    if (angles_.empty()) return 0;
    std::nth_element(angles_.begin(), angles_.begin() + angles_.size() / 2, angles_.end());
    return angles_[angles_.size() / 2];
}

/** Marks the model's outliers and gives the inliers with triangulationParallaxDeg of parallax their depth. */
int VoInitializer::triangulateInliers(const RelativePose& model, FeatureWindow& window) {
    const double minParallax = deg2rad(options_.triangulationParallaxDeg);
    int triangulated = 0;
    for (size_t i = 0; i < featureIndex_.size(); ++i) {
        WindowFeature& f = window.features[featureIndex_[i]];
        if (!model.inliers[i]) {
            f.outlier = true;
            continue;
        }
        double d = 0, parallax = 0;
        if (triangulateMidpoint(referenceRays_[i], currentRays_[i], model.R_12, model.t_12, d, parallax) &&
            parallax > minParallax) {
            f.inverseDepth = 1.0 / d;
            ++triangulated;
        }
    }
    return triangulated;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
