// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_HPP
#define OPENCV_OMNICAM_HPP

/**
@defgroup omnicam Omnidirectional camera models and their calibration

Camera models of a catadioptric (or any central) camera behind one interface, cv::omnicam::CameraModel:
Scaramuzza's polynomial model (thesis Eq. 2.11, OCamCalib `calib_results.txt`), the exact hyperbolic mirror
(thesis Eq. 2.12-2.13), Mei's unified model (conversion to and from cv::omnidir) and a pinhole model. All
project, unproject to unit bearings (also for rays more than 90 degrees off the optical axis) and give
analytic Jacobians. cv::omnicam::calibratePolynomialCamera() fits the polynomial model to planar target
views the way OCamCalib does.

Dependencies: core, imgproc, calib3d. The bottom layer of the omni modules (with cv::omnieval).
*/

#include "opencv2/omnicam/camera_model.hpp"
#include "opencv2/omnicam/pinhole_camera.hpp"
#include "opencv2/omnicam/polynomial_camera.hpp"
#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnicam/unified_camera.hpp"
#include "opencv2/omnicam/calibration.hpp"

#endif
