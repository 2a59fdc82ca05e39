// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_HPP
#define OPENCV_OMNIVIO_HPP

/**
@defgroup omnivio Omnidirectional visual-inertial odometry

The visual odometry of thesis 2.2.3 (Fig. 2.7) on the raw omni image, fused with an IMU:
cv::omnivio::FeatureTracker (FAST, pyramidal Lucas-Kanade, affine refinement), two-view geometry on bearings,
cv::omnivio::WindowEstimator (the N + 6 problem, inverse and forward formulations, Ceres),
cv::omnivio::ImuEkf (IMU fusion with metric scale), the camera-IMU time offset, and the facade
cv::omnivio::OmniVisualOdometry with its bounded point cloud.

Dependencies: cv::omnicam (camera models), cv::omnidata (IMU samples and noise model), cv::omnieval (the pose
and trajectory types), video, features2d, calib3d; Eigen, Ceres and OpenGV privately. It does not depend on
the simulator cv::omnisim.
*/

#include "opencv2/omnivio/feature_tracker.hpp"
#include "opencv2/omnivio/two_view_geometry.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"
#include "opencv2/omnivio/ekf_consistency.hpp"
#include "opencv2/omnivio/visual_inertial_initializer.hpp"
#include "opencv2/omnivio/time_offset.hpp"
#include "opencv2/omnivio/point_cloud.hpp"
#include "opencv2/omnivio/revisit_options.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "opencv2/omnivio/sequence_odometry.hpp"
#include "opencv2/omnivio/wheel_odometry.hpp"
#include "opencv2/omnivio/wheel_calibration.hpp"

#endif
