// Object segmentation of an organized cloud: supervoxels + LCCP on the non-excluded points, labels
// compacted by size, small segments dropped.
#include "pcl_backend.hpp"

namespace cv {
namespace secperc {

namespace detail {
void checkOrganizedPoints(const cv::Mat& points, const std::string& what);
}

cv::Mat segmentObjects(const cv::Mat& points, const cv::Mat& colour, const cv::Mat& exclude,
                       const SegmentationParams& params) {
    detail::checkOrganizedPoints(points, "segmentObjects: points");
    if (!colour.empty() && (colour.type() != CV_8UC3 || colour.size() != points.size()))
        CV_Error(cv::Error::StsBadArg, "segmentObjects: colour must be CV_8UC3 of the size of points");
    if (!exclude.empty() && (exclude.type() != CV_8UC1 || exclude.size() != points.size()))
        CV_Error(cv::Error::StsBadArg, "segmentObjects: exclude must be CV_8UC1 of the size of points");
    CV_CheckGT(params.voxelResolution, 0.f, "segmentObjects: params.voxelResolution");
    CV_CheckGT(params.seedResolution, params.voxelResolution, "segmentObjects: params.seedResolution");

    std::vector<cv::Vec3f> pts;
    std::vector<cv::Vec3b> cols;
    std::vector<int> pixel;
    for (int v = 0; v < points.rows; ++v)
        for (int u = 0; u < points.cols; ++u) {
            const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
            if (!std::isfinite(p[2]) || (!exclude.empty() && exclude.at<uchar>(v, u))) continue;
            pts.push_back(p);
            cols.push_back(colour.empty() ? cv::Vec3b(128, 128, 128) : colour.at<cv::Vec3b>(v, u));
            pixel.push_back(v * points.cols + u);
        }
    cv::Mat labels = cv::Mat::zeros(points.size(), CV_32SC1);
    if (pts.empty()) return labels;
    SegmentationParams p = params;
    if (colour.empty()) p.chromaSplit = 0;
    std::vector<int> raw = detail::lccpLabels(pts, cols, p);

    // sizes, then labels 1..K by decreasing size; segments below minPoints become 0
    std::map<int, int> size;
    for (int l : raw)
        if (l > 0) ++size[l];
    std::vector<std::pair<int, int>> order;
    for (const auto& s : size)
        if (s.second >= params.minPoints) order.push_back({-s.second, s.first});
    std::sort(order.begin(), order.end());
    std::map<int, int> compact;
    for (size_t k = 0; k < order.size(); ++k) compact[order[k].second] = (int)k + 1;
    int* out = labels.ptr<int>();
    for (size_t i = 0; i < raw.size(); ++i) {
        auto it = compact.find(raw[i]);
        out[pixel[i]] = it == compact.end() ? 0 : it->second;
    }
    return labels;
}

}  // namespace secperc
}  // namespace cv
