// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_HPP
#define OPENCV_OMNIVO_HPP

/**
@defgroup omnivo Omnidirectional cameras, synthetic omni sequences, trajectory evaluation and visual odometry

The building blocks of the omnidirectional visual odometry of thesis 2.2.3:

- camera models behind one interface (cv::omnivo::CameraModel): Scaramuzza's polynomial model
  (thesis Eq. 2.11, OCamCalib files), the exact hyperbolic mirror (thesis Eq. 2.12-2.13), Mei's unified
  model (conversion to and from cv::omnidir) and a pinhole model; all project, unproject to unit bearings
  (also for rays more than 90 degrees off the optical axis) and give analytic Jacobians;
- OCamCalib-style calibration of the polynomial model from planar target views (also rendered ones);
- smooth quadrotor flights for three synthetic scenes with IMU synthesis, a CPU ray caster rendering them
  through the exact mirror, and the Multi-FoV sequence layout (writer and reader);
- trajectory evaluation: rpg-style files, Umeyama alignment, ATE, relative errors, scale error, the
  thesis "final displacement", and plots like thesis Fig. 2.17-2.19;
- the visual odometry itself (thesis 2.2.3, Fig. 2.7): cv::omnivo::FeatureTracker (FAST, pyramidal
  Lucas-Kanade, affine refinement), two-view geometry on bearings, cv::omnivo::WindowEstimator (the N + 6
  problem, inverse and forward formulations, Ceres), cv::omnivo::ImuEkf (IMU fusion with metric scale), and
  the facade cv::omnivo::OmniVisualOdometry with its bounded point cloud.
*/

#include "opencv2/omnivo/camera_model.hpp"
#include "opencv2/omnivo/pinhole_camera.hpp"
#include "opencv2/omnivo/polynomial_camera.hpp"
#include "opencv2/omnivo/hyperbolic_camera.hpp"
#include "opencv2/omnivo/unified_camera.hpp"
#include "opencv2/omnivo/calibration.hpp"
#include "opencv2/omnivo/trajectory.hpp"
#include "opencv2/omnivo/trajectory_eval.hpp"
#include "opencv2/omnivo/flight.hpp"
#include "opencv2/omnivo/imu.hpp"
#include "opencv2/omnivo/sensor_yaml.hpp"
#include "opencv2/omnivo/sequence.hpp"
#include "opencv2/omnivo/synthetic_scene.hpp"
#include "opencv2/omnivo/renderer.hpp"
#include "opencv2/omnivo/feature_tracker.hpp"
#include "opencv2/omnivo/two_view_geometry.hpp"
#include "opencv2/omnivo/window_estimator.hpp"
#include "opencv2/omnivo/imu_ekf.hpp"
#include "opencv2/omnivo/time_offset.hpp"
#include "opencv2/omnivo/point_cloud.hpp"
#include "opencv2/omnivo/visual_odometry.hpp"

#endif
