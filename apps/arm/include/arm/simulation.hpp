// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The simulated closed loop: ArmWorld renders RGB-D frames (secperc renderer), ArmLoop perceives and commands,
// ArmWorld executes, faults are injected; the world's true state is used only to score the run.
#ifndef RV_ARM_SIMULATION_HPP
#define RV_ARM_SIMULATION_HPP

#include "arm/faults.hpp"
#include "arm/loop.hpp"
#include "arm/world.hpp"

#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief How the world is observed. */
struct SimulationOptions {
    int view = 0;           //!< secperc::frontView index (0..9), the calibrated camera
    uint64 seed = 0;        //!< sensor noise (one noise draw per frame) and random fault places
    bool noise = true;      //!< Kinect noise model on (secperc::DepthNoise defaults)
    bool keyframes = true;  //!< keep the colour image and labels of the first frame and after every step
};

/** @brief A kept frame: the colour image and the perceived object of every pixel. */
struct Keyframe {
    int afterStep = 0;               //!< 0: the first frame
    cv::Mat colour;                  //!< CV_8UC3
    cv::Mat labels;                  //!< CV_32S, 1 + index into names
    std::vector<std::string> names;  //!< scene object names
};

/** @brief What a run did. */
struct SimulationResult {
    ArmLoop::State state = ArmLoop::FAILED;  //!< DONE or FAILED
    std::string reason;                      //!< why FAILED
    std::vector<CycleRecord> cycles;         //!< the executed steps
    std::vector<PlanRecord> plans;           //!< the initial plan and every replan
    cv::sec::Scene believed;                 //!< the monitor's scene at the end
    cv::sec::Scene truth;                    //!< the world's true scene at the end
    bool goalReached = false;                //!< DONE and the true relations are the believed ones
    int collisions = 0;                      //!< executed primitives that ran into an object
    int frames = 0;                          //!< frames rendered and perceived
    int faultsFired = 0;                     //!< faults that happened (a drop needs a carried object: none in
                                             //!< the pour and cut macros)
    double startMs = 0;                      //!< first perception + planning
    std::vector<double> frameCycleMs;        //!< ArmLoop::frameCycleMs(): per frame perception + plan / monitor
    std::vector<double> frameCpuMs;          //!< ArmLoop::frameCpuMs(): the same as process CPU time
    std::vector<cv::secperc::StepTiming> framePerception;  //!< ArmLoop::framePerception(): its pipeline steps
    std::vector<std::string> events;                       //!< the event log, one line per event
    std::vector<Keyframe> keyframes;                       //!< see SimulationOptions::keyframes
};

/** @brief Runs @p task to the end (DONE or FAILED) with @p faults; CV_Error(StsBadArg) for a bad goal or a
view outside 0..9. */
SimulationResult runSimulation(const ArmTask& task, const cv::sec::Ontology& ontology,
                               const cv::sec::SymbolicRules& rules, const LoopParams& params, const FaultPlan& faults,
                               const SimulationOptions& options);

}  // namespace arm
}  // namespace rv

#endif
