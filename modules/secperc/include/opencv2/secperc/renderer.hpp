// Ray-cast pinhole RGB-D renderer with a Kinect-class depth noise model.
#ifndef OPENCV_SECPERC_RENDERER_HPP
#define OPENCV_SECPERC_RENDERER_HPP

#include "opencv2/secperc/camera.hpp"
#include "opencv2/secperc/primitives.hpp"

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Depth noise of a Kinect-class structured-light sensor (defaults: Kinect v1 figures, Nguyen et al. 2012
axial sigma and Khoshelham & Elberink 2012 disparity step). enabled = false renders exact depth. */
struct CV_EXPORTS DepthNoise {
    bool enabled = true;                   //!< false: exact depth, no dropouts
    double sigma0 = 0.0012;                //!< axial sigma(z) = sigma0 + sigma2 * (z - 0.4)^2, metres
    double sigma2 = 0.0019;                //!< see sigma0
    double baselineFocal = 0.075 * 580.0;  //!< b * f in metre-pixels: disparity d = bf / z
    double disparityStep = 0.125;          //!< disparity quantisation in pixels (1/8 px)
    double minRange = 0.5;                 //!< no depth closer than this, metres
    double maxRange = 3.5;                 //!< no depth beyond this, metres
    double grazingDeg = 78.0;              //!< dropout where the angle between ray and normal exceeds this
    double dropoutRate = 0.002;            //!< extra random dropouts per pixel
    double colourSigma = 3.0;              //!< colour noise, grey levels
};

/** Camera pose and light for a rendering. */
struct CV_EXPORTS RenderView {
    PinholeCamera camera;                         //!< intrinsics
    cv::Matx33d rotation = cv::Matx33d::eye();    //!< camera-to-world rotation
    cv::Vec3d position = cv::Vec3d(0, 0, 0);      //!< camera centre in the world
    cv::Vec3d light = cv::Vec3d(0.3, -0.4, 1.0);  //!< direction towards the light (world)

    /** A camera at @p eye looking at @p target with world z up on the image top. */
    static RenderView lookAt(const cv::Vec3d& eye, const cv::Vec3d& target,
                             const PinholeCamera& camera = PinholeCamera::kinect());
    /** World point -> camera frame. */
    cv::Vec3d toCamera(const cv::Vec3d& world) const;
};

/** What the renderer produces for one view. */
struct CV_EXPORTS RenderedFrame {
    cv::Mat depth;   //!< CV_16UC1 millimetres, 0 = no measurement
    cv::Mat colour;  //!< CV_8UC3 BGR with Lambert shading and a procedural texture
    cv::Mat labels;  //!< CV_32SC1: 1 + index of the primitive seen at the pixel, 0 = nothing (exact,
                     //!< before dropouts; pixels without depth keep their label)
};

/** Renders @p primitives (invisible ones skipped) by casting one ray per pixel, rows in parallel
(cv::parallel_for_). Noise is drawn from a generator seeded by @p seed, so a (scene, view, seed) triple
always gives the same images. CV_Error(StsBadArg) on invalid intrinsics or an empty primitive list. */
CV_EXPORTS RenderedFrame renderFrame(const std::vector<Primitive>& primitives, const RenderView& view,
                                     const DepthNoise& noise = DepthNoise(), uint64 seed = 0);

/** The measured points of @p frame in the world frame of @p view, grouped by label: element i holds the
points whose label is i + 1 (pixels with depth only), for @p labels groups. */
CV_EXPORTS std::vector<std::vector<cv::Vec3f>> worldPointsByLabel(const RenderedFrame& frame, const RenderView& view,
                                                                  int labels);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
