// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// CPU ray caster through the exact hyperbolic mirror (thesis Eq. 2.12-2.13): supersampling, blur,
// vignetting, sensor noise, 8-bit output, rim and self-reflection masked.
#include "precomp.hpp"
#include "option_check.hpp"

namespace cv {
namespace omnisim {

const int kMaxExposureSamples = 64;

void SensorModel::validate() const {
    const detail::OptionCheck check("SensorModel");
    check(exposureTime >= 0, "exposureTime", exposureTime, ">= 0");
    check(exposureSamples >= 1 && exposureSamples <= kMaxExposureSamples, "exposureSamples", exposureSamples,
          "in [1, 64]");
    check.positive("electronsPerLevel", electronsPerLevel);
    check(readNoise >= 0, "readNoise", readNoise, ">= 0");
    check(targetLevel > 0 && targetLevel < 255, "targetLevel", targetLevel, "in (0, 255)");
    check(exposureLag >= 0, "exposureLag", exposureLag, ">= 0");
    check.positive("minGain", minGain);
    check(maxGain >= minGain, "maxGain", maxGain, ">= minGain");
}

OmniRenderer::OmniRenderer(const HyperbolicCamera& camera, const RenderOptions& o) : camera_(camera), options_(o) {
    o.sensor.validate();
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

// Mean radiance in [0, 1] of every pixel over its sub-pixel rays; sub-pixel sample j of pixel (x, y) sees pose
// (j + x + y) mod K (the diagonal shift keeps neighbouring pixels from seeing the same instants), so one pose is
// the legacy renderer sample for sample.
void OmniRenderer::traceRadiance(const SyntheticScene& scene, const std::vector<StampedPose>& poses, Mat& radiance,
                                 Mat* depth) const {
    const Size size = camera_.imageSize();
    const int ss = options_.supersample, n = ss * ss, K = (int)poses.size(), samples = std::max(n, K);
    std::vector<Matx33d> R(K);
    std::vector<Vec3d> origin(K);
    std::vector<BoxCandidates> near(K);
    for (int k = 0; k < K; ++k) {
        R[k] = poses[k].rotation();
        origin[k] = poses[k].position;
        near[k] = scene.boxesNear(origin[k], options_.maxDistance);
        if (near[k].index.empty() && !scene.hasSky)
            CV_Error(Error::StsBadArg, "OmniRenderer::render: the scene has no boxes");
    }
    radiance.create(size, CV_32F);
    radiance.setTo(Scalar(0));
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
                for (int j = 0; j < samples; ++j) {
                    const int k = j % n, p = (j + x + y) % K;
                    if (r[k][2] == 0 && r[k][0] == 0 && r[k][1] == 0) continue;
                    const Vec3d dir = R[p] * Vec3d(r[k]);
                    double dist;
                    sum += scene.trace(origin[p], dir, near[p], dist);
                    if (valid == 0 || j == n / 2) centreDistance = dist;
                    ++valid;
                }
                out[x] = valid ? sum / valid : 0.0f;
                if (dep) dep[x] = valid && std::isfinite(centreDistance) ? (float)centreDistance : 0.0f;
            }
        }
    });
    if (options_.blurSigma > 0) GaussianBlur(radiance, radiance, Size(), options_.blurSigma);
}

void OmniRenderer::finishImage(Mat& image, Mat* depth) const {
    image.setTo(Scalar(0), mask_ == 0);
    image.setTo(Scalar(18), self_);  // the camera body seen in the mirror's centre
    if (depth) depth->setTo(Scalar(0), mask_ == 0);
}

void OmniRenderer::render(const SyntheticScene& scene, const StampedPose& pose, Mat& image, Mat* depth,
                          uint64 noiseSeed) const {
    if (options_.sensor.enabled) {
        renderExposure(scene, {pose}, 1.0, image, nullptr, noiseSeed);
        if (depth) {
            Mat unused;
            traceRadiance(scene, {pose}, unused, depth);
            depth->setTo(Scalar(0), mask_ == 0);
        }
        return;
    }
    const Size size = camera_.imageSize();
    Mat radiance;
    traceRadiance(scene, {pose}, radiance, depth);
    multiply(radiance, vignette_, radiance, 255.0);
    Mat noise(size, CV_32F);
    RNG rng(noiseSeed * 2654435761ULL + 12345);
    rng.fill(noise, RNG::NORMAL, 0.0, options_.noiseSigma);
    radiance += noise;
    radiance.convertTo(image, CV_8U);  // saturating 8-bit conversion
    finishImage(image, depth);
}

void OmniRenderer::renderExposure(const SyntheticScene& scene, const std::vector<StampedPose>& exposure, double gain,
                                  Mat& image, double* meanLevel, uint64 noiseSeed) const {
    if (exposure.empty() || (int)exposure.size() > kMaxExposureSamples)
        CV_Error_(Error::StsBadArg, ("OmniRenderer::renderExposure: exposure must hold 1-%d poses, got %d",
                                     kMaxExposureSamples, (int)exposure.size()));
    if (!(gain > 0 && std::isfinite(gain)))
        CV_Error_(Error::StsBadArg, ("OmniRenderer::renderExposure: gain must be > 0, got %g", gain));
    const SensorModel& m = options_.sensor;
    Mat level;
    traceRadiance(scene, exposure, level, nullptr);
    multiply(level, vignette_, level, 255.0 * gain);  // mean level (grey levels) before the noise
    if (meanLevel) *meanLevel = mean(level, mask_)[0];
    const Size size = camera_.imageSize();
    // Shot noise sqrt(e) n1 and read noise r n2 in electrons, back to grey levels.
    Mat shot, read(size, CV_32F), electrons = level * m.electronsPerLevel;
    RNG rng(noiseSeed * 2654435761ULL + 777);
    electrons = cv::max(electrons, 0.0);
    sqrt(electrons, shot);
    Mat n1(size, CV_32F);
    rng.fill(n1, RNG::NORMAL, 0.0, 1.0);
    rng.fill(read, RNG::NORMAL, 0.0, m.readNoise);
    level += (shot.mul(n1) + read) * (1.0 / m.electronsPerLevel);
    level.convertTo(image, CV_8U);  // rounding, saturating at the full well (255)
    finishImage(image, nullptr);
}

}  // namespace omnisim
}  // namespace cv
