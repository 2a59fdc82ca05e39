// SecPerception: support plane -> LCCP segments -> tracks -> filtered touching relations -> SEC.
#include "scene_view.hpp"
#include "segment_distance.hpp"
#include "opencv2/secperc/hand_model.hpp"
#include "opencv2/secperc/object_split.hpp"
#include "opencv2/secperc/occlusion_join.hpp"
#include <opencv2/core/utility.hpp>
#include <numeric>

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
    std::vector<cv::Vec2f> lowest;  // (height above the support's band, depth) of its lowest points, ascending
    int keepLowest = 1;             // how many: PerceptionParams::supportContactPoints
    /** Takes the point (height, depth) @p hd among the lowest. */
    void addLowest(const cv::Vec2f& hd) {
        if ((int)lowest.size() >= keepLowest && hd[0] >= lowest.back()[0]) return;
        lowest.insert(std::upper_bound(lowest.begin(), lowest.end(), hd,
                                       [](const cv::Vec2f& x, const cv::Vec2f& y) { return x[0] < y[0]; }),
                      hd);
        if ((int)lowest.size() > keepLowest) lowest.pop_back();
    }
    /** Height and depth of the keepLowest-th lowest point: a few stray pixels (a sliver of the object below,
        given to this one by the split) do not make an object touch the support. */
    cv::Vec2f supportGap() const { return lowest.empty() ? cv::Vec2f(INFINITY, 0) : lowest.back(); }
    std::unique_ptr<detail::Bounds> bounds;
};

/** Two seen objects whose closest pair is needed this frame. */
struct PairQuery {
    int segA, segB;
    detail::ClosestPair closest;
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
        for (const cv::Vec2f& hd : segs[i].lowest) h.addLowest(hd);
        segs[i].points.clear();
    }
    return first;
}

/** Largest distance at which a pair with these bounds can be touching: the release threshold at the near or
    far end of their common depth range (the threshold is convex in depth, so its maximum is at an end). */
double touchingReach(const detail::Bounds& a, const detail::Bounds& b, const TouchingParams& p) {
    double zlo = std::min(a.lo[2], b.lo[2]), zhi = std::max(a.hi[2], b.hi[2]);
    return p.releaseFactor * std::max(touchingThreshold(zlo, p), touchingThreshold(zhi, p));
}

/** Closest point of @p points to the surface of the hand's capsule (its depth is that point's). */
detail::ClosestPair closestToCapsule(const std::vector<cv::Vec3f>& points, const Capsule& hand) {
    detail::ClosestPair c;
    for (const cv::Vec3f& p : points) {
        const double d = std::max(0.0, hand.distance(cv::Vec3d(p)));
        if (d < c.distance) {
            c.distance = d;
            c.depth = p[2];
        }
    }
    return c;
}

/** Moves the points and statistics of segment @p b into @p a. */
void absorb(Segment& a, Segment& b) {
    a.points.insert(a.points.end(), b.points.begin(), b.points.end());
    a.colourSum += b.colourSum;
    a.observation.chroma = chromaOf(a.colourSum);
    for (const cv::Vec2f& hd : b.lowest) a.addLowest(hd);
    b.points.clear();
}

/** Gives every pixel of segment index i the label joinedTo[i] + 1. */
void relabel(cv::Mat& labels, const std::vector<int>& joinedTo) {
    for (int v = 0; v < labels.rows; ++v) {
        int* l = labels.ptr<int>(v);
        for (int u = 0; u < labels.cols; ++u)
            if (l[u] > 0) l[u] = joinedTo[l[u] - 1] + 1;
    }
}

/** Joins the segments the hand cuts apart: two non-hand segments of chromaticity closer than @p maxChroma
    that both come within @p border of the hand's capsule and are closer to each other than its diameter (plus
    the border) are one surface seen on both sides of the gripper (push_apart: the gripper in front of main).
    The joined segment's points go to the first one, its labels in @p labels too. */
