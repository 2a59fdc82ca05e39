// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_POLYNOMIAL_CAMERA_HPP
#define OPENCV_OMNICAM_POLYNOMIAL_CAMERA_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include <vector>

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Scaramuzza's polynomial omnidirectional model (thesis Eq. 2.11, OCamCalib).

A pixel is centred and un-skewed, (v', u') = A^-1 (v - cy, u - cx) with A = [c d; e 1] (OCamCalib's affine
part, acting on row/column), and lifted to the ray lambda (u', v', a0 + a1 p + ... + an p^n), p = |(u', v')|.
Projection uses the inverse polynomial p = b0 + b1 t + ... of the elevation t = atan2(z, |(x, y)|), as in
OCamCalib's world2cam.

Camera frame: x along image columns, y along rows, z = x cross y. For a catadioptric camera under its
mirror (a0 < 0), z is the real camera's optical axis pointing up to the mirror: the image centre sees the
camera (z < 0) and the rim sees the horizon and above, more than 90 degrees off the axis.
*/
class CV_EXPORTS_W PolynomialCamera : public CameraModel {
public:
    /** @brief Builds the model.
    @param pol forward polynomial a0..an (OCamCalib "ss"), at least 2 coefficients, a0 != 0.
    @param invpol inverse polynomial b0..bm; may be empty, then call fitInversePolynomial().
    @param center principal point (u, v) = (column, row) in pixels.
    @param affine OCamCalib affine parameters (c, d, e); (1, 0, 0) is none; needs c - d e != 0.
    @param size image size.
    @param validRadius valid image annulus [min, max] radius in pixels around the centre (mirror rim and
           central self-reflection); max <= 0 means the largest circle inside the image. */
    PolynomialCamera(const std::vector<double>& pol, const std::vector<double>& invpol, Point2d center, Vec3d affine,
                     Size size, Vec2d validRadius = Vec2d(0, 0));

    bool project(const Vec3d& point, Point2d& pixel, Matx23d* jacobian = nullptr) const override;
    bool unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* jacobian = nullptr) const override;
    Size imageSize() const override { return size_; }
    std::string name() const override { return "polynomial"; }
    Ptr<CameraModel> clone() const override;
    bool isValidPixel(const Point2d& pixel) const override;

    /** @brief Fits the inverse polynomial of the given degree by least squares over the valid radii and
    returns the largest reprojection error (pixels) of unproject() followed by project() on the fitted
    radii. Throws StsBadArg for degree < 1 or > 20. */
    double fitInversePolynomial(int degree);

    /** @brief Fits inverse polynomials of increasing degree (from 1 up to 20) until the largest error is
    below maxErrorPx, like OCamCalib's findinvpoly; returns the error reached. */
    double fitInversePolynomialAuto(double maxErrorPx = 0.04);

    /** @brief Fits the model to another camera model (e.g. the exact mirror) by least squares on Eq. 2.11:
    for pixels on 16 rays from center, f(p) = p b_z / |(b_x, b_y)| of the other model's bearing b; a1 = 0 as
    in OCamCalib; then the inverse polynomial to 0.04 px. This is the fit to a known geometry, not a
    calibration from images. Throws StsBadArg for degree < 2 or > 12, or if a sampled pixel has no ray. */
    static PolynomialCamera fitToModel(const CameraModel& model, Point2d center, Vec2d validRadius, int degree = 4);

    /** @brief Reads an OCamCalib calib_results.txt (centre stored as row, column; image size as height,
    width). (The Multi-FoV data set's info/intrinsics.txt has a layout of its own, read by
    cv::omnidata::readMultiFovIntrinsics.) Throws with the
    file, line and entry on a malformed file. */
    static PolynomialCamera readOCamCalib(const std::string& path);

    /** @brief readOCamCalib() returning a shared model: the form Python calls as
    `PolynomialCamera.readOCamCalib(path)` (`cv2.omnicam.PolynomialCamera_readOCamCalib` in OpenCV's bindings). */
    CV_WRAP_AS(readOCamCalib) static Ptr<PolynomialCamera> loadOCamCalib(const std::string& path);

    /** @brief Writes an OCamCalib calib_results.txt that readOCamCalib() and OCamCalib read. */
    void writeOCamCalib(const std::string& path) const;

    const std::vector<double>& polynomial() const { return pol_; }            //!< a0..an
    const std::vector<double>& inversePolynomial() const { return invpol_; }  //!< b0..bm
    Point2d center() const { return center_; }                                //!< (u, v) in pixels
    Vec3d affine() const { return affine_; }                                  //!< (c, d, e)
    Vec2d validRadius() const { return validRadius_; }                        //!< [min, max] in pixels

private:
    std::vector<double> pol_, invpol_;
    Point2d center_;
    Vec3d affine_;
    Size size_;
    Vec2d validRadius_;
    void toCentred(const Point2d& pixel, double& up, double& vp) const;
};

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
