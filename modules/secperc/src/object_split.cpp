// A segment holding two objects of the last frame is split between them by chromaticity.
#include "precomp.hpp"
#include "opencv2/secperc/object_split.hpp"
#include <opencv2/imgproc.hpp>

namespace cv {
namespace secperc {

namespace {

int largestLabel(const cv::Mat& labels, const char* name) {
    double hi = 0;
    cv::minMaxLoc(labels, nullptr, &hi);
    if (hi > kMaxSplitLabel)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("splitMergedObjects: %s holds label %.0f, above the limit %d", name, hi, kMaxSplitLabel));
    return std::max(0, (int)hi);
}

/** Per segment label: the objects of the last frame it covers enough of, if they can be told apart. Counts are
    dense: per segment label and per object of @p objectChroma (its slot, in id order). */
std::map<int, std::vector<int>> mergedSegments(const cv::Mat& segments, const cv::Mat& previousObjects,
                                               const std::map<int, cv::Vec3f>& objectChroma,
                                               const ObjectSplitParams& p) {
    const int segMax = largestLabel(segments, "segments"), prevMax = largestLabel(previousObjects, "previousObjects");
    std::vector<int> slotOf(prevMax + 1, -1), idOfSlot;
    for (const auto& o : objectChroma)
        if (o.first >= 0 && o.first + 1 <= prevMax) {
            slotOf[o.first + 1] = (int)idOfSlot.size();
            idOfSlot.push_back(o.first);
        }
    const size_t slots = idOfSlot.size();
    std::vector<long> size(segMax + 1, 0), covered((segMax + 1) * slots, 0);
    for (int v = 0; v < segments.rows; ++v) {
        const int* s = segments.ptr<int>(v);
        const int* o = previousObjects.ptr<int>(v);
        for (int u = 0; u < segments.cols; ++u) {
            if (s[u] <= 0) continue;
            ++size[s[u]];
            if (o[u] > 0 && slotOf[o[u]] >= 0) ++covered[s[u] * slots + slotOf[o[u]]];
        }
    }
    std::map<int, std::vector<int>> merged;
    for (int l = 1; l <= segMax; ++l)
        for (size_t k = 0; k < slots; ++k) {
            const long c = covered[l * slots + k];
            if (c > 0 && c >= p.minShare * size[l]) merged[l].push_back(idOfSlot[k]);
        }
    for (auto it = merged.begin(); it != merged.end();) {
        bool distinct = it->second.size() >= 2;
        for (size_t i = 0; distinct && i < it->second.size(); ++i)
            for (size_t j = i + 1; j < it->second.size(); ++j)
                distinct = distinct &&
                           cv::norm(objectChroma.at(it->second[i]) - objectChroma.at(it->second[j])) >= p.minChromaGap;
        it = distinct ? std::next(it) : merged.erase(it);
    }
    return merged;
}

}  // namespace

int splitMergedObjects(cv::Mat& segments, const cv::Mat& colour, const cv::Mat& previousObjects,
                       const std::map<int, cv::Vec3f>& objectChroma, const ObjectSplitParams& params) {
    CV_CheckType(segments.type(), segments.type() == CV_32SC1, "splitMergedObjects: segments");
    CV_CheckType(colour.type(), colour.type() == CV_8UC3, "splitMergedObjects: colour");
    CV_CheckType(previousObjects.type(), previousObjects.type() == CV_32SC1, "splitMergedObjects: previousObjects");
    if (colour.size() != segments.size() || previousObjects.size() != segments.size())
        CV_Error(cv::Error::StsBadArg, "splitMergedObjects: segments, colour and previousObjects differ in size");
    CV_CheckGE(params.blur, 1, "splitMergedObjects: params.blur");
    CV_CheckEQ(params.blur % 2, 1, "splitMergedObjects: params.blur must be odd");
    const std::map<int, std::vector<int>> merged = mergedSegments(segments, previousObjects, objectChroma, params);
    if (merged.empty()) return 0;
    double labelMax = 0;
    cv::minMaxLoc(segments, nullptr, &labelMax);
    // the label every object of a merged segment gets: the first keeps the segment's, the others new ones
    std::map<std::pair<int, int>, int> labelOf;
    int next = (int)labelMax + 1;
    for (const auto& m : merged)
        for (size_t i = 0; i < m.second.size(); ++i) labelOf[{m.first, m.second[i]}] = i == 0 ? m.first : next++;
    cv::Mat smooth;
    cv::blur(colour, smooth, cv::Size(params.blur, params.blur));
    for (int v = 0; v < segments.rows; ++v) {
        int* s = segments.ptr<int>(v);
        const cv::Vec3b* c = smooth.ptr<cv::Vec3b>(v);
        for (int u = 0; u < segments.cols; ++u) {
            auto it = s[u] > 0 ? merged.find(s[u]) : merged.end();
            if (it == merged.end()) continue;
            const double sum = c[u][0] + c[u][1] + c[u][2] + 1e-6;
            const cv::Vec3f chroma(float(c[u][0] / sum), float(c[u][1] / sum), float(c[u][2] / sum));
            int best = it->second[0];
            for (int o : it->second)
                if (cv::norm(chroma - objectChroma.at(o)) < cv::norm(chroma - objectChroma.at(best))) best = o;
            s[u] = labelOf.at({s[u], best});
        }
    }
    return (int)merged.size();
}

}  // namespace secperc
}  // namespace cv
