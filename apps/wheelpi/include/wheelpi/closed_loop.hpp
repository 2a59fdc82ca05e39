// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_CLOSED_LOOP_HPP
#define ROBOVISION_WHEELPI_CLOSED_LOOP_HPP

#include "wheelpi/simulator.hpp"
#include <vector>

namespace rv {
namespace apps {

/** @brief Outcome of a closed-loop WheelPi run. */
struct ClosedLoopResult {
    bool finished = false;          //!< the route follower reached the last waypoint within maxDuration
    double duration = 0;            //!< simulated seconds
    double pathLength = 0;          //!< true path length (m)
    double crossTrackRms = 0;       //!< true body position against the commanded route, RMS over frames (m)
    double crossTrackMax = 0;       //!< ... maximum (m)
    double goalError = 0;           //!< true final position against the last waypoint (m)
    double estimateFinalError = 0;  //!< estimated against true final body position (m)
    double renderSeconds = 0;       //!< wall time of the renderer
    int wheelUpdates = 0;           //!< wheel samples fused into the EKF (WheelPiPipeline::wheelUpdates)
    int wheelRejected = 0;          //!< ... of which the chi-square gate rejected
    int standstillUpdates = 0;      //!< still windows fused (WheelPiPipeline::standstillUpdates)
    int stops = 0;                  //!< stops the robot made on the way (holds, StopAndGoFollower)
    bool calibrated = false;        //!< the estimator ended with an online wheel calibration ...
    cv::omnivio::WheelCalibration wheelCalibration;  //!< ... this one (WheelPiPipeline::wheelCalibration)
    cv::omnieval::Trajectory estimate;    //!< estimated camera poses of the frames (world frame), valid ones only
    cv::omnieval::Trajectory truth;       //!< true camera poses of all frames
    std::vector<WheelPiEstimate> frames;  //!< per-frame estimates (world frame)
};

/** @brief Drives the simulated robot along waypoints (x, y in the world; it starts at rest on the first one,
facing the second) with a pure-pursuit controller that sees only the ESTIMATED pose: the odometry frame of
the pipeline is mapped into the world by the known start pose. The robot stands still for one second first
(the IMU initialises at rest), commands go out at simulation.controlRate, camera, IMU and encoders are
rendered from the true state each step. Throws StsBadArg for a config the pipeline or simulator rejects
(e.g. sensors vo: the controller needs metric poses). holds, if not empty (one per waypoint, seconds): the robot
stops at every waypoint with a hold > 0 for that long (StopAndGoFollower; a mission's hover times). */
ClosedLoopResult runClosedLoop(const WheelPiConfig& config, const std::vector<cv::Vec2d>& waypoints,
                               const std::vector<double>& holds = {});

/** @brief The same drive with several estimators fed the same sensor data (one result each, same truth): steering
is the index of the estimator whose pose the controller uses, or -1 to steer on the TRUE pose (open loop: what
bench/wheelpi_bench compares the sensor combinations on). encoderScales, if not empty (one per estimator): the
rim speeds estimator k is given are the encoders' times (left, right) scale, e.g. (1.05, 1.05) for a 5 %
longitudinal slip or (1.03, 1) for a left radius configured 3 % too large, so several wheel faults share one
rendered drive. Throws StsBadArg for an empty list, a bad index, a steering estimator with sensors vo, or an
encoderScales of another length or with a non-positive scale, and holds (as for runClosedLoop) of another
length than the waypoints. */
std::vector<ClosedLoopResult> runSimulatedDrive(const WheelPiSimulation& simulation,
                                                const std::vector<WheelPiOptions>& estimators,
                                                const std::vector<cv::Vec2d>& waypoints, int steering,
                                                const std::vector<cv::Vec2d>& encoderScales = {},
                                                const std::vector<double>& holds = {});

/** @brief Maps a pose of the odometry frame (the body at the start) into the world: start (x, y) and yaw, and the
body height of the start. */
cv::omnieval::StampedPose odometryToWorld(const cv::omnieval::StampedPose& pose, const cv::Vec2d& start, double yaw,
                                          double height);

}  // namespace apps
}  // namespace rv

#endif
