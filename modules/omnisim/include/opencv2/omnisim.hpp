// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_HPP
#define OPENCV_OMNISIM_HPP

/**
@defgroup omnisim Synthetic omnidirectional sequences: flights, scenes, renderer, IMU synthesis

The simulator behind `omni_sim`: smooth quadrotor flights for three synthetic scenes
(cv::omnisim::Flight), the textured scenes (cv::omnisim::SyntheticScene), a CPU ray caster rendering them
through the exact hyperbolic mirror (cv::omnisim::OmniRenderer), IMU synthesis with the Kalibr noise model
(cv::omnisim::synthesizeImu, per sample cv::omnisim::ImuSynthesizer), quadrotor dynamics for closed-loop
flights (cv::omnisim::QuadrotorModel) and an OCamCalib-style calibration from rendered checkerboard views
(cv::omnisim::calibrateFromRenderedTarget). For ground robots: a planar differential-drive vehicle
(cv::omnisim::GroundVehicle) driven along a route by a pure-pursuit controller (cv::omnisim::RouteFollower,
cv::omnisim::driveRoute) and its wheel encoders (cv::omnisim::WheelEncoder).

Dependencies: cv::omnicam, cv::omnieval, cv::omnidata, calib3d. The estimator (cv::omnivio) does not depend
on this module; only its tests and tools use it.
*/

#include "opencv2/omnisim/flight.hpp"
#include "opencv2/omnisim/ground_vehicle.hpp"
#include "opencv2/omnisim/route_follower.hpp"
#include "opencv2/omnisim/wheel_encoder.hpp"
#include "opencv2/omnisim/synthetic_scene.hpp"
#include "opencv2/omnisim/renderer.hpp"
#include "opencv2/omnisim/auto_exposure.hpp"
#include "opencv2/omnisim/imu_synthesis.hpp"
#include "opencv2/omnisim/imu_synthesizer.hpp"
#include "opencv2/omnisim/quadrotor.hpp"
#include "opencv2/omnisim/calibration_target.hpp"
#include "opencv2/omnisim/sequence_degradation.hpp"

#endif