void joinAcrossHand(std::vector<Segment>& segs, const std::vector<bool>& isHand, const Capsule& hand, double maxChroma,
                    double border, cv::Mat& labels) {
    std::vector<int> bordering;
    for (int i = 0; i < (int)segs.size(); ++i)
        if (!isHand[i] && !segs[i].points.empty() && closestToCapsule(segs[i].points, hand).distance <= border)
            bordering.push_back(i);
    if (bordering.size() < 2) return;
    std::vector<int> joinedTo(segs.size());
    std::iota(joinedTo.begin(), joinedTo.end(), 0);
    const double reach = 2 * hand.radius + border;
    bool joined = false;
    for (size_t x = 0; x < bordering.size(); ++x)
        for (size_t y = x + 1; y < bordering.size(); ++y) {
            const int i = bordering[x], j = bordering[y];
            if (joinedTo[j] != j || joinedTo[i] != i) continue;  // one join per segment and frame
            Segment &a = segs[i], &b = segs[j];
            if (cv::norm(a.observation.chroma - b.observation.chroma) > maxChroma) continue;
            const detail::Bounds boxA(a.points), boxB(b.points);
            if (!std::isfinite(detail::closestWithin(a.points, boxA, b.points, boxB, reach).distance)) continue;
            absorb(a, b);
            joinedTo[j] = i;
            joined = true;
        }
    if (joined) relabel(labels, joinedTo);
}

/** Joins the segments seen on both sides of the hand, in front of them (occludedNeighbours on the hand's
    pixels) when their chromaticity is closer than @p maxChroma: one object behind the gripper whose pieces need
    not come near the capsule (push_apart: main's far piece 1 cm from it, the gripper covering the gap). */
void joinOccluded(std::vector<Segment>& segs, const std::vector<bool>& isHand, const cv::Mat& points, double maxChroma,
                  const OcclusionJoinParams& p, cv::Mat& labels) {
    cv::Mat hand(labels.size(), CV_8UC1);
    for (int v = 0; v < labels.rows; ++v) {
        const int* l = labels.ptr<int>(v);
        uchar* h = hand.ptr<uchar>(v);
        for (int u = 0; u < labels.cols; ++u) h[u] = l[u] > 0 && isHand[l[u] - 1];
    }
    std::vector<int> root(segs.size());
    std::iota(root.begin(), root.end(), 0);
    auto rootOf = [&](int i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
    };
    bool joined = false;
    for (const auto& ab : occludedNeighbours(labels, points, hand, p)) {
        const int i = rootOf(ab.first - 1), j = rootOf(ab.second - 1);
        if (i == j || segs[i].points.empty() || segs[j].points.empty() ||
            cv::norm(segs[i].observation.chroma - segs[j].observation.chroma) > maxChroma)
            continue;
        absorb(segs[std::min(i, j)], segs[std::max(i, j)]);
        root[std::max(i, j)] = std::min(i, j);
        joined = true;
    }
    if (!joined) return;
    for (int i = 0; i < (int)root.size(); ++i) root[i] = rootOf(i);
    relabel(labels, root);
}

/** Closest pairs of all queries, in parallel (each query only reads its two segments). Pairs with the hand
    segment @p handSeg are measured to the fitted @p hand capsule when there is one. */
void closestPairs(std::vector<PairQuery>& queries, const std::vector<Segment>& segs, const TouchingParams& p,
                  int handSeg, const Capsule* hand) {
    cv::parallel_for_(cv::Range(0, (int)queries.size()), [&](const cv::Range& r) {
        for (int q = r.start; q < r.end; ++q) {
            const Segment &a = segs[queries[q].segA], &b = segs[queries[q].segB];
            if (hand && (queries[q].segA == handSeg || queries[q].segB == handSeg))
                queries[q].closest = closestToCapsule(queries[q].segA == handSeg ? b.points : a.points, *hand);
            else
                queries[q].closest = detail::closestWithin(a.points, *a.bounds, b.points, *b.bounds,
                                                           touchingReach(*a.bounds, *b.bounds, p));
        }
    });
}

