// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_CAMERA_MODEL_HPP
#define OPENCV_OMNICAM_CAMERA_MODEL_HPP

#include <opencv2/core.hpp>
#include <string>

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Common interface of all camera models: pixel <-> unit bearing vector in the camera frame.

Pixels are (u, v) = (column, row) with the centre of the top-left pixel at (0, 0). Bearings are unit
vectors; omnidirectional models return rays more than 90 degrees off the optical axis correctly (never
x/z-normalised points). Jacobians are analytic.
*/
class CV_EXPORTS_W CameraModel {
public:
    virtual ~CameraModel();

    /** @brief Projects a 3-D point of the camera frame to a pixel.
    @param point point in the camera frame (any non-zero scale).
    @param pixel output pixel (u, v).
    @param jacobian if not null, receives d(pixel)/d(point), a 2x3 matrix.
    @return false if the point has no image in this model (behind the camera, outside the mirror); pixel
            may then be outside the image. */
    virtual bool project(const Vec3d& point, Point2d& pixel, Matx23d* jacobian = nullptr) const = 0;

    /** @brief Lifts a pixel to a unit bearing vector in the camera frame.
    @param pixel pixel (u, v).
    @param bearing output unit vector.
    @param jacobian if not null, receives d(bearing)/d(pixel), a 3x2 matrix.
    @return false if the pixel has no ray in this model. */
    virtual bool unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* jacobian = nullptr) const = 0;

    /** @brief project() on N points at once: the array form that Python (`cv2.omnicam`, `robovision.omnicam`:
    `pixels, valid = camera.project(points)`) and bulk callers use.
    @param points N x 3 one-channel or N x 1 three-channel array of camera-frame points, CV_32F or CV_64F.
    @param pixels output N x 2 CV_64F pixels (u, v); meaningful only where valid is 1.
    @param valid output N x 1 CV_8U: 1 where the point has an image in the model, else 0.
    Throws StsBadArg naming `points` for any other shape or depth. */
    CV_WRAP_AS(project) void projectPoints(InputArray points, OutputArray pixels, OutputArray valid) const;

    /** @brief unproject() on N pixels at once (Python: `bearings, valid = camera.unproject(pixels)`).
    @param pixels N x 2 one-channel or N x 1 two-channel array of pixels (u, v), CV_32F or CV_64F.
    @param bearings output N x 3 CV_64F unit bearings; meaningful only where valid is 1.
    @param valid output N x 1 CV_8U: 1 where the pixel has a ray, else 0.
    Throws StsBadArg naming `pixels` for any other shape or depth. */
    CV_WRAP_AS(unproject) void unprojectPoints(InputArray pixels, OutputArray bearings, OutputArray valid) const;

    /** @brief Image size the model is calibrated for. */
    CV_WRAP virtual Size imageSize() const = 0;

    /** @brief Short model name, e.g. "polynomial". */
    CV_WRAP virtual std::string name() const = 0;

    /** @brief Deep copy. */
    virtual Ptr<CameraModel> clone() const = 0;

    /** @brief Whether a pixel is inside the image and has a ray (default: inside the image and unprojects). */
    virtual bool isValidPixel(const Point2d& pixel) const;

    /** @brief 8-bit mask (255 = valid) of the pixels with a ray, computed with isValidPixel(). */
    CV_WRAP Mat validMask() const;
};

/** @brief Angle in radians between the rays of two pixels (e.g. for the angular resolution of thesis
2.2.3, "Maximum angular resolution"). Throws StsBadArg if either pixel has no ray. */
CV_EXPORTS double angleBetweenPixels(const CameraModel& camera, const Point2d& a, const Point2d& b);

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
