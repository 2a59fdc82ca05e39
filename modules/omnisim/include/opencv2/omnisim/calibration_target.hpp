// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_CALIBRATION_TARGET_HPP
#define OPENCV_OMNISIM_CALIBRATION_TARGET_HPP

#include "opencv2/omnicam/calibration.hpp"
#include "opencv2/omnicam/hyperbolic_camera.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Options of calibrateFromRenderedTarget(). */
struct CV_EXPORTS TargetCalibrationOptions {
    int views = 16;             //!< rendered views (camera turned around and tilted in front of the board)
    double squareSize = 0.06;   //!< checkerboard square (metres)
    Size corners = Size(6, 4);  //!< inner corners (a white ring of squares surrounds the board)
    int degree = 4;             //!< polynomial degree
    int minViews = 6;           //!< fewer detected views is an error
    int refinements = 2;        //!< rounds of corner refinement in locally rectified views, then recalibration
};

/** @brief Calibrates the polynomial model the way a real OCamCalib calibration would, on images: a
checkerboard 0.5 m from the viewpoint, below the horizon, is rendered through the exact mirror from several
camera orientations (OmniRenderer, default image formation), corners are detected in the images
(findChessboardCornersSB, then cornerSubPix) and omnicam::calibratePolynomialCamera() runs from the image centre.
Then, refinements times, every corner is refined with cornerSubPix in a small perspective view rectified
around its ray with the current model (where the board's lines are straight again) and the model is
recalibrated. Views whose RMS exceeds max(0.5 px, 3 x the median) are dropped once (false detections).
Throws StsBadArg for bad options and StsError if fewer than minViews boards are detected. */
CV_EXPORTS omnicam::PolynomialCalibration calibrateFromRenderedTarget(
    const omnicam::HyperbolicCamera& mirror, const TargetCalibrationOptions& options = TargetCalibrationOptions());

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
