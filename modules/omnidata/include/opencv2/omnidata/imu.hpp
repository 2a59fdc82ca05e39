// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_IMU_HPP
#define OPENCV_OMNIDATA_IMU_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnidata {

//! @addtogroup omnidata
//! @{

/** @brief Continuous-time IMU noise model (Kalibr / EuRoC conventions).

White noise densities sigma_g [rad/s/sqrt(Hz)], sigma_a [m/s^2/sqrt(Hz)] and bias random walks
sigma_bg [rad/s^2/sqrt(Hz)], sigma_ba [m/s^3/sqrt(Hz)]. At rate f a sample gets noise sigma sqrt(f) and the
bias moves by sigma_b / sqrt(f) per sample. */
struct CV_EXPORTS ImuNoise {
    double gyroNoise = 0;     //!< sigma_g
    double gyroBiasWalk = 0;  //!< sigma_bg
    double accNoise = 0;      //!< sigma_a
    double accBiasWalk = 0;   //!< sigma_ba
    Vec3d gyroBias0;          //!< initial gyro bias (rad/s)
    Vec3d accBias0;           //!< initial accelerometer bias (m/s^2)

    /** @brief Presets: "ideal" (no noise, no bias), "good" (the ADIS16448 values of the EuRoC data set:
    1.6968e-4, 1.9393e-5, 2.0e-3, 3.0e-3, zero initial bias), "cheap" (a consumer MEMS unit such as an
    MPU-6050 with the usual tenfold inflation of the datasheet densities: 8.7e-4, 1e-4, 3.9e-2, 1e-3, and
    initial biases of 0.01 rad/s and 0.1 m/s^2 per axis). Throws StsBadArg for other names. */
    static ImuNoise preset(const std::string& name);
};

/** @brief One IMU sample in the body frame. */
struct CV_EXPORTS ImuSample {
    double t = 0;  //!< timestamp (s), in the IMU clock
    Vec3d gyro;    //!< angular rate (rad/s)
    Vec3d acc;     //!< specific force (m/s^2): R^T (a - g), g = (0, 0, -9.81)
};

/** @brief Writes the EuRoC imu0/data.csv layout: "#timestamp [ns],w_RS_S_x [rad s^-1],...,a_RS_S_z [m s^-2]". */
CV_EXPORTS void writeImuCsv(const std::string& path, const std::vector<ImuSample>& samples);

/** @brief Reads the same layout (7 comma-separated columns, timestamps in ns, strictly increasing); throws
with file, line and entry on errors. */
CV_EXPORTS std::vector<ImuSample> readImuCsv(const std::string& path);

//! @}

}  // namespace omnidata
}  // namespace cv

#endif
