// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_HYPERBOLIC_CAMERA_HPP
#define OPENCV_OMNICAM_HYPERBOLIC_CAMERA_HPP

#include "opencv2/omnicam/camera_model.hpp"

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Geometry of a pinhole camera under a hyperbolic mirror (thesis 2.2.1, Eq. 2.12).

The mirror is the upper sheet of (z + eps)^2 / a^2 - r^2 / b^2 = 1, eps = sqrt(a^2 + b^2), in a frame
with its origin at the mirror focus F1 (the single viewpoint) and z up; the camera's pinhole sits at the
second focus F2 = (0, 0, -2 eps), looking up with focal length f (pixels) and principal point (cx, cy).
*/
struct CV_EXPORTS HyperbolicMirrorParams {
    double a = 0.02;               //!< semi-major axis a of Eq. 2.12 (metres)
    double b = 0.02;               //!< semi-minor axis b of Eq. 2.12 (metres)
    double focal = 600.0;          //!< camera focal length (pixels)
    Point2d center{239.5, 239.5};  //!< principal point (u, v)
    Size size{480, 480};           //!< image size (thesis: 480 x 480)
    double rimRadius = 0.03;       //!< radius of the mirror rim (metres): rays beyond are not reflected
    double selfRadius = 40.0;      //!< image radius (pixels) of the central self-reflection (camera body)

    /** @brief The mirror used throughout this module: 480x480, horizon on radius ~220 px (see README). */
    static HyperbolicMirrorParams standard();
    /** @brief standard() for a square image of `size` pixels: focal length and self-reflection scaled, so
        the field of view stays the same (small images for tests and quick renders). size must be > 0. */
    static HyperbolicMirrorParams standardForSize(int size);
};

/** @brief The exact hyperbolic catadioptric camera of thesis Eq. 2.12-2.13 (no polynomial approximation).

unproject() is T_H without the pose: pixel -> camera ray -> reflection point on the mirror -> bearing from
F1. project() is T_H^-1 (Eq. 2.13 in closed form): the ray to F1 meets the mirror at t = b^2 / (a - eps d_z)
and is imaged by the pinhole. Camera frame as PolynomialCamera: x along columns, y along rows, z up.
*/
class CV_EXPORTS HyperbolicCamera : public CameraModel {
public:
    /** @brief Builds the model; throws StsBadArg for non-positive a, b, focal, rim or an empty size. */
    explicit HyperbolicCamera(const HyperbolicMirrorParams& params = HyperbolicMirrorParams::standard());

    bool project(const Vec3d& point, Point2d& pixel, Matx23d* jacobian = nullptr) const override;
    bool unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* jacobian = nullptr) const override;
    Size imageSize() const override { return params_.size; }
    std::string name() const override { return "hyperbolic"; }
    Ptr<CameraModel> clone() const override;
    /** Inside the image, between the self-reflection radius and the image of the mirror rim. */
    bool isValidPixel(const Point2d& pixel) const override;

    /** @brief Reflection point on the mirror (frame of F1) seen by a pixel (the o-hat of thesis 2.2.3). */
    bool mirrorPoint(const Point2d& pixel, Vec3d& point) const;

    /** @brief T_H of thesis 2.2.3: world position of the object seen at pixel at distance d from the
    reflection point, for a camera at position c with rotation R (camera to world). */
    bool imageToWorld(const Point2d& pixel, double d, const Vec3d& c, const Matx33d& R, Vec3d& world) const;

    /** @brief T_H^-1 of thesis Eq. 2.13: pixel of a world point for the camera pose (c, R). */
    bool worldToImage(const Vec3d& world, const Vec3d& c, const Matx33d& R, Point2d& pixel) const;

    /** @brief Image radius (pixels) of the mirror rim. */
    double rimImageRadius() const;
    /** @brief Image radius (pixels) of a ray with elevation angle (radians, 0 = horizon, > 0 up). */
    double imageRadiusOfElevation(double elevation) const;

    const HyperbolicMirrorParams& params() const { return params_; }

private:
    HyperbolicMirrorParams params_;
    double eps_;
};

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
