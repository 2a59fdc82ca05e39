// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_RENDERER_HPP
#define OPENCV_OMNISIM_RENDERER_HPP

#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnisim/synthetic_scene.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Image formation options of OmniRenderer. */
struct CV_EXPORTS RenderOptions {
    int supersample = 2;       //!< samples per pixel and axis (2 = 2x2)
    double blurSigma = 0.5;    //!< Gaussian blur (pixels): lens softness
    double vignetting = 0.25;  //!< brightness loss at the rim: 1 - v (r / r_rim)^2
    double noiseSigma = 2.0;   //!< Gaussian sensor noise (grey levels of 255)
    double maxDistance = 250;  //!< boxes farther than this are skipped (outdoor haze hides them)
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
    @param noiseSeed seed of the sensor noise. */
    void render(const SyntheticScene& scene, const omnieval::StampedPose& cameraToWorld, Mat& image,
                Mat* depth = nullptr, uint64 noiseSeed = 0) const;

    /** @brief Valid-pixel mask (255 inside the mirror annulus, one pixel eroded at both borders). */
    const Mat& mask() const { return mask_; }
    /** @brief The camera. */
    const omnicam::HyperbolicCamera& camera() const { return camera_; }

private:
    omnicam::HyperbolicCamera camera_;
    RenderOptions options_;
    std::vector<Vec3f> rays_;  // camera-frame rays, supersample^2 per pixel, row-major; zero if none
    Mat mask_, self_, vignette_;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
