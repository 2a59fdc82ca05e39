// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_HPP
#define OPENCV_OMNIEVAL_HPP

/**
@defgroup omnieval Trajectory files and trajectory evaluation

The trajectory type (cv::omnieval::StampedPose, cv::omnieval::Trajectory) with rpg_trajectory_evaluation
files, Umeyama alignment (SE3 / SIM3 / position only), absolute trajectory error, relative errors over
fractions of the path, scale error, the thesis "final displacement", plots like thesis Fig. 2.17-2.19, and chi-square tools for filter
consistency (NEES / NIS: cv::omnieval::chiSquareQuantile, cv::omnieval::ChiSquareMean).

Dependencies: core, imgproc only: a user who only evaluates a trajectory links this library alone. It does
not depend on the camera, data, simulator or estimator modules.
*/

#include "opencv2/omnieval/trajectory.hpp"
#include "opencv2/omnieval/trajectory_eval.hpp"
#include "opencv2/omnieval/trajectory_array.hpp"
#include "opencv2/omnieval/segment_eval.hpp"
#include "opencv2/omnieval/rotation.hpp"
#include "opencv2/omnieval/consistency.hpp"

#endif
