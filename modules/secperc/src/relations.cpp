// Touching threshold, segment distances and the per-pair relation filter.
#include "segment_distance.hpp"
#include "opencv2/secperc/relations.hpp"
#include "opencv2/secperc/support_plane.hpp"

namespace cv {
namespace secperc {

double touchingThreshold(double z, const TouchingParams& params) {
    return std::max(params.minGap, sensorBand(z, params.sigmas));
}

double segmentDistance(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b, double* depth,
                       int maxQueryPoints) {
    if (a.empty()) CV_Error(cv::Error::StsBadArg, "segmentDistance: a is empty");
    if (b.empty()) CV_Error(cv::Error::StsBadArg, "segmentDistance: b is empty");
    CV_CheckGT(maxQueryPoints, 0, "segmentDistance: maxQueryPoints");
    detail::Bounds boxA(a), boxB(b);
    // the margin grows until the closest pair lies within it (exact from then on)
    for (double margin = std::max(0.05, (double)boxA.gap(boxB));; margin *= 4) {
        detail::ClosestPair c = detail::closestWithin(a, boxA, b, boxB, margin);
        if (std::isfinite(c.distance) || margin > 1e4) {
            if (depth && std::isfinite(c.distance)) *depth = c.depth;
            return c.distance;
        }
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
