// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "frame_to_frame_odometry.hpp"

namespace cv {
namespace omnivio {
namespace detail {

namespace {

double median(std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

}  // namespace

void FrameToFrameOdometry::configure(double keyframeParallaxRad, double thresholdRad, int iterations, int minInliers,
                                     int capacity) {
    keyframeParallax_ = keyframeParallaxRad;
    threshold_ = thresholdRad;
    iterations_ = iterations;
    minInliers_ = std::max(8, minInliers);
    for (auto* v : {&keyframe_, &nextKeyframe_}) v->reserve(capacity);
    for (auto* v : {&b1_, &b2_}) v->reserve(capacity);
    for (auto* v : {&matchKey_, &matchCur_}) v->reserve(capacity);
    for (auto* v : {&ratios_, &angles_}) v->reserve(capacity);
}

void FrameToFrameOdometry::start(const std::vector<TrackedFeature>& tracked, const std::vector<Vec3d>& bearings,
                                 const Matx33d& R, const Vec3d& c, double unit) {
    keyframe_.clear();
    for (size_t i = 0; i < tracked.size(); ++i)
        if (bearings[i] != Vec3d()) keyframe_.push_back({tracked[i].id, bearings[i], 0.0});
    R_ = R;
    c_ = c;
    unit_ = unit;
    started_ = true;
}

bool FrameToFrameOdometry::track(const std::vector<TrackedFeature>& tracked, const std::vector<Vec3d>& bearings,
                                 Matx33d& R, Vec3d& c, int& inliers, std::vector<int64>& outlierIds) {
    inliers = 0;
    outlierIds.clear();
    b1_.clear();
    b2_.clear();
    matchKey_.clear();
    matchCur_.clear();
    for (size_t a = 0, b = 0; a < keyframe_.size() && b < tracked.size();) {  // both sorted by id
        if (keyframe_[a].id < tracked[b].id)
            ++a;
        else if (keyframe_[a].id > tracked[b].id)
            ++b;
        else {
            if (bearings[b] != Vec3d()) {
                b1_.push_back(keyframe_[a].bearing);
                b2_.push_back(bearings[b]);
                matchKey_.push_back((int)a);
                matchCur_.push_back((int)b);
            }
            ++a;
            ++b;
        }
    }
    if ((int)b1_.size() < minInliers_) return false;
    RelativePose rp;
    if (!estimateRelativePose(b1_, b2_, threshold_, iterations_, rp) || rp.inlierCount < minInliers_) return false;
    inliers = rp.inlierCount;
    // Scale: distances known at the keyframe against the unit-baseline triangulation.
    ratios_.clear();
    angles_.clear();
    bool anyKnown = false;
    for (size_t i = 0; i < b1_.size(); ++i) {
        if (!rp.inliers[i]) {
            outlierIds.push_back(tracked[matchCur_[i]].id);
            continue;
        }
        angles_.push_back(std::acos(std::min(1.0, b1_[i].dot(rp.R_12 * b2_[i]))));
        const double known = keyframe_[matchKey_[i]].distance;
        anyKnown = anyKnown || known > 0;
        double d = 0, parallax = 0;
        if (known > 0 && triangulateMidpoint(b1_[i], b2_[i], rp.R_12, rp.t_12, d, parallax) &&
            parallax > 0.2 * keyframeParallax_)
            ratios_.push_back(known / d);
    }
    double scale = unit_;
    if (anyKnown) {
        if (ratios_.size() < 8) return false;
        scale = median(ratios_);
    }
    R = R_ * rp.R_12;
    c = c_ + R_ * (scale * rp.t_12);
    // A frame with enough parallax becomes the keyframe and stores its feature distances.
    if (angles_.empty() || median(angles_) < keyframeParallax_) return true;
    nextKeyframe_.clear();
    for (size_t i = 0, m = 0; i < tracked.size(); ++i) {
        if (bearings[i] == Vec3d()) continue;
        double distance = 0;
        while (m < matchCur_.size() && matchCur_[m] < (int)i) ++m;
        if (m < matchCur_.size() && matchCur_[m] == (int)i && rp.inliers[m]) {
            double d = 0, parallax = 0;
            if (triangulateMidpoint(b1_[m], b2_[m], rp.R_12, rp.t_12, d, parallax) &&
                parallax > 0.2 * keyframeParallax_)
                distance = scale * norm(d * b1_[m] - rp.t_12);  // from the new keyframe's centre
        }
        nextKeyframe_.push_back({tracked[i].id, bearings[i], distance});
    }
    keyframe_.swap(nextKeyframe_);
    R_ = R;
    c_ = c;
    unit_ = scale;
    return true;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
