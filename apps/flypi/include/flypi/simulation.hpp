// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_SIMULATION_HPP
#define FLYPI_SIMULATION_HPP

#include "flypi/config.hpp"
#include "flypi/pipeline.hpp"
#include "robovision/apps/mission.hpp"
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rv {
namespace apps {

/** @brief Options of one closed-loop run. */
struct SimRunOptions {
    uint64 seed = 0;         //!< scene texture, sensor noise, IMU noise and gusts
    double budgetMs = 0;     //!< > 0: real-time mode (see runClosedLoop); 0: ideal (no latency, no drops)
    double cpuSlowdown = 1;  //!< real-time mode: measured processing times are multiplied by this (a slower CPU)
    double maxSeconds = 0;   //!< > 0: stop after this much simulated time (smoke tests); 0: the whole mission
};

/** @brief One camera frame of a run (for the CSV files). */
struct SimFrameRecord {
    long frame = 0;                           //!< frame number (0 = first)
    double t = 0;                             //!< simulated time (s)
    bool processed = false;                   //!< false: dropped (real-time mode) or before the estimator started
    FlyPiFrameResult estimate;                //!< the pipeline's result (processed frames)
    cv::omnieval::StampedPose truth;          //!< true body pose
    cv::omnieval::StampedPose estimateWorld;  //!< estimated body pose in the mission's world frame
    cv::Vec3d commanded;                      //!< commanded (reference) position
    double controllerMs = 0;                  //!< controller wall time
    double controllerCpuMs = 0;               //!< controller thread CPU time
    std::string phase;                        //!< settle, flight, landed
};

/** @brief What a run measured. Errors in metres. */
struct SimReport {
    bool completed = false;                   //!< the mission ran to its end (landed) without leaving the bounds
    std::string failure;                      //!< why not ("" if completed)
    double flightSeconds = 0;                 //!< take-off to the end of the commanded path
    double trackingRms = 0, trackingMax = 0;  //!< true position vs the commanded path, over the flight
    double estimateRms = 0, estimateMax = 0;  //!< estimated vs true position, frames with an estimate in flight
    double landingError = 0;                  //!< final true position vs the last waypoint
    std::vector<double> waypointMiss;         //!< per waypoint: closest true distance during its hover window (or pass)
    std::vector<bool> reached;                //!< waypointMiss <= its tolerance
    long frames = 0, processed = 0, dropped = 0;     //!< camera frames in flight; processed; dropped (real-time mode)
    double estimatorMsMean = 0, estimatorMsP99 = 0;  //!< FlyPiTiming::totalMs over processed frames
    double controllerMsMean = 0;                     //!< controller update
    double perFrameMsMean = 0, perFrameMsP99 = 0;    //!< estimator + controller, wall clock
    double perFrameCpuMsMean = 0, perFrameCpuMsP99 = 0;  //!< estimator + controller, thread CPU time (one core)
    double imuFilterLatencyMs = 0;                       //!< the EPF's added latency
    int voInitFrame = -1;                                //!< first frame the VO tracked (-1: never)
    double readyTime = -1;   //!< simulated time the estimator was ready for the mission (see sim.readyScaleSigma)
    double heldSeconds = 0;  //!< how long the mission held at its first hover for the estimator
    cv::omnivio::RevisitStats revisit;                    //!< the revisit anchors at the end of the run (vo.revisit)
    cv::omnieval::Trajectory truth, estimate, commanded;  //!< body positions per frame (world)
    std::vector<std::string> warnings;                    //!< e.g. IMU fusion abandoned
};

/** @brief Flies a mission in closed loop in the office scene (thesis Fig. 2.7, 2.21): QuadrotorModel is flown by
FlyPiController, which sees only FlyPiPipeline's estimate; each step the true state is rendered (OmniRenderer,
exact mirror) and sampled by the IMU (ImuSynthesizer).

Sequence: the drone rests on the floor below the first waypoint, motors idle, for sim.settleSeconds (the EKF's
static start); the commanded path (MissionPath) starts once the estimator gives a valid pose; until the VO has
initialised (it needs parallax, so the take-off leg moves the drone) the controller flies on the EKF's IMU-only
prediction. After the last waypoint the motors stop when the estimate is within 3 cm of the floor or 1.5 s after
the path's end. Real-time mode (budgetMs > 0): each frame occupies the estimator for its measured processing time
(thread CPU time, times cpuSlowdown); its command takes effect only then; a frame that would have to wait more than budgetMs for
the estimator is dropped, as on the robot. The controller runs once per processed frame.
@code
    ClosedLoopSimulation sim(config, mission, options);
    const SimReport report = sim.run();
    sim.pipeline().cloud().writePly("cloud.ply");
@endcode */
class ClosedLoopSimulation {
public:
    /** @brief Throws StsBadArg for bad options or a mission whose first waypoint is outside the bounds. */
    ClosedLoopSimulation(const FlyPiConfig& config, const Mission& mission, const SimRunOptions& options);
    ~ClosedLoopSimulation();
    /** @brief Runs the mission once; onFrame (may be empty) is called for every camera frame. */
    SimReport run(const std::function<void(const SimFrameRecord&)>& onFrame = {});
    /** @brief The estimator (its cloud after run()). */
    const FlyPiPipeline& pipeline() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apps
}  // namespace rv

#endif
