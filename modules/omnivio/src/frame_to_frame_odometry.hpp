// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The plain baseline of issue #5: two-view relative pose on bearings to the last keyframe + scale propagation.
#ifndef OPENCV_OMNIVIO_FRAME_TO_FRAME_ODOMETRY_HPP
#define OPENCV_OMNIVIO_FRAME_TO_FRAME_ODOMETRY_HPP

#include "opencv2/omnivio/feature_tracker.hpp"
#include "opencv2/omnivio/two_view_geometry.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Each frame: 5-point RANSAC between the keyframe and the frame; the translation length comes from the features
    whose distance from the keyframe is known from the previous keyframe pair (median ratio). A frame whose median
    rotation-compensated parallax to the keyframe exceeds keyframeParallax becomes the next keyframe and stores the
    distances of its features. No window, no joint optimisation: the gain of the window estimator shows against it. */
class FrameToFrameOdometry {
public:
    void configure(double keyframeParallaxRad, double thresholdRad, int iterations, int minInliers, int capacity);
    /** Starts over with this frame as keyframe at pose (R, c) and translation unit `unit` for the first pair. */
    void start(const std::vector<TrackedFeature>& tracked, const std::vector<Vec3d>& bearings, const Matx33d& R,
               const Vec3d& c, double unit);
    /** Pose of a new frame; false if the RANSAC failed or no scale could be propagated. */
    bool track(const std::vector<TrackedFeature>& tracked, const std::vector<Vec3d>& bearings, Matx33d& R, Vec3d& c,
               int& inliers, std::vector<int64>& outlierIds);
    /** start() was called since the last stop(). */
    bool started() const { return started_; }
    /** The VO lost its segment: the next frame starts over. */
    void stop() { started_ = false; }

private:
    struct KeyObservation {
        int64 id;
        Vec3d bearing;
        double distance;  // from the keyframe centre, 0 if unknown
    };
    std::vector<KeyObservation> keyframe_, nextKeyframe_;
    std::vector<Vec3d> b1_, b2_;
    std::vector<int> matchKey_, matchCur_;
    std::vector<double> ratios_, angles_;
    Matx33d R_ = Matx33d::eye();
    Vec3d c_;
    bool started_ = false;
    double unit_ = 1, keyframeParallax_ = 0.03, threshold_ = 0.004;
    int iterations_ = 200, minInliers_ = 30;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
