// The support plane of an organized cloud: RANSAC on a subsample, then a per-pixel depth band.
#include "pcl_backend.hpp"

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
    cv::Mat z;
    cv::extractChannel(points, z, 2);
    if (cv::countNonZero(z == z) == 0)  // NaN != NaN
        CV_Error(cv::Error::StsBadArg, what + " has no valid (non-NaN) point");
}

}  // namespace detail

SupportPlane fitSupportPlane(const cv::Mat& points, const SupportPlaneParams& params) {
    detail::checkOrganizedPoints(points, "fitSupportPlane: points");
    CV_CheckGE(params.subsample, 1, "fitSupportPlane: params.subsample");
    std::vector<cv::Vec3f> sample;
    int valid = 0;
    for (int v = 0; v < points.rows; ++v)
        for (int u = 0; u < points.cols; ++u) {
            const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
            if (!std::isfinite(p[2])) continue;
            ++valid;
            if (v % params.subsample == 0 && u % params.subsample == 0) sample.push_back(p);
        }
    if (sample.size() < 3) CV_Error(cv::Error::StsBadArg, "fitSupportPlane: points has fewer than 3 valid samples");
    int ransacInliers = 0;
    SupportPlane plane;
    plane.coefficients = detail::ransacPlane(sample, params.ransacThreshold, params.maxIterations, ransacInliers);
    plane.mask = cv::Mat::zeros(points.size(), CV_8UC1);
    plane.height.create(points.size(), CV_32FC1);
    cv::parallel_for_(cv::Range(0, points.rows), [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
            const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
            float* h = plane.height.ptr<float>(v);
            uchar* m = plane.mask.ptr<uchar>(v);
            for (int u = 0; u < points.cols; ++u) {
                h[u] = std::isfinite(p[u][2]) ? (float)plane.heightOf(p[u]) : std::numeric_limits<float>::quiet_NaN();
                m[u] = std::isfinite(h[u]) && std::abs(h[u]) <= sensorBand(p[u][2], params.inlierSigmas) ? 255 : 0;
            }
        }
    });
    plane.inliers = cv::countNonZero(plane.mask);
    if (plane.inliers < params.minInlierFraction * valid)
        CV_Error(cv::Error::StsBadArg, "fitSupportPlane: no support plane in points (" + std::to_string(plane.inliers) +
                                           " of " + std::to_string(valid) + " valid points on the best plane)");
    return plane;
}

}  // namespace secperc
}  // namespace cv
