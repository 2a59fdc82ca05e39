// The support plane of an organized cloud: RANSAC on a subsample, then a per-pixel depth band.
#include "pcl_backend.hpp"
#include <atomic>

namespace cv {
namespace secperc {

double sensorBand(double z, double sigmas) {
    double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
    double disparityStep = z * z * 0.125 / (0.075 * 580.0);
    return sigmas * sigma + disparityStep;
}

namespace detail {

/** Checks an organized CV_32FC3 cloud with at least one finite point; names @p what. */
void checkOrganizedPoints(const cv::Mat& points, const std::string& what) {
    if (points.empty()) CV_Error(cv::Error::StsBadArg, what + " is empty");
    if (points.type() != CV_32FC3)
        CV_Error(cv::Error::StsBadArg, what + " must be CV_32FC3, got " + cv::typeToString(points.type()));
    if (points.rows < 2)
        CV_Error(cv::Error::StsBadArg, what + " is unorganized (" + std::to_string(points.cols) + "x" +
                                           std::to_string(points.rows) + "); an organized cloud is needed");
    // one scan that stops at the first valid point (usually in the first rows), not a full-frame copy
    for (int v = 0; v < points.rows; ++v) {
        const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
        for (int u = 0; u < points.cols; ++u)
            if (std::isfinite(p[u][2])) return;
    }
    CV_Error(cv::Error::StsBadArg, what + " has no valid (non-NaN) point");
}

}  // namespace detail

SupportPlane fitSupportPlane(const cv::Mat& points, const SupportPlaneParams& params) {
    detail::checkOrganizedPoints(points, "fitSupportPlane: points");
    CV_CheckGE(params.subsample, 1, "fitSupportPlane: params.subsample");
    std::vector<cv::Vec3f> sample;
    for (int v = 0; v < points.rows; v += params.subsample) {
        const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
        for (int u = 0; u < points.cols; u += params.subsample)
            if (std::isfinite(p[u][2])) sample.push_back(p[u]);
    }
    if (sample.size() < 3) CV_Error(cv::Error::StsBadArg, "fitSupportPlane: points has fewer than 3 valid samples");
    int ransacInliers = 0;
    SupportPlane plane;
    plane.coefficients = detail::ransacPlane(sample, params.ransacThreshold, params.maxIterations, ransacInliers);
    plane.mask = cv::Mat::zeros(points.size(), CV_8UC1);
    plane.height.create(points.size(), CV_32FC1);
    std::atomic<int> valid(0), inliers(0);
    cv::parallel_for_(cv::Range(0, points.rows), [&](const cv::Range& rows) {
        int rangeValid = 0, rangeInliers = 0;
        for (int v = rows.start; v < rows.end; ++v) {
            const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
            float* h = plane.height.ptr<float>(v);
            uchar* m = plane.mask.ptr<uchar>(v);
            for (int u = 0; u < points.cols; ++u) {
                bool finite = std::isfinite(p[u][2]);
                h[u] = finite ? (float)plane.heightOf(p[u]) : std::numeric_limits<float>::quiet_NaN();
                m[u] = finite && std::abs(h[u]) <= sensorBand(p[u][2], params.inlierSigmas) ? 255 : 0;
                rangeValid += finite;
                rangeInliers += m[u] != 0;
            }
        }
        valid += rangeValid;
        inliers += rangeInliers;
    });
    plane.inliers = inliers;
    if (plane.inliers < params.minInlierFraction * valid)
        CV_Error(cv::Error::StsBadArg, "fitSupportPlane: no support plane in points (" + std::to_string(plane.inliers) +
                                           " of " + std::to_string(valid.load()) + " valid points on the best plane)");
    return plane;
}

}  // namespace secperc
}  // namespace cv
