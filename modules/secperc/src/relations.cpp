// Touching threshold, segment distances and the per-pair relation filter.
#include "segment_distance.hpp"
#include "opencv2/secperc/relations.hpp"
#include "opencv2/secperc/support_plane.hpp"

namespace cv {
namespace secperc {

namespace detail {

Bounds::Bounds(const std::vector<cv::Vec3f>& pts) : lo(pts[0]), hi(pts[0]) {
    for (const cv::Vec3f& p : pts)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
}

float Bounds::distance(const cv::Vec3f& p) const {
    float s = 0;
    for (int k = 0; k < 3; ++k) {
        float e = std::max(std::max(lo[k] - p[k], p[k] - hi[k]), 0.f);
        s += e * e;
    }
    return std::sqrt(s);
}

float Bounds::gap(const Bounds& o) const {
    float s = 0;
    for (int k = 0; k < 3; ++k) {
        float e = std::max(std::max(lo[k] - o.hi[k], o.lo[k] - hi[k]), 0.f);
        s += e * e;
    }
    return std::sqrt(s);
}

double closestDistance(const std::vector<cv::Vec3f>& a, const NearestNeighbours& treeB, const std::vector<cv::Vec3f>& b,
                       const Bounds& boxB, double margin, int maxQuery, double* depth) {
    std::vector<int> near;
    for (int i = 0; i < (int)a.size(); ++i)
        if (boxB.distance(a[i]) <= margin) near.push_back(i);
    double best = std::numeric_limits<double>::infinity();
    int bestA = -1, bestB = -1;
    size_t step = near.size() > (size_t)maxQuery ? (near.size() + maxQuery - 1) / maxQuery : 1;
    for (size_t k = 0; k < near.size(); k += step) {
        int j = -1;
        double d = treeB.nearest(a[near[k]], &j);
        if (d < best) {
            best = d;
            bestA = near[k];
            bestB = j;
        }
    }
    if (bestA < 0) return std::numeric_limits<double>::infinity();
    if (depth) *depth = 0.5 * (a[bestA][2] + b[bestB][2]);
    return best;
}

}  // namespace detail

double touchingThreshold(double z, const TouchingParams& params) {
    return std::max(params.minGap, sensorBand(z, params.sigmas));
}

double segmentDistance(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b, double* depth,
                       int maxQueryPoints) {
    if (a.empty()) CV_Error(cv::Error::StsBadArg, "segmentDistance: a is empty");
    if (b.empty()) CV_Error(cv::Error::StsBadArg, "segmentDistance: b is empty");
    CV_CheckGT(maxQueryPoints, 0, "segmentDistance: maxQueryPoints");
    const std::vector<cv::Vec3f>& small = a.size() <= b.size() ? a : b;
    const std::vector<cv::Vec3f>& large = a.size() <= b.size() ? b : a;
    detail::NearestNeighbours tree(large);
    detail::Bounds box(large);
    // the margin grows until a point of the smaller set is near enough to query
    for (double margin = 0.05;; margin *= 4) {
        double d = detail::closestDistance(small, tree, large, box, margin, maxQueryPoints, depth);
        if (std::isfinite(d) && d <= margin) return d;
        if (margin > 100) return d;
    }
}

RelationFilter::RelationFilter(const TouchingParams& params, sec::Relation initial)
    : params_(params), stable_(initial), candidate_(initial) {
    CV_CheckGE(params.minDuration, 1, "RelationFilter: params.minDuration");
    CV_CheckGE(params.releaseFactor, 1.0, "RelationFilter: params.releaseFactor");
}

sec::Relation RelationFilter::observe(int frame, double distance, double depth) {
    double on = touchingThreshold(depth, params_);
    double limit = stable_ == sec::REL_TOUCHING ? on * params_.releaseFactor : on;
    return feed(frame, distance <= limit ? sec::REL_TOUCHING : sec::REL_NOT_TOUCHING);
}

sec::Relation RelationFilter::absent(int frame) {
    changed_ = stable_ != sec::REL_ABSENT;
    if (changed_) runStart_ = frame;
    stable_ = candidate_ = sec::REL_ABSENT;
    runLength_ = 0;
    return stable_;
}

sec::Relation RelationFilter::feed(int frame, sec::Relation raw) {
    changed_ = false;
    if (stable_ == sec::REL_ABSENT) {
        // an object that just appeared: its first relations are taken as they are
        stable_ = candidate_ = raw;
        runStart_ = frame;
        runLength_ = 0;
        changed_ = true;
        return stable_;
    }
    if (raw == stable_) {
        runLength_ = 0;
        candidate_ = stable_;
        return stable_;
    }
    if (raw != candidate_ || runLength_ == 0) {
        candidate_ = raw;
        runStart_ = frame;
        runLength_ = 0;
    }
    if (++runLength_ >= params_.minDuration) {
        stable_ = candidate_;
        runLength_ = 0;
        changed_ = true;
    }
    return stable_;
}

}  // namespace secperc
}  // namespace cv
