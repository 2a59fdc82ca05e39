// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_CONFIG_HPP
#define ROBOVISION_WHEELPI_CONFIG_HPP

#include "wheelpi/pipeline.hpp"
#include "opencv2/omnisim/route_follower.hpp"
#include "opencv2/omnisim/wheel_encoder.hpp"
#include <string>

namespace rv {
namespace apps {

/** @brief The closed-loop simulation of wheelpi --simulate (what the simulator renders and how the robot is driven). */
struct WheelPiSimulation {
    std::string scene = "urban_canyon";          //!< urban_canyon or indoor (omnisim scenes with a ground)
    int seed = 0;                                //!< scene textures, sensor noise
    std::string imuPreset = "good";              //!< IMU noise of the simulated IMU (ideal, good, cheap)
    int imageSize = 320;                         //!< omni image side (pixels)
    int supersample = 1;                         //!< renderer samples per pixel and axis
    double cameraRate = 15;                      //!< frames per second
    double controlRate = 50;                     //!< controller updates per second
    double maxDuration = 600;                    //!< simulated seconds before the mission counts as failed
    cv::omnisim::GroundVehicleOptions vehicle;   //!< the robot's dynamics and skid
    cv::omnisim::WheelEncoderOptions encoder;    //!< encoder rate, resolution, slip, noise
    cv::omnisim::RouteFollowerOptions follower;  //!< pure pursuit (cruiseSpeed from the mission's speed if given)
};

/** @brief Everything a WheelPi config file sets. */
struct WheelPiConfig {
    WheelPiOptions estimator;       //!< sensors, VO, wheel fusion
    std::string imuNoise = "good";  //!< EKF IMU noise preset (a sequence's imu0/sensor.yaml takes precedence)
    WheelPiSimulation simulation;   //!< --simulate only
};

/** @brief Reads a WheelPi YAML config (every key optional; data/apps/wheelpi/wheelpi.yaml lists them all):
@code
    sensors: all
    imu_noise: good
    max_wheel_gap_s: 0.2
    wheels: { track_width: 0.30, forward_sigma: 0.02, forward_slip_sigma: 0.05, lateral_sigma: 0.05,
              vertical_sigma: 0.02, planar: true, height_sigma: 0.02 }
    standstill: { enabled: true, wheel_speed: 0.001, window_s: 0.5, max_gyro_scatter: 0.05, zero_rate: true,
                  velocity_sigma: 0 }
    vo: { method: inverse, max_features: 160, window: 10, imu_init_s: 0.9, initial_gyro_bias_sigma: 0.001,
          gyro_bias_from_rest: true, vision_covariance_scale: 10, vision_rotation_drift: 0.003, vision_drift_rate: 0.01 }
    simulation: { scene: urban_canyon, seed: 0, imu_preset: good, image_size: 320, supersample: 1,
                  camera_rate_hz: 15, control_rate_hz: 50, max_duration_s: 600, slip: 0.0, lateral_slip: 0.0,
                  cruise_speed: 1.5, lookahead: 1.0, wheel_rate_hz: 50, ticks_per_revolution: 1024,
                  wheel_radius: 0.05, wheel_speed_noise: 0.005 }
@endcode
vo.initial_gyro_bias_sigma is used only with gyro_bias_from_rest: false (WheelPiOptions::gyroBiasFromRest); a file
that gives the sigma but not gyro_bias_from_rest means that sigma (gyro_bias_from_rest then defaults to false).
Throws StsBadArg naming file, key and value for a bad value (ConfigReader), then validates the options. */
WheelPiConfig loadWheelPiConfig(const std::string& file);

}  // namespace apps
}  // namespace rv

#endif