/** Per segment label l (index l - 1): the object (0-based id) that held at least @p share of those of its pixels
    that were an object other than the support (0) and the hand in @p previousObjects (1 + id per pixel), and at
    least a tenth of all its pixels; -1 if none. The hand's pixels do not count: it moved in front of them.
    Counted only for the labels with @p wanted[l - 1]. */
std::vector<int> previousOwners(const cv::Mat& segments, const cv::Mat& previousObjects,
                                const std::vector<bool>& wanted, int objects, int hand, double share) {
    std::vector<int> owner(wanted.size(), -1);
    if (previousObjects.size() != segments.size() || std::find(wanted.begin(), wanted.end(), true) == wanted.end())
        return owner;
    std::vector<long> counts(wanted.size() * objects, 0), size(wanted.size(), 0), ofObjects(wanted.size(), 0);
    for (int v = 0; v < segments.rows; ++v) {
        const int* s = segments.ptr<int>(v);
        const int* o = previousObjects.ptr<int>(v);
        for (int u = 0; u < segments.cols; ++u) {
            const int l = s[u] - 1, id = o[u] - 1;
            if (l < 0 || !wanted[l]) continue;
            ++size[l];
            if (id <= 0 || id == hand || id >= objects) continue;
            ++counts[l * objects + id];
            ++ofObjects[l];
        }
    }
    for (size_t l = 0; l < wanted.size(); ++l)
        for (int id = 1; wanted[l] && id < objects; ++id) {
            const long c = counts[l * objects + id];
            if (c > 0 && c >= share * ofObjects[l] && 10 * c >= size[l]) owner[l] = id;
        }
    return owner;
}

double elapsedMs(int64 since) { return (cv::getTickCount() - since) * 1000.0 / cv::getTickFrequency(); }

}  // namespace

SecPerception::SecPerception(const PerceptionParams& params)
    : params_(params),
      tracker_(params.tracker),
      builder_(std::max(params.touching.minDuration, params.tracker.confirmFrames) + std::max(0, params.settleFrames)) {
    CV_CheckGE(params.settleFrames, 0, "SecPerception: params.settleFrames");
    CV_CheckGE(params.supportContactPoints, 1, "SecPerception: params.supportContactPoints");
    builder_.addObject("table");
}

void SecPerception::inherit(int child, int parent) {
    builder_.inheritObject(child, parent);
    const int n = (int)builder_.names().size();
    auto key = [](int i, int j) { return std::make_pair(std::min(i, j), std::max(i, j)); };
    for (int o = 0; o < n; ++o) {
        if (o == child || o == parent) continue;
        auto it = filters_.find(key(o, parent));
        if (it != filters_.end()) filters_[key(o, child)] = it->second;
    }
    filters_[key(parent, child)] = RelationFilter(params_.touching, sec::REL_TOUCHING);
    // the hand may have touched the joined segment: which of the two parts it touched is judged when both are seen
    if (params_.rejudgeSeparated) rejudge_[{parent, child}] = params_.touching.minDuration + params_.settleFrames;
}

int SecPerception::touchedByHand() const {
    int touched = -1;
    for (const auto& f : filters_) {
        if (f.second.relation() != sec::REL_TOUCHING || (f.first.first != hand_ && f.first.second != hand_)) continue;
        const int other = f.first.first == hand_ ? f.first.second : f.first.first;
        if (other == 0) continue;
        if (touched >= 0) return -1;  // several: which one is not known
        touched = other;
    }
    return touched;
}

