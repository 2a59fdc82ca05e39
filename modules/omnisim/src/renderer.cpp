// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// CPU ray caster through the exact hyperbolic mirror (thesis Eq. 2.12-2.13): supersampling, blur,
// vignetting, sensor noise, 8-bit output, rim and self-reflection masked.
#include "precomp.hpp"

namespace cv {
namespace omnisim {

OmniRenderer::OmniRenderer(const HyperbolicCamera& camera, const RenderOptions& o) : camera_(camera), options_(o) {
    if (o.supersample < 1 || o.supersample > 4)
        CV_Error_(Error::StsBadArg, ("OmniRenderer: supersample must be in [1, 4], got %d", o.supersample));
    if (!(o.blurSigma >= 0) || !(o.vignetting >= 0 && o.vignetting < 1) || !(o.noiseSigma >= 0) || !(o.maxDistance > 0))
        CV_Error_(Error::StsBadArg, ("OmniRenderer: need blurSigma >= 0, vignetting in [0, 1), noiseSigma >= 0, "
                                     "maxDistance > 0; got %g, %g, %g, %g",
                                     o.blurSigma, o.vignetting, o.noiseSigma, o.maxDistance));
    const Size size = camera.imageSize();
    const int ss = o.supersample;
    if (size.width <= 0 || size.height <= 0 || (int64)size.width * size.height > kMaxRenderPixels)
        CV_Error_(Error::StsBadArg, ("OmniRenderer: image size %dx%d outside (0, kMaxRenderPixels=%lld pixels]",
                                     size.width, size.height, (long long)kMaxRenderPixels));
    if ((int64)size.width * size.height * ss * ss > kMaxRenderRays)
        CV_Error_(Error::StsBadArg, ("OmniRenderer: %dx%d pixels x supersample %d^2 = %lld rays, more than the limit "
                                     "kMaxRenderRays=%lld (lower the supersampling)",
                                     size.width, size.height, ss, (long long)size.width * size.height * ss * ss,
                                     (long long)kMaxRenderRays));
    rays_.assign((size_t)size.area() * ss * ss, Vec3f(0, 0, 0));
    const Point2d c = camera.params().center;
    const double rim = camera.rimImageRadius();
    mask_.create(size, CV_8U);
    self_.create(size, CV_8U);
    vignette_.create(size, CV_32F);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            for (int j = 0; j < ss; ++j)
                for (int i = 0; i < ss; ++i) {
                    const Point2d px(x + (i + 0.5) / ss - 0.5, y + (j + 0.5) / ss - 0.5);
                    Vec3d b;
                    if (camera.unproject(px, b)) rays_[((size_t)y * size.width + x) * ss * ss + j * ss + i] = Vec3f(b);
                }
            const double r = std::hypot(x - c.x, y - c.y);
            // One pixel margin at both borders: those pixels mix mirror and background.
            mask_.at<uchar>(y, x) = r >= camera.params().selfRadius + 1 && r <= rim - 1 ? 255 : 0;
            self_.at<uchar>(y, x) = r < camera.params().selfRadius ? 255 : 0;
            vignette_.at<float>(y, x) = (float)(1 - o.vignetting * std::min(1.0, (r / rim) * (r / rim)));
        }
}

void OmniRenderer::render(const SyntheticScene& scene, const StampedPose& pose, Mat& image, Mat* depth,
                          uint64 noiseSeed) const {
    const Size size = camera_.imageSize();
    const int ss = options_.supersample, n = ss * ss;
    const Matx33d R = pose.rotation();
    const Vec3d origin = pose.position;
    const BoxCandidates near = scene.boxesNear(origin, options_.maxDistance);
    if (near.index.empty() && !scene.hasSky) CV_Error(Error::StsBadArg, "OmniRenderer::render: the scene has no boxes");
    Mat radiance(size, CV_32F, Scalar(0));
    if (depth) depth->create(size, CV_32F);
    parallel_for_(Range(0, size.height), [&](const Range& rows) {
        for (int y = rows.start; y < rows.end; ++y) {
            float* out = radiance.ptr<float>(y);
            float* dep = depth ? depth->ptr<float>(y) : nullptr;
            for (int x = 0; x < size.width; ++x) {
                const Vec3f* r = &rays_[((size_t)y * size.width + x) * n];
                float sum = 0;
                int valid = 0;
                double centreDistance = 0;
                for (int k = 0; k < n; ++k) {
                    if (r[k][2] == 0 && r[k][0] == 0 && r[k][1] == 0) continue;
                    const Vec3d dir = R * Vec3d(r[k]);
                    double dist;
                    sum += scene.trace(origin, dir, near, dist);
                    if (valid == 0 || k == n / 2) centreDistance = dist;
                    ++valid;
                }
                out[x] = valid ? sum / valid : 0.0f;
                if (dep) dep[x] = valid && std::isfinite(centreDistance) ? (float)centreDistance : 0.0f;
            }
        }
    });
    if (options_.blurSigma > 0) GaussianBlur(radiance, radiance, Size(), options_.blurSigma);
    multiply(radiance, vignette_, radiance, 255.0);
    Mat noise(size, CV_32F);
    RNG rng(noiseSeed * 2654435761ULL + 12345);
    rng.fill(noise, RNG::NORMAL, 0.0, options_.noiseSigma);
    radiance += noise;
    radiance.convertTo(image, CV_8U);  // saturating 8-bit conversion
    image.setTo(Scalar(0), mask_ == 0);
    image.setTo(Scalar(18), self_);  // the camera body seen in the mirror's centre
    if (depth) depth->setTo(Scalar(0), mask_ == 0);
}

}  // namespace omnisim
}  // namespace cv
