// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_RENDERER_HPP
#define OPENCV_OMNISIM_RENDERER_HPP

#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnisim/synthetic_scene.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief The physical sensor model of OmniRenderer (issue #19): motion blur over the exposure, shot and read noise
in electrons, and the exposure gain that AutoExposure sets. Off by default (the frames of urban_canyon, indoor and
office_eight are those of the legacy model); omni_sim switches it on for urban_loop and fast_yaw.

Image formation with `enabled` (per pixel, in this order): the radiance L in [0, 1] is averaged over the
exposure (renderExposure()'s sub-frame poses), blurred by RenderOptions::blurSigma (lens), multiplied by the
vignetting 1 - v (r / r_rim)^2 (RenderOptions::vignetting) and by 255 * gain, giving the mean level m (grey levels).
The sensor collects e = m * electronsPerLevel electrons; the output is m + (sqrt(e) n1 + readNoise n2) /
electronsPerLevel with n1, n2 standard normal (shot noise, the Gaussian limit of Poisson, and read noise), rounded
and saturated to 8 bits (the full well is 255 * electronsPerLevel). So the noise variance in grey levels is
m / electronsPerLevel + (readNoise / electronsPerLevel)^2 (plus 1/12 from the rounding). */
struct CV_EXPORTS SensorModel {
    bool enabled = false;           //!< false: legacy model (Gaussian noise RenderOptions::noiseSigma, no blur)
    double exposureTime = 0.01;     //!< s: the frame integrates the motion over this time, centred on its stamp
    int exposureSamples = 4;        //!< sub-frame poses across the exposure, in [1, 64]
    double electronsPerLevel = 20;  //!< conversion gain (electrons per grey level; full well 5100 e-), > 0
    double readNoise = 8;           //!< read noise (electrons, standard deviation), >= 0
    bool autoExposure = true;       //!< omni_sim drives the gain with AutoExposure (false: gain 1)
    double targetLevel = 110;       //!< auto-exposure: mean grey level it aims at, in (0, 255)
    double exposureLag = 0.4;       //!< auto-exposure: time constant (s) of its first-order lag, >= 0
    double minGain = 0.25;          //!< auto-exposure: smallest gain, > 0
    double maxGain = 4;             //!< auto-exposure: largest gain, >= minGain
    /** @brief Throws StsBadArg naming the first bad field and its value ("SensorModel.readNoise must be >= 0"). */
    void validate() const;
};

/** @brief Image formation options of OmniRenderer: sampling, lens, vignetting, noise (legacy model) and the physical
sensor model (SensorModel; vignetting is applied before its noise, so the noise follows the vignetted signal). */
struct CV_EXPORTS RenderOptions {
    int supersample = 2;       //!< samples per pixel and axis (2 = 2x2)
    double blurSigma = 0.5;    //!< Gaussian blur (pixels): lens softness
    double vignetting = 0.25;  //!< brightness loss at the rim: 1 - v (r / r_rim)^2
    double noiseSigma = 2.0;   //!< Gaussian sensor noise (grey levels of 255) of the legacy model
    double maxDistance = 250;  //!< boxes farther than this are skipped (outdoor haze hides them)
    SensorModel sensor;        //!< the physical sensor model (off by default)
};

/** @brief Largest image OmniRenderer renders (pixels, width x height: 4096 x 4096): every buffer is allocated
from the camera's image size, so a larger one is refused, not allocated (issue #17). */
const int64 kMaxRenderPixels = int64(4096) * 4096;
/** @brief Largest ray table (pixels x supersample^2 samples, 12 bytes each: 768 MiB), allocated once by the
constructor; e.g. a 4096 x 4096 image renders with supersample <= 2. */
const int64 kMaxRenderRays = int64(1) << 26;

/** @brief CPU ray caster rendering a SyntheticScene through the exact hyperbolic mirror (thesis Eq. 2.12).

The rays of all sub-pixel samples are computed once with omnicam::HyperbolicCamera::unproject (T_H); each frame
rotates them into the world and traces them with cv::parallel_for_. Output: 8-bit grey image, the mirror
rim (outside) black and the central self-reflection (camera body) dark; mask() marks valid pixels.
*/
class CV_EXPORTS OmniRenderer {
public:
    /** @brief Throws StsBadArg for supersample outside [1, 4], negative blur, vignetting or noise, or an
    image past kMaxRenderPixels / a ray table past kMaxRenderRays (naming the limit). */
    OmniRenderer(const omnicam::HyperbolicCamera& camera, const RenderOptions& options = RenderOptions());

    /** @brief Renders one frame.
    @param scene the scene.
    @param cameraToWorld pose of the camera frame (origin at the mirror focus F1).
    @param image output CV_8U image.
    @param depth if not null, receives CV_32F ray distances from F1 of the pixel centres (0 where invalid).
    @param noiseSeed seed of the sensor noise.
    With SensorModel::enabled this is renderExposure() of the one pose at gain 1 (depth traced separately). */
    void render(const SyntheticScene& scene, const omnieval::StampedPose& cameraToWorld, Mat& image,
                Mat* depth = nullptr, uint64 noiseSeed = 0) const;

    /** @brief Renders one frame integrated over an exposure (the SensorModel; the legacy model if it is off).
    @param scene the scene.
    @param exposure camera poses across the exposure (motion blur; one pose = none). Sub-pixel sample j of a pixel
           (x, y) sees pose (j + x + y) mod K; a pixel takes max(supersample^2, K) samples, so with K <= supersample^2
           blur costs nothing.
    @param gain exposure gain (AutoExposure::gain()), > 0.
    @param image output CV_8U image.
    @param meanLevel if not null, receives the mean noise-free level (grey levels) inside mask(), AutoExposure's
           input.
    @param noiseSeed seed of the sensor noise.
    Throws StsBadArg for an empty exposure, more than 64 poses or a gain <= 0. */
    void renderExposure(const SyntheticScene& scene, const std::vector<omnieval::StampedPose>& exposure, double gain,
                        Mat& image, double* meanLevel = nullptr, uint64 noiseSeed = 0) const;

    /** @brief The options. */
    const RenderOptions& options() const { return options_; }
    /** @brief Valid-pixel mask (255 inside the mirror annulus, one pixel eroded at both borders). */
    const Mat& mask() const { return mask_; }
    /** @brief The camera. */
    const omnicam::HyperbolicCamera& camera() const { return camera_; }

private:
    omnicam::HyperbolicCamera camera_;
    RenderOptions options_;
    std::vector<Vec3f> rays_;  // camera-frame rays, supersample^2 per pixel, row-major; zero if none
    Mat mask_, self_, vignette_;
    void traceRadiance(const SyntheticScene& scene, const std::vector<omnieval::StampedPose>& poses, Mat& radiance,
                       Mat* depth) const;
    void finishImage(Mat& image, Mat* depth) const;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
