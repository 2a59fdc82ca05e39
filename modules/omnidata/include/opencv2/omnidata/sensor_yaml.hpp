// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_SENSOR_YAML_HPP
#define OPENCV_OMNIDATA_SENSOR_YAML_HPP

#include "opencv2/omnidata/imu.hpp"

namespace cv {
namespace omnidata {

//! @addtogroup omnidata
//! @{

/** @brief One sensor of a EuRoC / Kalibr `<sensor>/sensor.yaml`: its pose in the body frame and its rate; for an
IMU also the noise model.

The EuRoC layout (imu0/sensor.yaml, cam0/sensor.yaml): `sensor_type`, `T_BS` (4 x 4 sensor-to-body transform as
`cols`, `rows`, `data` in row-major order), `rate_hz`, and for IMUs `gyroscope_noise_density`,
`gyroscope_random_walk`, `accelerometer_noise_density`, `accelerometer_random_walk` (the four densities of ImuNoise).
In the IMU-centred rigs of omni_sim the IMU is the body (T_BS = identity) and cam0's T_BS is the camera-to-IMU
transform the EKF needs (ImuEkfOptions::R_BC, t_BC). */
struct CV_EXPORTS SensorYaml {
    std::string sensorType;         //!< "imu" or "camera"
    Matx33d R_BS = Matx33d::eye();  //!< sensor-to-body rotation
    Vec3d t_BS;                     //!< sensor position in the body frame (m)
    double rateHz = 0;              //!< sample or frame rate (Hz, > 0)
    ImuNoise noise;                 //!< IMU only: the four densities (initial biases stay zero)
    Size resolution;                //!< camera only: image size (0 x 0 if not given)
};

/** @brief Reads a sensor.yaml (with or without the `%YAML:1.0` line OpenCV itself writes). Throws StsBadArg for a
missing file and StsParseError naming the file and key for a missing or bad entry: T_BS not 4 x 4 with 16 numbers,
a bottom row other than 0 0 0 1, a rotation part that is not a rotation, rate_hz <= 0, and for sensor_type imu a
missing, negative or non-finite density. */
CV_EXPORTS SensorYaml readSensorYaml(const std::string& path);

/** @brief Writes the same layout (the IMU densities only when sensorType is "imu", the resolution only when set). */
CV_EXPORTS void writeSensorYaml(const std::string& path, const SensorYaml& sensor);

//! @}

}  // namespace omnidata
}  // namespace cv

#endif
