// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The sliding window of frames and the features observed in it (internal to OmniVisualOdometry).
#ifndef OPENCV_OMNIVIO_FEATURE_WINDOW_HPP
#define OPENCV_OMNIVIO_FEATURE_WINDOW_HPP

#include "opencv2/omnivio/feature_tracker.hpp"
#include "opencv2/omnivio/window_estimator.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Frames of the window (the last one is the current frame) and the features seen in them, sorted by tracker id.
    Both live in buffers reserved once, so a long run does not allocate. */
// CV_EXPORTS: the unit tests of the parts link it, and OpenCV's own build hides every symbol not exported.
class CV_EXPORTS FeatureWindow {
public:
    /** maxFeatures bounds the live features (the tracker's maximum plus the replenished ones). */
    void reset(int maxFeatures, int windowLength, bool keepAnchors = false);
    /** Empties the window, keeping the sizes of the last reset (a VO restart). */
    void clear() { reset(capacity_, windowLength_, keepAnchors_); }

    std::vector<WindowFrame> frames;
    std::vector<WindowFeature> features;

    /** Appends a frame and merges the tracker's features into the table: known ids get an observation in the new
        frame, new ids become features anchored there, features the tracker no longer has are handed to dying(f)
        and removed. bearings[i] belongs to tracked[i]; features whose bearing is invalid (zero) are skipped. */
    template <typename Dying>
    void pushFrame(const WindowFrame& frame, const std::vector<TrackedFeature>& tracked,
                   const std::vector<Vec3d>& bearings, Dying&& dying);

    /** Removes the newest frame and its observations (the frame was too close to the previous one). Features
        anchored there are removed. */
    void popNewestFrame();

    /** Removes the oldest frame. Features anchored there keep that frame's pose as their own anchor (keepAnchors),
        or are re-anchored at their next observation with the depth of their current 3-D point along the new anchor
        ray (or lose their depth if it is behind). */
    void dropOldestFrame();

    /** Removes the features marked as outliers, returning their ids. */
    void removeOutliers(std::vector<int64>& ids);

    /** World point of a triangulated feature. */
    Vec3d point(const WindowFeature& f) const {
        const WindowFrame& a = anchorFrameOf(frames, f);
        return a.c + (a.R * f.obs[0].bearing) * (1.0 / f.inverseDepth);
    }

    /** Median rotation-compensated angle (radians) between the rays of the features seen in frames i and j. */
    double medianParallax(int i, int j);

private:
    std::vector<WindowFeature> next_;
    std::vector<double> angles_;
    int capacity_ = 0;
    int windowLength_ = 0;
    bool keepAnchors_ = false;
};

/** One frame as the tracker delivered it: its time, the live tracks and their bearings (zero: no valid bearing). */
struct TrackedFrame {
    double t;
    const std::vector<TrackedFeature>& tracked;
    const std::vector<Vec3d>& bearings;
};

template <typename Dying>
void FeatureWindow::pushFrame(const WindowFrame& frame, const std::vector<TrackedFeature>& tracked,
                              const std::vector<Vec3d>& bearings, Dying&& dying) {
    frames.push_back(frame);
    const int k = (int)frames.size() - 1;
    next_.clear();
    size_t a = 0, b = 0;
    // Merge join: features and tracked are both sorted by increasing id.
    while (a < features.size() || b < tracked.size()) {
        const bool haveA = a < features.size(), haveB = b < tracked.size();
        if (haveA && (!haveB || features[a].id < tracked[b].id)) {
            dying(features[a]);
            ++a;
            continue;
        }
        const bool valid = bearings[b] != Vec3d();
        if (haveA && features[a].id == tracked[b].id) {
            WindowFeature& f = features[a];
            if (valid && f.count < kMaxWindow) {
                next_.push_back(f);
                WindowObservation& o = next_.back().obs[next_.back().count++];
                o.frame = k;
                o.pixel = tracked[b].pixel;
                o.bearing = bearings[b];
            } else {
                dying(f);
            }
            ++a;
            ++b;
            continue;
        }
        if (valid && (int)next_.size() < capacity_) {
            next_.emplace_back();
            WindowFeature& f = next_.back();
            f.id = tracked[b].id;
            f.count = 1;
            f.obs[0].frame = k;
            f.obs[0].pixel = tracked[b].pixel;
            f.obs[0].bearing = bearings[b];
        }
        ++b;
    }
    features.swap(next_);
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
