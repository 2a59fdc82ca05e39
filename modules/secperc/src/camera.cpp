// Pinhole intrinsics, their YAML file and depth -> organized cloud.
#include "precomp.hpp"
#include "opencv_yaml_text.hpp"
#include <opencv2/sec/yaml_reader.hpp>

#include <cstdlib>

namespace cv {
namespace secperc {

void PinholeCamera::validate(const std::string& source) const {
    if (width <= 0 || height <= 0)
        CV_Error(cv::Error::StsBadArg, source + ": image size must be positive, got width=" + std::to_string(width) +
                                           " height=" + std::to_string(height));
    if (width > kMaxSide || height > kMaxSide || int64(width) * height > kMaxPixels)
        CV_Error(cv::Error::StsBadArg,
                 source + ": image size width=" + std::to_string(width) + " height=" + std::to_string(height) +
                     " past the limit (each side <= " + std::to_string(kMaxSide) + ", width x height <= " +
                     std::to_string(kMaxPixels) + " pixels, PinholeCamera::kMaxSide/kMaxPixels)");
    if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
        CV_Error(cv::Error::StsBadArg, source + ": focal lengths must be positive and finite, got fx=" +
                                           std::to_string(fx) + " fy=" + std::to_string(fy));
    if (!(cx >= 0 && cx < width) || !(cy >= 0 && cy < height))
        CV_Error(cv::Error::StsBadArg, source + ": principal point outside the image, got cx=" + std::to_string(cx) +
                                           " cy=" + std::to_string(cy));
}

cv::Matx33d PinholeCamera::matrix() const { return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1); }

namespace {

using cv::sec::detail::YamlNode;

std::string where(const std::string& file, const YamlNode& node, const std::string& key) {
    return file + ": key '" + key + "'" + (node.line > 0 ? " (line " + std::to_string(node.line) + ")" : "");
}

/** A plain number scalar (what cv::FileNode::isReal / isInt accept), finite. */
double requireNumber(const YamlNode& node, const std::string& file, const std::string& key) {
    const char* text = node.text.c_str();
    char* end = nullptr;
    const double v = node.kind == YamlNode::SCALAR && node.plain && !node.text.empty() ? std::strtod(text, &end) : 0;
    if (!end || *end != '\0' || !std::isfinite(v))
        CV_Error(cv::Error::StsBadArg, where(file, node, key) + " missing or not a number");
    return v;
}

/** An image side: an integer in [1, kMaxSide] (checked before the cast, a double past int range is UB). */
int requireSide(const YamlNode& node, const std::string& file, const std::string& key) {
    const double v = requireNumber(node, file, key);
    if (v != std::floor(v) || v < 1 || v > PinholeCamera::kMaxSide)
        CV_Error(cv::Error::StsBadArg, where(file, node, key) + " must be an integer in [1, " +
                                           std::to_string(PinholeCamera::kMaxSide) + "], got " + node.text);
    return (int)v;
}

/** The 3x3 `camera_matrix` (rows, cols, data) as OpenCV's calibration writes it. */
cv::Matx33d requireMatrix(const YamlNode& node, const std::string& file) {
    if (!node.isMap() || requireNumber(node["rows"], file, "camera_matrix.rows") != 3 ||
        requireNumber(node["cols"], file, "camera_matrix.cols") != 3 || !node["data"].isSeq() ||
        node["data"].size() != 9)
        CV_Error(cv::Error::StsBadArg, where(file, node, "camera_matrix") + " must be 3x3 (rows: 3, cols: 3, 9 data)");
    cv::Matx33d k;
    for (int i = 0; i < 9; ++i) k.val[i] = requireNumber(node["data"].items[i], file, "camera_matrix.data");
    return k;
}

}  // namespace

PinholeCamera readCamera(const std::string& filename) {
    if (filename.empty()) return PinholeCamera::kinect();
    const YamlNode root = cv::sec::detail::openYaml(
        detail::withoutMatrixTag(cv::sec::detail::readTextFile(filename, "intrinsics")), filename);
    if (!root.isMap()) CV_Error(cv::Error::StsBadArg, filename + ": intrinsics file is not a YAML map");
    PinholeCamera c;
    if (!root["camera_matrix"].isNone()) {
        const cv::Matx33d k = requireMatrix(root["camera_matrix"], filename);
        c.fx = k(0, 0);
        c.fy = k(1, 1);
        c.cx = k(0, 2);
        c.cy = k(1, 2);
        c.width = requireSide(root["image_width"], filename, "image_width");
        c.height = requireSide(root["image_height"], filename, "image_height");
    } else {
        c.width = requireSide(root["width"], filename, "width");
        c.height = requireSide(root["height"], filename, "height");
        c.fx = requireNumber(root["fx"], filename, "fx");
        c.fy = requireNumber(root["fy"], filename, "fy");
        c.cx = requireNumber(root["cx"], filename, "cx");
        c.cy = requireNumber(root["cy"], filename, "cy");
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
