// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The tracking part of OmniVisualOdometry (issue #16): the sliding window of frames and features, the window
// estimator's solve of each frame, the keyframe decision and the triangulation of new features.
#ifndef OPENCV_OMNIVIO_WINDOW_TRACKING_HPP
#define OPENCV_OMNIVIO_WINDOW_TRACKING_HPP

#include "opencv2/omnivio/visual_odometry.hpp"
#include "feature_window.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Every frame is solved; it is kept in the window (a keyframe: its observations stay as constraints) when its
median rotation-compensated parallax to the previous frame exceeds keyframeParallaxDeg or fewer than
keyframeFeatureRatio of the live tracks are in the motion problem; otherwise the next frame replaces it. After
every refineKeyframeInterval keyframes one solve frees all window poses (the amortised bundle adjustment). */
class WindowTracking {
public:
    /** options must outlive the part. */
    WindowTracking(const CameraModel& camera, const OmniVoOptions& options);

    /** The most live features a frame can have: the tracker's maximum plus those replenished in the frame. */
    static int featureCapacity(const OmniVoOptions& options) { return 2 * options.tracker.maxFeatures + 64; }

    FeatureWindow& window() { return window_; }
    /** The estimator's pixel-to-ray-angle factor at the image centre. */
    double radiansPerPixel() const { return estimator_.radiansPerPixel(); }
    /** Empties the window (the VO lost its segment). */
    void clear() { window_.clear(); }
    /** The initialiser filled the window: its newest frame is a keyframe. */
    void startSegment() { newestIsKeyframe_ = true; }
    /** The window keeps the newest frame. */
    bool newestIsKeyframe() const { return newestIsKeyframe_; }

    /** Puts the frame into the window at the predicted pose (replacing the newest frame unless that was a
        keyframe); features the tracker lost are handed to retired(f) first. gyroRotation (may be null): the
        camera rotation since the last frame from the IMU, which replaces the constant-rate rotation guess. */
    template <typename Retired>
    void addFrame(const TrackedFrame& frame, const Matx33d* gyroRotation, Retired&& retired) {
        makeRoomForFrame();
        window_.pushFrame(predict(frame.t, gyroRotation), frame.tracked, frame.bearings, retired);
    }

    /** Solves the newest frame's pose and the depths (mayRefine: the amortised refinement of all window poses
        may run; not with the IMU, whose EKF cloned the keyframes' poses). */
    WindowSolution solve(bool mayRefine);

    /** Removes the features the solve marked as outliers, returning their ids. */
    void removeOutliers(std::vector<int64>& ids) { window_.removeOutliers(ids); }

    /** After an accepted solve: triangulates the features seen for the second time and decides whether the
        window keeps the newest frame (inWindow features in the motion problem out of liveTracks). */
    void completeFrame(int inWindow, size_t liveTracks);

    /** The segment point of a feature the tracker lost if it is good for the cloud (triangulated, seen in >= 3
        frames, not an outlier, cloudParallaxDeg of parallax between its anchor and last frames). */
    bool cloudPoint(const WindowFeature& f, Vec3d& X) const;

private:
    void makeRoomForFrame();
    WindowFrame predict(double t, const Matx33d* gyroRotation) const;
    void triangulateNewFeatures();

    const OmniVoOptions& options_;
    WindowEstimator estimator_;
    FeatureWindow window_;
    bool newestIsKeyframe_ = true;
    int keyframesSinceRefine_ = 0;  // keyframes kept since the last window refinement (refineKeyframeInterval)
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
