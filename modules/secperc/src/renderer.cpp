// Ray-cast pinhole RGB-D renderer: one ray per pixel, rows in parallel, Kinect-class depth noise.
#include "precomp.hpp"

namespace cv {
namespace secperc {

RenderView RenderView::lookAt(const cv::Vec3d& eye, const cv::Vec3d& target, const PinholeCamera& camera) {
    cv::Vec3d z = cv::normalize(target - eye), up(0, 0, 1);
    cv::Vec3d x = z.cross(up);
    if (cv::norm(x) < 1e-9)  // looking straight down or up: any x perpendicular to z
        x = z.cross(cv::Vec3d(0, 1, 0));
    x = cv::normalize(x);
    cv::Vec3d y = z.cross(x);
    RenderView v;
    v.camera = camera;
    v.position = eye;
    v.rotation = cv::Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
    return v;
}

cv::Vec3d RenderView::toCamera(const cv::Vec3d& world) const { return rotation.t() * (world - position); }

namespace {

/** A procedural texture fixed to the object: a 2 cm checker of +-8 % brightness in its local frame. */
double checker(const Primitive& p, const cv::Vec3d& world) {
    cv::Vec3d q = p.rotation.t() * (world - p.centre);
    long cell = (long)std::floor(q[0] / 0.02) + (long)std::floor(q[1] / 0.02) + (long)std::floor(q[2] / 0.02);
    return (cell & 1) ? 1.08 : 0.92;
}

/** Depth after the sensor model: axial noise, disparity quantisation, range; 0 = dropout. */
double sensorDepth(double z, double cosIncidence, const DepthNoise& noise, cv::RNG& rng) {
    if (!noise.enabled) return z;
    if (cosIncidence < std::cos(noise.grazingDeg * CV_PI / 180.0) || rng.uniform(0.0, 1.0) < noise.dropoutRate)
        return 0;
    double sigma = noise.sigma0 + noise.sigma2 * (z - 0.4) * (z - 0.4);
    double noisy = z + rng.gaussian(sigma);
    double disparity = std::round(noise.baselineFocal / noisy / noise.disparityStep) * noise.disparityStep;
    double quantised = disparity > 0 ? noise.baselineFocal / disparity : 0;
    return (quantised < noise.minRange || quantised > noise.maxRange) ? 0 : quantised;
}

class RenderRows : public cv::ParallelLoopBody {
public:
    RenderRows(const std::vector<Primitive>& prims, const RenderView& view, const DepthNoise& noise, uint64 seed,
               RenderedFrame& out)
        : prims_(prims), view_(view), noise_(noise), seed_(seed), out_(out), light_(cv::normalize(view.light)) {}

    void operator()(const cv::Range& rows) const override {
        const PinholeCamera& cam = view_.camera;
        for (int v = rows.start; v < rows.end; ++v) {
            cv::RNG rng(seed_ * 0x9E3779B97F4A7C15ULL + (uint64)v * 7919 + 1);  // per row: thread-independent
            for (int u = 0; u < cam.width; ++u) {
                cv::Vec3d rayCam = cv::normalize(cv::Vec3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0));
                shade(u, v, rayCam, view_.rotation * rayCam, rng);
            }
        }
    }

private:
    void shade(int u, int v, const cv::Vec3d& rayCam, const cv::Vec3d& ray, cv::RNG& rng) const {
        double best = -1;
        int index = -1;
        cv::Vec3d normal;
        for (size_t i = 0; i < prims_.size(); ++i) {
            if (!prims_[i].visible) continue;
            cv::Vec3d n;
            double t = prims_[i].intersect(view_.position, ray, 1e-6, n);
            if (t > 0 && (best < 0 || t < best)) {
                best = t;
                index = (int)i;
                normal = n;
            }
        }
        if (index < 0) {
            out_.depth.at<ushort>(v, u) = 0;
            out_.colour.at<cv::Vec3b>(v, u) = cv::Vec3b(40, 40, 40);
            out_.labels.at<int>(v, u) = 0;
            return;
        }
        const Primitive& p = prims_[index];
        cv::Vec3d hit = view_.position + best * ray;
        double z = sensorDepth(best * rayCam[2], std::abs(normal.dot(ray)), noise_, rng);
        out_.depth.at<ushort>(v, u) = (ushort)std::min(65535.0, std::round(z * 1000.0));
        double lambert = 0.35 + 0.65 * std::max(0.0, normal.dot(light_));
        double gain = lambert * checker(p, hit);
        cv::Vec3b& c = out_.colour.at<cv::Vec3b>(v, u);
        for (int k = 0; k < 3; ++k) {
            double jitter = noise_.enabled ? rng.gaussian(noise_.colourSigma) : 0.0;
            c[k] = cv::saturate_cast<uchar>(p.colour[k] * gain + jitter);
        }
        out_.labels.at<int>(v, u) = index + 1;
    }

    const std::vector<Primitive>& prims_;
    const RenderView& view_;
    const DepthNoise& noise_;
    uint64 seed_;
    RenderedFrame& out_;
    cv::Vec3d light_;
};

}  // namespace

RenderedFrame renderFrame(const std::vector<Primitive>& primitives, const RenderView& view, const DepthNoise& noise,
                          uint64 seed) {
    view.camera.validate("renderFrame: view.camera");
    if (primitives.empty()) CV_Error(cv::Error::StsBadArg, "renderFrame: primitives is empty");
    RenderedFrame out;
    out.depth.create(view.camera.height, view.camera.width, CV_16UC1);
    out.colour.create(view.camera.height, view.camera.width, CV_8UC3);
    out.labels.create(view.camera.height, view.camera.width, CV_32SC1);
    cv::parallel_for_(cv::Range(0, view.camera.height), RenderRows(primitives, view, noise, seed, out));
    return out;
}

std::vector<std::vector<cv::Vec3f>> worldPointsByLabel(const RenderedFrame& frame, const RenderView& view, int labels) {
    CV_CheckGE(labels, 0, "worldPointsByLabel: labels");
    cv::Mat pts = depthToPoints(frame.depth, view.camera);
    std::vector<std::vector<cv::Vec3f>> out(labels);
    for (int v = 0; v < pts.rows; ++v)
        for (int u = 0; u < pts.cols; ++u) {
            const cv::Vec3f& p = pts.at<cv::Vec3f>(v, u);
            int l = frame.labels.at<int>(v, u);
            if (l > 0 && l <= labels && std::isfinite(p[2]))
                out[l - 1].push_back(cv::Vec3f(view.rotation * cv::Vec3d(p) + view.position));
        }
    return out;
}

}  // namespace secperc
}  // namespace cv