void SecPerception::retractIfApart(int part, int other, const std::vector<cv::Vec2d>& handDistance) {
    auto pair = std::make_pair(std::min(hand_, part), std::max(hand_, part));
    auto f = filters_.find(pair);
    auto g = filters_.find(std::make_pair(std::min(hand_, other), std::max(hand_, other)));
    // both parts touch the hand (one of them through the joined segment's history)
    if (f == filters_.end() || f->second.relation() != sec::REL_TOUCHING || g == filters_.end() ||
        g->second.relation() != sec::REL_TOUCHING)
        return;
    const TouchingParams& p = params_.touching;
    const cv::Vec2d mine = handDistance[part], theirs = handDistance[other];
    const bool apart = mine[0] > touchingThreshold(mine[1], p);
    const bool otherTouches = theirs[0] <= p.releaseFactor * touchingThreshold(theirs[1], p) && theirs[0] < mine[0];
    if (!apart || !otherTouches) return;
    builder_.rewrite(pair.first, pair.second, sec::REL_NOT_TOUCHING, builder_.runStart(pair.first, pair.second));
    f->second = RelationFilter(p, sec::REL_NOT_TOUCHING);
}

void SecPerception::rejudgeHand(const std::vector<cv::Vec2d>& handDistance) {
    for (auto it = rejudge_.begin(); it != rejudge_.end();) {
        const int a = it->first.first, b = it->first.second;
        if (handDistance[a][0] >= 0 && handDistance[b][0] >= 0) {  // frames that see both
            retractIfApart(a, b, handDistance);
            retractIfApart(b, a, handDistance);
            --it->second;
        }
        it = it->second > 0 ? std::next(it) : rejudge_.erase(it);
    }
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
    // below the support (or invalid) or far above it: not an object (NaN compares false)
    cv::Mat exclude = plane.mask | ~(plane.height > 0) | (plane.height > params_.maxHeight);
    result.timing.plane = elapsedMs(t);

    t = cv::getTickCount();
    result.segments = segmentObjects(frame.points, frame.colour, exclude, params_.segmentation);
    // objects do not merge: LCCP joins flush stacked boxes once one is placed on the other
    if (params_.splitMerged && previousObjects_.size() == result.segments.size())
        splitMergedObjects(result.segments, frame.colour, previousObjects_, objectChroma_, params_.split);
    result.timing.segmentation = elapsedMs(t);

    // segment statistics; the hand is the segment of the hand's chromaticity
    t = cv::getTickCount();
    double labelMax = 0;
    cv::minMaxLoc(result.segments, nullptr, &labelMax);
    std::vector<Segment> segs((size_t)labelMax);
    for (Segment& s : segs) s.keepLowest = params_.supportContactPoints;
    for (int v = 0; v < frame.points.rows; ++v) {
        const int* labels = result.segments.ptr<int>(v);
        const cv::Vec3f* points = frame.points.ptr<cv::Vec3f>(v);
        const cv::Vec3b* colours = frame.colour.ptr<cv::Vec3b>(v);
        const float* heights = plane.height.ptr<float>(v);
        for (int u = 0; u < frame.points.cols; ++u) {
            int l = labels[u];
            if (l <= 0) continue;
            Segment& s = segs[l - 1];
            const cv::Vec3f& p = points[u];
            s.points.push_back(p);
            s.colourSum += cv::Vec3d(colours[u]);
            float h = heights[u] - (float)sensorBand(p[2], params_.plane.inlierSigmas);
            s.addLowest(cv::Vec2f(h, p[2]));
        }
    }
    // every segment of the hand's chromaticity is the hand (LCCP may cut it at the shading terminator)
    cv::Vec3f handChroma = chromaOf(cv::Vec3d(params_.handColour));
    std::vector<bool> isHand(segs.size(), false);
    for (int i = 0; i < (int)segs.size(); ++i) {
        Segment& s = segs[i];
        // a split piece can be small or empty (splitMergedObjects): not an object
        if ((int)s.points.size() < std::max(1, params_.segmentation.minPoints)) {
            s.points.clear();
            continue;
        }
        s.observation.chroma = chromaOf(s.colourSum);
        isHand[i] = params_.handChroma > 0 && cv::norm(s.observation.chroma - handChroma) < params_.handChroma;
    }
    int handSeg = mergeHand(segs, isHand);
    // the hand's contacts are measured to its whole capsule: the camera may see only its front (issue #12,
    // push_apart: the gripper pushes main away from the camera, its contact side is hidden)
    Capsule handCapsule;
    const bool haveCapsule = handSeg >= 0 && params_.handRadius > 0 && segs[handSeg].points.size() >= 10;
    if (haveCapsule) {
        handCapsule = fitCapsule(segs[handSeg].points, params_.handRadius);
        if (params_.joinChroma > 0)
            joinAcrossHand(segs, isHand, handCapsule, params_.joinChroma, params_.joinBorder, result.segments);
    }
    if (handSeg >= 0 && params_.joinOccluded && params_.joinChroma > 0)
        joinOccluded(segs, isHand, frame.points, params_.joinChroma, params_.occlusionJoin, result.segments);
    std::vector<SegmentObservation> observations;
    std::vector<int> observedSeg;
    for (int i = 0; i < (int)segs.size(); ++i) {
        Segment& s = segs[i];
        if (s.points.empty() || isHand[i]) continue;
        cv::Vec3d sum(0, 0, 0);
        for (const cv::Vec3f& p : s.points) sum += cv::Vec3d(p);
        s.observation.centroid = cv::Vec3f(sum * (1.0 / s.points.size()));
        s.observation.pixels = (int)s.points.size();
        observations.push_back(s.observation);
        observedSeg.push_back(i);
    }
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
    // a new track on pixels that were one object, which is still seen elsewhere, separated from it (push_apart:
    // main and primary were one segment until the hand moved main): it inherits that object's relations
    const std::vector<int>& keys = tracker_.lastKeys();
    const int known = (int)builder_.names().size();
    std::vector<bool> seenObject(known, false), wanted(segs.size(), false);
    for (size_t k = 0; k < trackIds.size(); ++k) {
        const bool isObject = trackIds[k] >= 0 && objectOfTrack_.count(trackIds[k]);
        if (isObject) seenObject[objectOfTrack_[trackIds[k]]] = true;
        auto it = parentOfTrack_.find(keys[k]);
        wanted[observedSeg[k]] =
            !isObject && (it == parentOfTrack_.end() || (params_.ownerUntilConfirmed && it->second < 0));
    }
    // while a present object is unseen, a new segment may be that object coming back (push_together: main and
    // secondary were one segment while touching), not a part of another one
    bool objectMissing = false;
    for (const auto& m : objectOfTrack_) objectMissing |= tracker_.present(m.first) && !tracker_.seen(m.first);
    const std::vector<int> owner =
        previousOwners(result.segments, previousObjects_, wanted, known, hand_, params_.splitShare);
    const int touched = haveCapsule ? touchedByHand() : -1;
    std::map<int, int> parentOfTrack;
    for (size_t k = 0; k < trackIds.size(); ++k) {
        if (trackIds[k] >= 0 && objectOfTrack_.count(trackIds[k])) continue;
        auto it = parentOfTrack_.find(keys[k]);
        // until its confirmation a track without a parent may still gain one: a piece joined to it this frame
        // (push_apart: main's far piece, joined across the gripper to the sliver of the frame before)
        int parent = it != parentOfTrack_.end() && !wanted[observedSeg[k]] ? it->second : owner[observedSeg[k]];
        // a new segment at the hand that was no object (main's sliver beside the gripper, too small the frame
        // before) is a part of the one object the hand touches
        if (params_.parentAtHand && it == parentOfTrack_.end() && parent < 0 && touched > 0 &&
            closestToCapsule(segs[observedSeg[k]].points, handCapsule).distance <= params_.joinBorder)
            parent = touched;
        if (parent <= 0 || parent == hand_ || !seenObject[parent] || objectMissing) parent = -1;
        parentOfTrack[keys[k]] = parent;
    }
    parentOfTrack_.clear();
    for (size_t k = 0; k < trackIds.size(); ++k) {
        if (trackIds[k] < 0) {
            parentOfTrack_[keys[k]] = parentOfTrack[keys[k]];
            continue;
        }
        if (!objectOfTrack_.count(trackIds[k])) {
            objectOfTrack_[trackIds[k]] = builder_.addObject("object_" + std::to_string(trackIds[k] + 1));
            if (parentOfTrack[keys[k]] > 0) inherit(objectOfTrack_[trackIds[k]], parentOfTrack[keys[k]]);
        }
        objectOfSeg[observedSeg[k]] = objectOfTrack_[trackIds[k]];
        objectChroma_[objectOfTrack_[trackIds[k]]] = segs[observedSeg[k]].observation.chroma;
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
    // nor are the sequence's first frames: an object first seen in them was there from the start (take_down: the
    // base is first seen in frame 1, its top hidden under main in frame 0)
    for (int& b : bornAt)
        if (b <= params_.settleFrames) b = 0;
    // closest pairs of the object pairs seen this frame, computed in parallel, then fed to the filters in order
    std::vector<PairQuery> queries;
    std::vector<int> queryOf(n * n, -1);
    for (int i = 1; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (segOfObject[i] >= 0 && segOfObject[j] >= 0 && present(i) && present(j)) {
                for (int s : {segOfObject[i], segOfObject[j]})
                    if (!segs[s].bounds) segs[s].bounds.reset(new detail::Bounds(segs[s].points));
                queryOf[i * n + j] = (int)queries.size();
                queries.push_back({segOfObject[i], segOfObject[j], detail::ClosestPair()});
            }
    closestPairs(queries, segs, params_.touching, handSeg, haveCapsule ? &handCapsule : nullptr);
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
                const cv::Vec2f gap = s.supportGap();
                f.observe(frame_, std::max(0.f, gap[0]), gap[1]);
            } else if (queryOf[i * n + j] >= 0) {
                const detail::ClosestPair& c = queries[queryOf[i * n + j]].closest;
                // farther than the reach: not touching at any depth of the pair, the depth does not matter
                f.observe(frame_, c.distance, std::isfinite(c.distance) ? c.depth : 1.0);
            } else {
                continue;  // present but not seen this frame (occluded, lost for a moment): keep the relation
            }
            if (!f.changed()) continue;
            const int born = std::max(bornAt[i], bornAt[j]);
            // a change right after the pair appeared corrects its first, unsettled relation (the hand's are events)
            const bool settling = i != hand_ && j != hand_ && f.changeStart() - born <= params_.settleFrames;
            builder_.set(i, j, f.relation(), wasAbsent || settling ? born : f.changeStart());
        }
    // after the filters took this frame: a contact accepted in it is judged too
    if (!rejudge_.empty() && hand_ >= 0) {
        std::vector<cv::Vec2d> handDistance(n, cv::Vec2d(-1, 0));  // (distance, depth); -1: not measured
        for (int o = 1; o < n; ++o) {
            const int q = o == hand_ ? -1 : queryOf[std::min(o, hand_) * n + std::max(o, hand_)];
            if (q >= 0) handDistance[o] = cv::Vec2d(queries[q].closest.distance, queries[q].closest.depth);
        }
        rejudgeHand(handDistance);
    }
    result.sem = builder_.current();
    result.objects = cv::Mat::zeros(frame.points.size(), CV_32SC1);
    result.objects.setTo(1, plane.mask);
    const int* segLabels = result.segments.ptr<int>();
    int* objects = result.objects.ptr<int>();
    for (size_t i = 0; i < frame.points.total(); ++i)
        if (segLabels[i] > 0 && objectOfSeg[segLabels[i] - 1] >= 0) objects[i] = objectOfSeg[segLabels[i] - 1] + 1;
    result.objects.copyTo(previousObjects_);  // reuses the buffer from frame to frame
    result.timing.relations = elapsedMs(t);
    result.timing.total = elapsedMs(start);
    ++frame_;
    return result;
}

}  // namespace secperc
}  // namespace cv
