// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "window_tracking.hpp"
#include "so3.hpp"

namespace cv {
namespace omnivio {
namespace detail {

WindowTracking::WindowTracking(const CameraModel& camera, const OmniVoOptions& options)
    : options_(options), estimator_(camera, options.window) {
    window_.reset(featureCapacity(options), options.window.windowLength, options.keepAnchors);
}

/** A keyframe stays (the oldest frame leaves a full window); any other newest frame is replaced. */
void WindowTracking::makeRoomForFrame() {
    if (!newestIsKeyframe_) {
        window_.popNewestFrame();
        return;
    }
    if ((int)window_.frames.size() == options_.window.windowLength) window_.dropOldestFrame();
    ++keyframesSinceRefine_;
}

/** Initial guess of the new frame: constant velocity and rotation rate in the segment, or the gyro's rotation. */
WindowFrame WindowTracking::predict(double t, const Matx33d* gyroRotation) const {
    WindowFrame f;
    f.t = t;
    const int n = (int)window_.frames.size();
    const WindowFrame& a = window_.frames[n - 1];
    f.R = a.R;
    f.c = a.c;
    if (n >= 2) {
        const WindowFrame& b = window_.frames[n - 2];
        const double k = (t - a.t) / std::max(1e-9, a.t - b.t);
        f.c = a.c + k * (a.c - b.c);
        const Vec3d w = logSO3(b.R.t() * a.R);
        Matx33d dR;
        Rodrigues(Vec3d(w * k), dR);
        f.R = a.R * dR;
    }
    if (gyroRotation) f.R = a.R * *gyroRotation;
    return f;
}

WindowSolution WindowTracking::solve(bool mayRefine) {
    // The amortised bundle adjustment: after every k-th new keyframe this frame's solve frees the window poses.
    const bool refineNow =
        mayRefine && options_.refineKeyframeInterval > 0 && keyframesSinceRefine_ >= options_.refineKeyframeInterval;
    if (refineNow) keyframesSinceRefine_ = 0;
    return refineNow ? estimator_.refine(window_.frames, window_.features)
                     : estimator_.solve(window_.frames, window_.features);
}

void WindowTracking::completeFrame(int inWindow, size_t liveTracks) {
    triangulateNewFeatures();
    const int n = (int)window_.frames.size();
    newestIsKeyframe_ = n < 2 || window_.medianParallax(n - 2, n - 1) > deg2rad(options_.keyframeParallaxDeg) ||
                        inWindow < options_.keyframeFeatureRatio * (double)liveTracks;
}

/** Features seen in the newest frame and at least once before, without a depth yet: midpoint triangulation
    between their anchor and the newest frame, kept with triangulationParallaxDeg of parallax. */
void WindowTracking::triangulateNewFeatures() {
    const int last = (int)window_.frames.size() - 1;
    const double minParallax = deg2rad(options_.triangulationParallaxDeg);
    for (WindowFeature& f : window_.features) {
        if (f.inverseDepth > 0 || f.count < 2 || f.obs[f.count - 1].frame != last) continue;
        const WindowFrame& a = anchorFrameOf(window_.frames, f);
        const WindowFrame& b = window_.frames[last];
        const Matx33d R_ab = a.R.t() * b.R;
        const Vec3d t_ab = a.R.t() * (b.c - a.c);
        if (cv::norm(t_ab) < 1e-9) continue;
        double d = 0, parallax = 0;
        if (triangulateMidpoint(f.obs[0].bearing, f.obs[f.count - 1].bearing, R_ab, t_ab, d, parallax) &&
            parallax > minParallax)
            f.inverseDepth = 1.0 / d;
    }
}

bool WindowTracking::cloudPoint(const WindowFeature& f, Vec3d& X) const {
    if (f.inverseDepth <= 0 || f.count < 3 || f.outlier) return false;
    const WindowFrame& a = anchorFrameOf(window_.frames, f);
    const WindowFrame& b = window_.frames[f.obs[f.count - 1].frame];
    X = window_.point(f);
    const double parallax = std::acos(std::min(1.0, normalize(X - a.c).dot(normalize(X - b.c))));
    return !(parallax < deg2rad(options_.cloudParallaxDeg));
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
