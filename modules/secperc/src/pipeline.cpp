// SecPerception: support plane -> LCCP segments -> tracks -> filtered touching relations -> SEC.
#include "scene_view.hpp"
#include "segment_distance.hpp"
#include <opencv2/core/utility.hpp>

namespace cv {
namespace secperc {

namespace {

cv::Vec3f chromaOf(const cv::Vec3d& bgr) {
    double s = bgr[0] + bgr[1] + bgr[2] + 1e-6;
    return cv::Vec3f(float(bgr[0] / s), float(bgr[1] / s), float(bgr[2] / s));
}

/** Points, statistics and k-d tree of one segment of the frame. */
struct Segment {
    std::vector<cv::Vec3f> points;
    cv::Vec3d colourSum = cv::Vec3d(0, 0, 0);
    SegmentObservation observation;
    float minHeight = std::numeric_limits<float>::infinity();
    float minHeightDepth = 0;
    std::unique_ptr<detail::NearestNeighbours> tree;
    std::unique_ptr<detail::Bounds> bounds;
};

/** Moves the points of every hand segment into the first one; returns its index or -1. */
int mergeHand(std::vector<Segment>& segs, const std::vector<bool>& isHand) {
    int first = -1;
    for (int i = 0; i < (int)segs.size(); ++i) {
        if (!isHand[i]) continue;
        if (first < 0) {
            first = i;
            continue;
        }
        Segment& h = segs[first];
        h.points.insert(h.points.end(), segs[i].points.begin(), segs[i].points.end());
        if (segs[i].minHeight < h.minHeight) {
            h.minHeight = segs[i].minHeight;
            h.minHeightDepth = segs[i].minHeightDepth;
        }
        segs[i].points.clear();
    }
    return first;
}

double elapsedMs(int64 since) { return (cv::getTickCount() - since) * 1000.0 / cv::getTickFrequency(); }

}  // namespace

SecPerception::SecPerception(const PerceptionParams& params)
    : params_(params),
      tracker_(params.tracker),
      builder_(std::max(params.touching.minDuration, params.tracker.confirmFrames)) {
    builder_.addObject("table");
}

sec::Scene SecPerception::scene(bool withHand) const {
    return detail::sceneWithout(builder_.current(), builder_.names(), supports(), withHand ? -1 : hand_);
}

FrameResult SecPerception::process(const RgbdFrame& frame) {
    int64 start = cv::getTickCount();
    checkOrganizedFrame(frame, "SecPerception::process: frame");
    if (frame.colour.empty())
        CV_Error(cv::Error::StsBadArg, "SecPerception::process: frame.colour is empty (the hand is found by colour)");
    FrameResult result;

    int64 t = cv::getTickCount();
    SupportPlane plane = fitSupportPlane(frame.points, params_.plane);
    cv::Mat exclude = plane.mask.clone();
    for (int v = 0; v < exclude.rows; ++v)
        for (int u = 0; u < exclude.cols; ++u) {
            float h = plane.height.at<float>(v, u);
            if (!(h > 0) || h > params_.maxHeight)
                exclude.at<uchar>(v, u) = 255;  // below the support or far above it: not an object
        }
    result.timing.plane = elapsedMs(t);

    t = cv::getTickCount();
    result.segments = segmentObjects(frame.points, frame.colour, exclude, params_.segmentation);
    result.timing.segmentation = elapsedMs(t);

    // segment statistics; the hand is the segment of the hand's chromaticity
    t = cv::getTickCount();
    double labelMax = 0;
    cv::minMaxLoc(result.segments, nullptr, &labelMax);
    std::vector<Segment> segs((size_t)labelMax);
    for (int v = 0; v < frame.points.rows; ++v)
        for (int u = 0; u < frame.points.cols; ++u) {
            int l = result.segments.at<int>(v, u);
            if (l <= 0) continue;
            Segment& s = segs[l - 1];
            const cv::Vec3f& p = frame.points.at<cv::Vec3f>(v, u);
            s.points.push_back(p);
            s.colourSum += cv::Vec3d(frame.colour.at<cv::Vec3b>(v, u));
            float h = plane.height.at<float>(v, u) - (float)sensorBand(p[2], params_.plane.inlierSigmas);
            if (h < s.minHeight) {
                s.minHeight = h;
                s.minHeightDepth = p[2];
            }
        }
    // every segment of the hand's chromaticity is the hand (LCCP may cut it at the shading terminator)
    cv::Vec3f handChroma = chromaOf(cv::Vec3d(params_.handColour));
    std::vector<bool> isHand(segs.size(), false);
    std::vector<SegmentObservation> observations;
    std::vector<int> observedSeg;
    for (int i = 0; i < (int)segs.size(); ++i) {
        Segment& s = segs[i];
        cv::Vec3d sum(0, 0, 0);
        for (const cv::Vec3f& p : s.points) sum += cv::Vec3d(p);
        s.observation.centroid = cv::Vec3f(sum * (1.0 / s.points.size()));
        s.observation.chroma = chromaOf(s.colourSum);
        s.observation.pixels = (int)s.points.size();
        isHand[i] = params_.handChroma > 0 && cv::norm(s.observation.chroma - handChroma) < params_.handChroma;
        if (!isHand[i]) {
            observations.push_back(s.observation);
            observedSeg.push_back(i);
        }
    }
    int handSeg = mergeHand(segs, isHand);
    std::vector<int> trackIds = tracker_.update(observations);
    // object id of every segment of this frame (-1: unconfirmed)
    std::vector<int> objectOfSeg(segs.size(), -1);
    if (handSeg >= 0) {
        for (size_t i = 0; i < segs.size(); ++i)
            if (isHand[i]) objectOfSeg[i] = -2;  // set to the hand's id below
        if (hand_ < 0) {
            hand_ = builder_.addObject("hand");
            handBorn_ = frame_;
        }
        for (int& o : objectOfSeg)
            if (o == -2) o = hand_;
        handMissed_ = 0;
    } else {
        ++handMissed_;
    }
    for (size_t k = 0; k < trackIds.size(); ++k) {
        if (trackIds[k] < 0) continue;
        if (!objectOfTrack_.count(trackIds[k]))
            objectOfTrack_[trackIds[k]] = builder_.addObject("object_" + std::to_string(trackIds[k] + 1));
        objectOfSeg[observedSeg[k]] = objectOfTrack_[trackIds[k]];
    }
    result.timing.tracking = elapsedMs(t);

    t = cv::getTickCount();
    builder_.beginFrame(frame_);
    const int n = (int)builder_.names().size();
    std::vector<int> segOfObject(n, -1);
    for (int i = 0; i < (int)segs.size(); ++i)
        if (objectOfSeg[i] >= 0 && !isHand[i]) segOfObject[objectOfSeg[i]] = i;
    if (handSeg >= 0) segOfObject[hand_] = handSeg;
    auto present = [&](int id) {
        if (id == 0) return true;
        if (id == hand_) return handMissed_ <= params_.tracker.lostFrames;
        for (const auto& m : objectOfTrack_)
            if (m.second == id) return tracker_.present(m.first);
        return false;
    };
    // the frame an object was first seen: its first relations are dated there, not at its confirmation
    std::vector<int> bornAt(n, 0);
    for (const auto& m : objectOfTrack_) bornAt[m.second] = std::max(0, tracker_.firstFrame(m.first));
    if (hand_ >= 0) bornAt[hand_] = handBorn_;
    auto buildTree = [&](Segment& s) {
        if (!s.tree) {
            s.tree.reset(new detail::NearestNeighbours(s.points));
            s.bounds.reset(new detail::Bounds(s.points));
        }
    };
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            auto key = std::make_pair(i, j);
            auto it = filters_.find(key);
            if (it == filters_.end()) it = filters_.emplace(key, RelationFilter(params_.touching)).first;
            RelationFilter& f = it->second;
            bool wasAbsent = f.relation() == sec::REL_ABSENT;
            if (!present(i) || !present(j)) {
                f.absent(frame_);
            } else if (i == 0 && segOfObject[j] >= 0) {
                const Segment& s = segs[segOfObject[j]];
                f.observe(frame_, std::max(0.f, s.minHeight), s.minHeightDepth);
            } else if (segOfObject[i] >= 0 && segOfObject[j] >= 0) {
                Segment& a = segs[segOfObject[i]];
                Segment& b = segs[segOfObject[j]];
                Segment& small = a.points.size() <= b.points.size() ? a : b;
                Segment& large = a.points.size() <= b.points.size() ? b : a;
                buildTree(large);
                double limit = 2 * params_.touching.releaseFactor * touchingThreshold(3.5, params_.touching);
                double depth = small.observation.centroid[2];
                double d = large.bounds->gap(detail::Bounds(small.points)) > limit
                               ? std::numeric_limits<double>::infinity()
                               : detail::closestDistance(small.points, *large.tree, large.points, *large.bounds, limit,
                                                         params_.touching.maxQueryPoints, &depth);
                f.observe(frame_, d, depth);
            } else {
                continue;  // present but not seen this frame (occluded, lost for a moment): keep the relation
            }
            if (f.changed())
                builder_.set(i, j, f.relation(), wasAbsent ? std::max(bornAt[i], bornAt[j]) : f.changeStart());
        }
    result.sem = builder_.current();
    result.objects = cv::Mat::zeros(frame.points.size(), CV_32SC1);
    result.objects.setTo(1, plane.mask);
    for (int v = 0; v < frame.points.rows; ++v)
        for (int u = 0; u < frame.points.cols; ++u) {
            int l = result.segments.at<int>(v, u);
            if (l > 0 && objectOfSeg[l - 1] >= 0) result.objects.at<int>(v, u) = objectOfSeg[l - 1] + 1;
        }
    result.timing.relations = elapsedMs(t);
    result.timing.total = elapsedMs(start);
    ++frame_;
    return result;
}

}  // namespace secperc
}  // namespace cv
