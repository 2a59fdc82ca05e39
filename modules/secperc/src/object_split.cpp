// A segment holding two objects of the last frame is split between them by chromaticity.
#include "precomp.hpp"
#include "opencv2/secperc/object_split.hpp"
#include <opencv2/imgproc.hpp>

namespace cv {
namespace secperc {

namespace {

/** Per segment label: the objects of the last frame it covers enough of, if they can be told apart. */
std::map<int, std::vector<int>> mergedSegments(const cv::Mat& segments, const cv::Mat& previousObjects,
                                               const std::map<int, cv::Vec3f>& objectChroma,
                                               const ObjectSplitParams& p) {
    std::map<int, long> size;
    std::map<std::pair<int, int>, long> covered;
    for (int v = 0; v < segments.rows; ++v) {
        const int* s = segments.ptr<int>(v);
        const int* o = previousObjects.ptr<int>(v);
        for (int u = 0; u < segments.cols; ++u) {
            if (s[u] <= 0) continue;
            ++size[s[u]];
            if (objectChroma.count(o[u] - 1)) ++covered[{s[u], o[u] - 1}];
        }
    }
    std::map<int, std::vector<int>> merged;
    for (const auto& c : covered)
        if (c.second >= p.minShare * size[c.first.first]) merged[c.first.first].push_back(c.first.second);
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
