// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_CONFIG_HPP
#define FLYPI_CONFIG_HPP

#include "flypi/controller.hpp"
#include "flypi/imu_prefilter.hpp"
#include "opencv2/omnisim/quadrotor.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "robovision/apps/mission.hpp"
#include <string>

namespace rv {
namespace apps {

/** @brief Closed-loop simulation settings of FlyPi (used by `flypi --simulate` and the bench only). */
struct FlyPiSimConfig {
    int imageSize = 480;             //!< rendered omni image (pixels, square)
    int supersample = 2;             //!< renderer samples per pixel and axis (1 aliases: the VO+EKF then diverges)
    double cameraRate = 30;          //!< Hz
    double imuRate = 200;            //!< Hz
    std::string imuPreset = "good";  //!< noise of the simulated IMU: ideal, good, cheap
    double settleSeconds = 2.0;      //!< on the floor, motors idle, before the take-off (the EKF's static start)
    double visionHeight = 0.3;       //!< m: the camera is used once the estimate is this far above the floor
    double speed = 0.5;              //!< cruise speed (m/s) when the mission gives none
    double timeoutSeconds = 30;      //!< extra time after the mission's end before the run is called failed
    /** The mission holds at its first hover waypoint after the take-off until the estimator is ready: the VO
    tracks, the EKF fuses it and knows its visual scale to this relative sigma (0: no hold). */
    double readyScaleSigma = 0.02;
    double readyTimeoutSeconds = 10;    //!< longest hold for the estimator (then the mission goes on, with a warning)
    cv::omnisim::QuadrotorParams quad;  //!< the simulated airframe
    WorldBounds bounds;                 //!< where waypoints may lie (the office room)
};

/** @brief Everything FlyPi reads from its YAML file (see data/apps/flypi/flypi.yaml for every key). */
struct FlyPiConfig {
    std::string calibrationFile;      //!< OCamCalib calib_results.txt ("" = the sequence's, or the simulator's camera)
    cv::omnivio::OmniVoOptions vo;    //!< VO and EKF (useImu, noise densities in vo.ekf.noise, camera-to-body rig)
    ImuPrefilterOptions epf;          //!< the causal EPF on the IMU
    FlyPiControllerGains controller;  //!< PID gains and limits
    FlyPiSimConfig sim;               //!< closed-loop simulation
};

/** @brief The defaults: omni_sim's camera rig (Flight::cameraToBody), the 'good' IMU densities, IMU fusion on. */
FlyPiConfig defaultFlyPiConfig();

/** @brief Reads a FlyPi YAML file over the defaults. Every section and key is optional, but a present key must
be valid: errors are cv::Exception (StsBadArg) naming file and key (rv::apps::ConfigReader), and the VO options
are validated (OmniVoOptions::validate) with the file named in the message. */
FlyPiConfig loadFlyPiConfig(const std::string& file);

}  // namespace apps
}  // namespace rv

#endif
