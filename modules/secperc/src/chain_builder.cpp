// Incremental SEC with an editable window of recent frames.
#include "precomp.hpp"
#include "opencv2/secperc/chain_builder.hpp"

namespace cv {
namespace secperc {

SecBuilder::SecBuilder(int window) : window_(window) { CV_CheckGE(window, 1, "SecBuilder: window"); }

int SecBuilder::addObject(const std::string& name) {
    names_.push_back(name);
    for (auto& f : recent_) f.second.addObject(sec::REL_ABSENT);
    for (auto& k : keyframes_) k.second.addObject(sec::REL_ABSENT);
    return (int)names_.size() - 1;
}

namespace {

void inheritIn(sec::SemanticEventMatrix& m, int child, int parent) {
    for (int o = 0; o < m.size(); ++o)
        if (o != child && o != parent) m.set(child, o, m.at(parent, o));
    // the support (object 0) is always present: parent's relation to it says whether parent was
    m.set(child, parent, m.at(parent, 0) == sec::REL_ABSENT ? sec::REL_ABSENT : sec::REL_TOUCHING);
}

}  // namespace

void SecBuilder::inheritObject(int child, int parent) {
    const int n = (int)names_.size();
    if (child < 0 || child >= n || parent <= 0 || parent >= n || child == parent)
        CV_Error(cv::Error::StsBadArg, cv::format("SecBuilder::inheritObject: child %d / parent %d of %d objects "
                                                  "(parent not the support, both distinct)",
                                                  child, parent, n));
    for (auto& f : recent_) inheritIn(f.second, child, parent);
    for (auto& k : keyframes_) inheritIn(k.second, child, parent);
}

void SecBuilder::beginFrame(int frame) {
    if (!recent_.empty() && frame <= recent_.back().first)
        CV_Error(cv::Error::StsBadArg, "SecBuilder::beginFrame: frame " + std::to_string(frame) + " does not follow " +
                                           std::to_string(recent_.back().first));
    sec::SemanticEventMatrix sem =
        recent_.empty() ? sec::SemanticEventMatrix((int)names_.size(), sec::REL_ABSENT) : recent_.back().second;
    recent_.push_back({frame, sem});
    while ((int)recent_.size() > window_) {
        finalise(recent_.front());
        recent_.pop_front();
    }
}

void SecBuilder::set(int i, int j, sec::Relation r, int since) {
    if (recent_.empty()) CV_Error(cv::Error::StsBadArg, "SecBuilder::set: call beginFrame first");
    for (auto& f : recent_)
        if (f.first >= since) f.second.set(i, j, r);
}

void SecBuilder::checkPair(int i, int j, const char* caller) const {
    if (recent_.empty()) CV_Error(cv::Error::StsBadArg, std::string(caller) + ": call beginFrame first");
    const int n = (int)names_.size();
    if (i < 0 || i >= n || j < 0 || j >= n || i == j)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("%s: i %d / j %d must be distinct ids of the %d objects", caller, i, j, n));
}

void SecBuilder::rewrite(int i, int j, sec::Relation r, int since) {
    checkPair(i, j, "SecBuilder::rewrite");
    // the finalised frames from since to the next keyframe share the keyframe before them: since becomes one
    auto after = std::lower_bound(keyframes_.begin(), keyframes_.end(), since,
                                  [](const std::pair<int, sec::SemanticEventMatrix>& k, int f) { return k.first < f; });
    const bool finalised = since < recent_.front().first;
    if (finalised && after != keyframes_.begin() && (after == keyframes_.end() || after->first != since))
        after = keyframes_.insert(after, {since, std::prev(after)->second});
    for (auto k = after; k != keyframes_.end(); ++k) k->second.set(i, j, r);
    set(i, j, r, since);
    // a keyframe equal to its predecessor marks no change
    std::vector<std::pair<int, sec::SemanticEventMatrix>> kept;
    for (const auto& k : keyframes_)
        if (kept.empty() || kept.back().second != k.second) kept.push_back(k);
    keyframes_.swap(kept);
}

int SecBuilder::runStart(int i, int j) const {
    checkPair(i, j, "SecBuilder::runStart");
    const sec::Relation r = recent_.back().second.at(i, j);
    int start = recent_.back().first;
    auto f = recent_.rbegin();
    for (; f != recent_.rend() && f->second.at(i, j) == r; ++f) start = f->first;
    // the whole window has it: the frames before it are those of the keyframes
    for (auto k = keyframes_.rbegin(); f == recent_.rend() && k != keyframes_.rend() && k->second.at(i, j) == r; ++k)
        start = k->first;
    return start;
}

const sec::SemanticEventMatrix& SecBuilder::current() const {
    if (recent_.empty()) CV_Error(cv::Error::StsBadArg, "SecBuilder::current: no frame yet");
    return recent_.back().second;
}

void SecBuilder::finalise(const std::pair<int, sec::SemanticEventMatrix>& frame) {
    if (keyframes_.empty() || keyframes_.back().second != frame.second) keyframes_.push_back(frame);
}

sec::SemanticEventChain SecBuilder::chain() const {
    SecBuilder copy = *this;
    for (const auto& f : copy.recent_) copy.finalise(f);
    sec::SemanticEventChain c(names_);
    for (const auto& k : copy.keyframes_) c.append(k.second, k.first);
    return c;
}

std::vector<int> SecBuilder::keyframes() const {
    SecBuilder copy = *this;
    for (const auto& f : copy.recent_) copy.finalise(f);
    std::vector<int> k;
    for (const auto& f : copy.keyframes_) k.push_back(f.first);
    return k;
}

}  // namespace secperc
}  // namespace cv
