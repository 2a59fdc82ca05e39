// Pinhole intrinsics, their YAML file and depth -> organized cloud.
#include "precomp.hpp"

namespace cv {
namespace secperc {

void PinholeCamera::validate(const std::string& source) const {
    if (width <= 0 || height <= 0)
        CV_Error(cv::Error::StsBadArg, source + ": image size must be positive, got width=" + std::to_string(width) +
                                           " height=" + std::to_string(height));
    if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
        CV_Error(cv::Error::StsBadArg, source + ": focal lengths must be positive and finite, got fx=" +
                                           std::to_string(fx) + " fy=" + std::to_string(fy));
    if (!(cx >= 0 && cx < width) || !(cy >= 0 && cy < height))
        CV_Error(cv::Error::StsBadArg, source + ": principal point outside the image, got cx=" + std::to_string(cx) +
                                           " cy=" + std::to_string(cy));
}

cv::Matx33d PinholeCamera::matrix() const { return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1); }

namespace {

double requireNumber(const cv::FileNode& node, const std::string& file, const std::string& key) {
    if (node.empty() || (!node.isReal() && !node.isInt()))
        CV_Error(cv::Error::StsBadArg, file + ": key '" + key + "' missing or not a number");
    return (double)node;
}

}  // namespace

PinholeCamera readCamera(const std::string& filename) {
    if (filename.empty()) return PinholeCamera::kinect();
    cv::FileStorage fs;
    try {
        fs.open(filename, cv::FileStorage::READ);
    } catch (const cv::Exception&) {
        CV_Error(cv::Error::StsBadArg, filename + ": intrinsics file is not valid YAML");
    }
    if (!fs.isOpened()) CV_Error(cv::Error::StsBadArg, filename + ": cannot open intrinsics file");
    PinholeCamera c;
    if (!fs["camera_matrix"].empty()) {
        cv::Mat k;
        fs["camera_matrix"] >> k;
        if (k.rows != 3 || k.cols != 3) CV_Error(cv::Error::StsBadArg, filename + ": key 'camera_matrix' must be 3x3");
        k.convertTo(k, CV_64F);
        c.fx = k.at<double>(0, 0);
        c.fy = k.at<double>(1, 1);
        c.cx = k.at<double>(0, 2);
        c.cy = k.at<double>(1, 2);
        c.width = (int)requireNumber(fs["image_width"], filename, "image_width");
        c.height = (int)requireNumber(fs["image_height"], filename, "image_height");
    } else {
        c.width = (int)requireNumber(fs["width"], filename, "width");
        c.height = (int)requireNumber(fs["height"], filename, "height");
        c.fx = requireNumber(fs["fx"], filename, "fx");
        c.fy = requireNumber(fs["fy"], filename, "fy");
        c.cx = requireNumber(fs["cx"], filename, "cx");
        c.cy = requireNumber(fs["cy"], filename, "cy");
    }
    c.validate(filename);
    return c;
}

void writeCamera(const std::string& filename, const PinholeCamera& camera) {
    camera.validate("writeCamera: camera");
    cv::FileStorage fs(filename, cv::FileStorage::WRITE);
    if (!fs.isOpened()) CV_Error(cv::Error::StsBadArg, filename + ": cannot write intrinsics file");
    fs << "width" << camera.width << "height" << camera.height << "fx" << camera.fx << "fy" << camera.fy << "cx"
       << camera.cx << "cy" << camera.cy;
}

cv::Mat depthToPoints(const cv::Mat& depth, const PinholeCamera& camera) {
    camera.validate("depthToPoints: camera");
    CV_CheckType(depth.type(), depth.type() == CV_16UC1 || depth.type() == CV_32FC1,
                 "depthToPoints: depth must be CV_16UC1 (mm) or CV_32FC1 (m)");
    if (depth.cols != camera.width || depth.rows != camera.height)
        CV_Error(cv::Error::StsBadArg, "depthToPoints: depth is " + std::to_string(depth.cols) + "x" +
                                           std::to_string(depth.rows) + " but the camera is " +
                                           std::to_string(camera.width) + "x" + std::to_string(camera.height));
    cv::Mat metres;
    depth.convertTo(metres, CV_32F, depth.depth() == CV_16U ? 0.001 : 1.0);
    cv::Mat points(depth.size(), CV_32FC3);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float ifx = float(1.0 / camera.fx), ify = float(1.0 / camera.fy);
    cv::parallel_for_(cv::Range(0, depth.rows), [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
            const float* z = metres.ptr<float>(v);
            cv::Vec3f* out = points.ptr<cv::Vec3f>(v);
            const float y = float((v - camera.cy) * ify);
            for (int u = 0; u < depth.cols; ++u) {
                bool valid = z[u] > 0 && std::isfinite(z[u]);
                out[u] =
                    valid ? cv::Vec3f(float((u - camera.cx) * ifx) * z[u], y * z[u], z[u]) : cv::Vec3f(nan, nan, nan);
            }
        }
    });
    return points;
}

}  // namespace secperc
}  // namespace cv
