// Segments seen on both sides of an occluder in front of them, found on image rows and columns.
#include "precomp.hpp"
#include "opencv2/secperc/occlusion_join.hpp"
#include <opencv2/imgproc.hpp>
#include <map>

namespace cv {
namespace secperc {

namespace {

/** One image line: element pointers and strides (in elements) of the three images. */
struct Line {
    const int* labels;
    const cv::Vec3f* points;
    const uchar* occluder;
    ptrdiff_t labelStep, pointStep, occluderStep;
    int length;
};

bool finitePoint(const cv::Vec3f& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

/** True if every occluder pixel (index, depth) between the ends @p a (index ia) and @p b (index ib) is in front
    of the straight line between them, and the ends are close enough to be one surface. */
bool validCrossing(const cv::Vec3f& a, int ia, const cv::Vec3f& b, int ib, const std::vector<cv::Vec2f>& occ,
                   const OcclusionJoinParams& p) {
    if (cv::norm(a - b) > p.maxGap) return false;
    for (const cv::Vec2f& o : occ) {
        const float t = (o[0] - ia) / float(ib - ia);
        if (o[1] > a[2] + t * (b[2] - a[2]) - p.frontMargin) return false;
    }
    return true;
}

/** Counts, per label pair, the crossings of @p line from one segment to another through the occluder. */
void scanLine(const Line& line, const OcclusionJoinParams& p, std::map<std::pair<int, int>, int>& crossings,
              std::vector<cv::Vec2f>& occ) {
    int last = 0, lastIndex = 0, fringe = 0;
    cv::Vec3f lastPoint;
    occ.clear();
    for (int i = 0; i < line.length; ++i) {
        const cv::Vec3f& pt = line.points[i * line.pointStep];
        if (line.occluder[i * line.occluderStep]) {
            if (finitePoint(pt)) occ.push_back(cv::Vec2f(float(i), pt[2]));
            continue;
        }
        const int l = line.labels[i * line.labelStep];
        if (l <= 0) {
            // the occluder's silhouette drops out (grazing angle); other unlabelled pixels: a border, or a gap
            if (finitePoint(pt) && ++fringe > p.maxFringe) last = 0;
            continue;
        }
        if (last > 0 && l != last && !occ.empty() && validCrossing(lastPoint, lastIndex, pt, i, occ, p))
            ++crossings[std::make_pair(std::min(l, last), std::max(l, last))];
        last = l;
        lastIndex = i;
        lastPoint = pt;
        fringe = 0;
        occ.clear();
    }
}

}  // namespace

std::vector<std::pair<int, int>> occludedNeighbours(const cv::Mat& labels, const cv::Mat& points,
                                                    const cv::Mat& occluder, const OcclusionJoinParams& params) {
    CV_CheckTypeEQ(labels.type(), CV_32SC1, "occludedNeighbours: labels");
    CV_CheckTypeEQ(points.type(), CV_32FC3, "occludedNeighbours: points");
    CV_CheckTypeEQ(occluder.type(), CV_8UC1, "occludedNeighbours: occluder");
    if (points.size() != labels.size())
        CV_Error(cv::Error::StsBadArg, "occludedNeighbours: points must have the size of labels");
    if (occluder.size() != labels.size())
        CV_Error(cv::Error::StsBadArg, "occludedNeighbours: occluder must have the size of labels");
    CV_CheckGE(params.minCrossings, 1, "occludedNeighbours: params.minCrossings");
    CV_CheckGT(params.maxGap, 0.0, "occludedNeighbours: params.maxGap");
    CV_CheckGE(params.frontMargin, 0.0, "occludedNeighbours: params.frontMargin");
    CV_CheckGE(params.maxFringe, 0, "occludedNeighbours: params.maxFringe");
    std::map<std::pair<int, int>, int> crossings;
    std::vector<cv::Vec2f> occ;
    const ptrdiff_t ls = (ptrdiff_t)labels.step1(), ps = (ptrdiff_t)points.step1() / 3,
                    os = (ptrdiff_t)occluder.step1();
    // a crossing passes an occluder pixel: only the rows and columns through the occluder's box can have one
    const cv::Rect box = cv::boundingRect(occluder);
    for (int v = box.y; v < box.y + box.height; ++v)
        scanLine({labels.ptr<int>(v), points.ptr<cv::Vec3f>(v), occluder.ptr<uchar>(v), 1, 1, 1, labels.cols}, params,
                 crossings, occ);
    for (int u = box.x; u < box.x + box.width; ++u)
        scanLine(
            {labels.ptr<int>(0) + u, points.ptr<cv::Vec3f>(0) + u, occluder.ptr<uchar>(0) + u, ls, ps, os, labels.rows},
            params, crossings, occ);
    std::vector<std::pair<int, int>> pairs;
    for (const auto& c : crossings)
        if (c.second >= params.minCrossings) pairs.push_back(c.first);
    return pairs;
}

}  // namespace secperc
}  // namespace cv
