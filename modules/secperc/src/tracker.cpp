// Greedy gated nearest-neighbour tracking of segments with confirmation and absence.
#include "precomp.hpp"
#include "opencv2/secperc/tracker.hpp"

namespace cv {
namespace secperc {

ObjectTracker::ObjectTracker(const TrackerParams& params) : params_(params) {
    CV_CheckGT(params.gate, 0.0, "ObjectTracker: params.gate");
    CV_CheckGE(params.confirmFrames, 1, "ObjectTracker: params.confirmFrames");
    CV_CheckGE(params.lostFrames, 0, "ObjectTracker: params.lostFrames");
}

std::vector<int> ObjectTracker::update(const std::vector<SegmentObservation>& segments) {
    // all (track, segment) pairs inside the gate, cheapest first
    struct Candidate {
        double cost;
        int track, segment;
        bool operator<(const Candidate& o) const { return cost < o.cost; }
    };
    std::vector<Candidate> candidates;
    for (int t = 0; t < (int)tracks_.size(); ++t)
        for (int s = 0; s < (int)segments.size(); ++s) {
            double motion = cv::norm(tracks_[t].last.centroid - segments[s].centroid);
            double gate = params_.gate * (1 + std::min(tracks_[t].missed, 3));  // lost tracks search wider
            if (motion > gate) continue;
            double cost = motion + params_.chromaWeight * cv::norm(tracks_[t].last.chroma - segments[s].chroma);
            candidates.push_back({cost, t, s});
        }
    std::sort(candidates.begin(), candidates.end());
    std::vector<int> trackOf(segments.size(), -1);
    std::vector<bool> used(tracks_.size(), false);
    for (const Candidate& c : candidates) {
        if (used[c.track] || trackOf[c.segment] >= 0) continue;
        used[c.track] = true;
        trackOf[c.segment] = c.track;
    }
    for (int t = 0; t < (int)tracks_.size(); ++t)
        if (!used[t]) {
            ++tracks_[t].missed;
            tracks_[t].run = 0;
        }
    // forget unconfirmed tracks that vanished (noise), so they cannot capture later segments
    std::vector<int> ids(segments.size(), -1);
    keys_.assign(segments.size(), -1);
    for (int s = 0; s < (int)segments.size(); ++s) {
        int t = trackOf[s];
        if (t < 0) {
            tracks_.push_back(Track());
            t = (int)tracks_.size() - 1;
            tracks_[t].born = frame_;
            tracks_[t].key = nextKey_++;
        }
        Track& tr = tracks_[t];
        tr.last = segments[s];
        tr.missed = 0;
        ++tr.run;
        if (tr.id < 0 && tr.run >= params_.confirmFrames) tr.id = confirmed_++;
        ids[s] = tr.id;
        keys_[s] = tr.key;
    }
    tracks_.erase(
        std::remove_if(tracks_.begin(), tracks_.end(), [](const Track& t) { return t.id < 0 && t.missed > 0; }),
        tracks_.end());
    ++frame_;
    return ids;
}

bool ObjectTracker::present(int id) const {
    for (const Track& t : tracks_)
        if (t.id == id) return t.missed <= params_.lostFrames;
    return false;
}

int ObjectTracker::firstFrame(int id) const {
    for (const Track& t : tracks_)
        if (t.id == id) return t.born;
    return -1;
}

bool ObjectTracker::seen(int id) const {
    for (const Track& t : tracks_)
        if (t.id == id) return t.missed == 0;
    return false;
}

}  // namespace secperc
}  // namespace cv
