// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_HPP
#define OPENCV_OMNIDATA_HPP

/**
@defgroup omnidata Sensor data and the omni data set layouts

What a user reading recorded (or rendered) data needs, without the simulator or the estimator: IMU samples
and the IMU noise model (cv::omnidata::ImuSample, cv::omnidata::ImuNoise), the EuRoC `imu0/data.csv`, the wheel
encoder `wheels0/data.csv` (cv::omnidata::WheelSample) and
`<sensor>/sensor.yaml` files, and the Multi-FoV sequence layout (cv::omnidata::OmniSequence reads it,
cv::omnidata::SequenceWriter writes it).

Dependencies: cv::omnicam (the sequence's camera), cv::omnieval (its ground-truth trajectory), imgcodecs.
*/

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnidata/wheels.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"
#include "opencv2/omnidata/multifov_intrinsics.hpp"
#include "opencv2/omnidata/sequence.hpp"

#endif
