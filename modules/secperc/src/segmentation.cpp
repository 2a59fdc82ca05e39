// Object segmentation of an organized cloud: supervoxels + LCCP on the non-excluded points, labels
// compacted by size, small segments dropped.
#include "pcl_backend.hpp"

namespace cv {
namespace secperc {

namespace detail {
void checkOrganizedPoints(const cv::Mat& points, const std::string& what);
}

namespace {

/** Labels of the object pixels between the samples (every step-th pixel in x and y, labelled in @p labels):
    the label of the nearest of the 4 sampled corners of the pixel's cell in 3-D, if it is within @p reach. */
void fillFromSamples(const cv::Mat& points, const cv::Mat& exclude, int step, float reach, cv::Mat& labels) {
    const float reach2 = reach * reach;
    const int lastRow = (points.rows - 1) / step * step, lastCol = (points.cols - 1) / step * step;
    cv::parallel_for_(cv::Range(0, points.rows), [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
            const int v0 = v - v % step, v1 = std::min(v0 + step, lastRow);
            const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
            const cv::Vec3f* cornerPoints[2] = {points.ptr<cv::Vec3f>(v0), points.ptr<cv::Vec3f>(v1)};
            const int* cornerLabels[2] = {labels.ptr<int>(v0), labels.ptr<int>(v1)};
            const uchar* ex = exclude.empty() ? nullptr : exclude.ptr<uchar>(v);
            int* out = labels.ptr<int>(v);
            for (int u = 0; u < points.cols; ++u) {
                if ((v == v0 && u % step == 0) || !std::isfinite(p[u][2]) || (ex && ex[u])) continue;
                const int u0 = u - u % step, u1 = std::min(u0 + step, lastCol);
                float best = reach2;
                for (int r = 0; r < 2; ++r)
                    for (int su : {u0, u1}) {
                        int l = cornerLabels[r][su];
                        if (l <= 0) continue;
                        cv::Vec3f d = cornerPoints[r][su] - p[u];
                        float d2 = d.dot(d);
                        if (d2 <= best) {
                            best = d2;
                            out[u] = l;
                        }
                    }
            }
        }
    });
}

}  // namespace

cv::Mat segmentObjects(const cv::Mat& points, const cv::Mat& colour, const cv::Mat& exclude,
                       const SegmentationParams& params) {
    detail::checkOrganizedPoints(points, "segmentObjects: points");
    if (!colour.empty() && (colour.type() != CV_8UC3 || colour.size() != points.size()))
        CV_Error(cv::Error::StsBadArg, "segmentObjects: colour must be CV_8UC3 of the size of points");
    if (!exclude.empty() && (exclude.type() != CV_8UC1 || exclude.size() != points.size()))
        CV_Error(cv::Error::StsBadArg, "segmentObjects: exclude must be CV_8UC1 of the size of points");
    CV_CheckGT(params.voxelResolution, 0.f, "segmentObjects: params.voxelResolution");
    CV_CheckGT(params.seedResolution, params.voxelResolution, "segmentObjects: params.seedResolution");
    CV_CheckGE(params.subsample, 1, "segmentObjects: params.subsample");

    const int step = params.subsample;
    std::vector<cv::Vec3f> pts;
    std::vector<cv::Vec3b> cols;
    std::vector<int> pixel;
    for (int v = 0; v < points.rows; v += step) {
        const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
        const uchar* ex = exclude.empty() ? nullptr : exclude.ptr<uchar>(v);
        const cv::Vec3b* c = colour.empty() ? nullptr : colour.ptr<cv::Vec3b>(v);
        for (int u = 0; u < points.cols; u += step) {
            if (!std::isfinite(p[u][2]) || (ex && ex[u])) continue;
            pts.push_back(p[u]);
            cols.push_back(c ? c[u] : cv::Vec3b(128, 128, 128));
            pixel.push_back(v * points.cols + u);
        }
    }
    cv::Mat labels = cv::Mat::zeros(points.size(), CV_32SC1);
    if (pts.empty()) return labels;
    SegmentationParams p = params;
    if (colour.empty()) p.chromaSplit = 0;
    std::vector<int> sampled = detail::lccpLabels(pts, cols, p);
    // raw (supervoxel-id) labels in place, then compacted in place below
    int* raw = labels.ptr<int>();
    for (size_t i = 0; i < sampled.size(); ++i) raw[pixel[i]] = sampled[i];
    if (step > 1) fillFromSamples(points, exclude, step, p.voxelResolution, labels);
    const size_t count = points.total();

    // sizes, then labels 1..K by decreasing size; segments below minPoints become 0 (the raw labels are
    // supervoxel ids, small integers)
    const int maxRaw = *std::max_element(sampled.begin(), sampled.end());
    std::vector<int> size(maxRaw + 1, 0);
    for (size_t i = 0; i < count; ++i) ++size[std::max(raw[i], 0)];
    std::vector<std::pair<int, int>> order;
    for (int l = 1; l <= maxRaw; ++l)
        if (size[l] >= params.minPoints) order.push_back({-size[l], l});
    std::sort(order.begin(), order.end());
    std::vector<int> compact(maxRaw + 1, 0);
    for (size_t k = 0; k < order.size(); ++k) compact[order[k].second] = (int)k + 1;
    for (size_t i = 0; i < count; ++i) raw[i] = compact[std::max(raw[i], 0)];
    return labels;
}

}  // namespace secperc
}  // namespace cv
