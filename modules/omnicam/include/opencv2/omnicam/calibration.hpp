// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_CALIBRATION_HPP
#define OPENCV_OMNICAM_CALIBRATION_HPP

#include "opencv2/omnicam/polynomial_camera.hpp"
#include <vector>

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Result of calibratePolynomialCamera(). */
struct CV_EXPORTS PolynomialCalibration {
    Ptr<PolynomialCamera> camera;   //!< calibrated model (inverse polynomial fitted to 0.04 px)
    std::vector<Matx33d> R;         //!< target-to-camera rotation of every view
    std::vector<Vec3d> t;           //!< target-to-camera translation of every view
    double rmsPx = 0;               //!< RMS reprojection error over all corners (pixels)
    double maxPx = 0;               //!< largest reprojection error (pixels)
    int views = 0;                  //!< views used
    std::vector<double> viewRmsPx;  //!< RMS reprojection error of every view (pixels)
};

/** @brief Calibrates Scaramuzza's polynomial model (thesis Eq. 2.11) from views of a planar target, the way
OCamCalib does (Scaramuzza et al., IROS 2006): a linear estimate of the extrinsics up to t3 per view, a
linear estimate of a0, a2..an and t3, then Levenberg-Marquardt over polynomial, centre and poses on the
angles between measured and predicted rays.

@param objectPoints per view, target corners (metres) with z = 0.
@param imagePoints per view, detected corners (pixels), same order. Corner orderings that mirror the
       target (as corner detectors may return) are recognised per view and corrected.
@param imageSize image size.
@param centerGuess initial principal point (e.g. the image centre), refined.
@param degree polynomial degree (2..8; OCamCalib uses 4).
@param validRadius valid annulus of the resulting model, see PolynomialCamera.
@param fixCenter keep centerGuess (e.g. a mirror known to be centred) instead of refining it.
For a view whose corner ordering was mirrored, R and t refer to the target with y negated.
Throws StsBadArg for fewer than 2 views, views with fewer than 6 points, size mismatches or non-planar
object points. */
CV_EXPORTS PolynomialCalibration calibratePolynomialCamera(const std::vector<std::vector<Point3f>>& objectPoints,
                                                           const std::vector<std::vector<Point2f>>& imagePoints,
                                                           Size imageSize, Point2d centerGuess, int degree = 4,
                                                           Vec2d validRadius = Vec2d(0, 0), bool fixCenter = false);

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
