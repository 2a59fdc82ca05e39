// Object matching by pixel overlap and chain / per-frame relation scores.
#include "precomp.hpp"
#include "opencv2/secperc/evaluation.hpp"

namespace cv {
namespace secperc {

void ObjectMatcher::add(const cv::Mat& estimated, const cv::Mat& truth) {
    CV_CheckType(estimated.type(), estimated.type() == CV_32SC1, "ObjectMatcher::add: estimated");
    CV_CheckType(truth.type(), truth.type() == CV_32SC1, "ObjectMatcher::add: truth");
    if (estimated.size() != truth.size())
        CV_Error(cv::Error::StsBadArg, "ObjectMatcher::add: estimated and truth differ in size");
    for (int v = 0; v < truth.rows; ++v)
        for (int u = 0; u < truth.cols; ++u) {
            int e = estimated.at<int>(v, u), t = truth.at<int>(v, u);
            if (e > 0 && t > 0) ++overlap_[{e - 1, t - 1}];
        }
}

std::vector<int> ObjectMatcher::assignment(int estimatedCount) const {
    std::vector<int> best(estimatedCount, -1);
    std::vector<long> score(estimatedCount, 0);
    for (const auto& o : overlap_)
        if (o.first.first < estimatedCount && o.second > score[o.first.first]) {
            score[o.first.first] = o.second;
            best[o.first.first] = o.first.second;
        }
    return best;
}

namespace {

/** The estimated SEM in true ids: pairs without a perceived object are A. */
sec::SemanticEventMatrix mapped(const sec::SemanticEventMatrix& est, const std::vector<int>& trueIdOf, int n) {
    std::vector<int> estOf(n, -1);
    for (int e = 0; e < (int)trueIdOf.size() && e < est.size(); ++e)
        if (trueIdOf[e] >= 0 && estOf[trueIdOf[e]] < 0) estOf[trueIdOf[e]] = e;
    sec::SemanticEventMatrix m(n, sec::REL_ABSENT);
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (estOf[i] >= 0 && estOf[j] >= 0) m.set(i, j, est.at(estOf[i], estOf[j]));
    return m;
}

}  // namespace

ChainScore compareChains(const sec::SemanticEventChain& truthChain, const std::vector<int>& truthKeyframes,
                         const std::vector<sec::SemanticEventMatrix>& truth,
                         const sec::SemanticEventChain& estimatedChain, const std::vector<int>& estimatedKeyframes,
                         const std::vector<sec::SemanticEventMatrix>& estimated, const std::vector<int>& trueIdOf) {
    if (truth.size() != estimated.size())
        CV_Error(cv::Error::StsBadArg, "compareChains: truth has " + std::to_string(truth.size()) +
                                           " frames, estimated " + std::to_string(estimated.size()));
    ChainScore s;
    const int n = truth.empty() ? 0 : truth[0].size();
    for (size_t f = 0; f < truth.size(); ++f) {
        sec::SemanticEventMatrix e = mapped(estimated[f], trueIdOf, n);
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                bool t = truth[f].at(i, j) == sec::REL_TOUCHING, p = e.at(i, j) == sec::REL_TOUCHING;
                s.truePositives += t && p;
                s.falsePositives += !t && p;
                s.falseNegatives += t && !p;
            }
    }
    // the perceived chain after mapping, with consecutive duplicates merged (unmatched objects drop out)
    std::vector<sec::SemanticEventMatrix> chain;
    std::vector<int> frames;
    for (int k = 0; k < estimatedChain.length(); ++k) {
        sec::SemanticEventMatrix m = mapped(estimatedChain.sem(k), trueIdOf, n);
        if (chain.empty() || chain.back() != m) {
            chain.push_back(m);
            frames.push_back(estimatedKeyframes[k]);
        }
    }
    s.trueKeyframes = truthChain.length();
    s.estimatedKeyframes = (int)chain.size();
    s.equal = s.trueKeyframes == s.estimatedKeyframes;
    double offset = 0;
    for (int k = 0; s.equal && k < s.trueKeyframes; ++k) {
        s.equal = chain[k] == truthChain.sem(k);
        offset += std::abs(frames[k] - truthKeyframes[k]);
    }
    s.meanKeyframeOffset = s.trueKeyframes && s.trueKeyframes == s.estimatedKeyframes ? offset / s.trueKeyframes : 0;
    return s;
}

std::vector<sec::SemanticEventMatrix> chainFrames(const sec::SemanticEventChain& chain,
                                                  const std::vector<int>& keyframes, int frames) {
    if (chain.length() == 0) CV_Error(cv::Error::StsBadArg, "chainFrames: chain is empty");
    if ((int)keyframes.size() != chain.length())
        CV_Error(cv::Error::StsBadArg, "chainFrames: keyframes has " + std::to_string(keyframes.size()) +
                                           " entries for a chain of " + std::to_string(chain.length()));
    CV_CheckGE(frames, 0, "chainFrames: frames");
    std::vector<sec::SemanticEventMatrix> out((size_t)frames);
    for (int f = 0, k = 0; f < frames; ++f) {
        while (k + 1 < chain.length() && keyframes[k + 1] <= f) ++k;
        out[f] = chain.sem(k);
    }
    return out;
}

void SegmentationScore::add(const cv::Mat& estimated, const cv::Mat& truth, double minShare) {
    CV_CheckType(estimated.type(), estimated.type() == CV_32SC1, "SegmentationScore::add: estimated");
    CV_CheckType(truth.type(), truth.type() == CV_32SC1, "SegmentationScore::add: truth");
    if (estimated.size() != truth.size())
        CV_Error(cv::Error::StsBadArg, "SegmentationScore::add: estimated and truth differ in size");
    if (!(minShare > 0 && minShare <= 0.5))
        CV_Error(cv::Error::StsBadArg,
                 cv::format("SegmentationScore::add: minShare must be in (0, 0.5], got %g", minShare));
    std::map<std::pair<int, int>, long> overlap;
    std::map<int, long> estSize, trueSize;
    for (int v = 0; v < truth.rows; ++v) {
        const int* e = estimated.ptr<int>(v);
        const int* t = truth.ptr<int>(v);
        for (int u = 0; u < truth.cols; ++u) {
            if (e[u] > 0) ++estSize[e[u]];
            if (t[u] > 0) ++trueSize[t[u]];
            if (e[u] > 0 && t[u] > 0) ++overlap[{e[u], t[u]}];
        }
    }
    std::map<int, double> bestIoU;
    std::map<int, int> splitsOf, objectsIn;  // per true object: large pieces; per segment: large true parts
    for (const auto& o : overlap) {
        const int e = o.first.first, t = o.first.second;
        const long inter = o.second;
        double& best = bestIoU[t];
        best = std::max(best, double(inter) / double(estSize[e] + trueSize[t] - inter));
        if (inter >= minShare * trueSize[t]) {
            ++splitsOf[t];
            ++objectsIn[e];
        }
    }
    trueObjects += (long)trueSize.size();
    segments += (long)estSize.size();
    for (const auto& b : bestIoU) iouSum += b.second;
    for (const auto& s : splitsOf) overSegmented += s.second >= 2;
    for (const auto& s : objectsIn) underSegmented += s.second >= 2;
}

}  // namespace secperc
}  // namespace cv
