// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// FaultInjector: plays a FaultPlan on an ArmWorld while it executes commands and is observed; the one place that
// makes faults happen, shared by runSimulation (file mode) and arm_sim_node (ROS).
#ifndef RV_ARM_FAULT_INJECTOR_HPP
#define RV_ARM_FAULT_INJECTOR_HPP

#include "arm/executor.hpp"
#include "arm/faults.hpp"
#include "arm/world.hpp"

#include <functional>
#include <map>
#include <vector>

namespace rv {
namespace arm {

/** @brief Makes the faults of a FaultPlan happen in a world. Steps count the executed command batches from 1
(replans included), as in the fault file. Every fault that fires is reported once to the callback, with the
object and place a random displacement chose. */
class FaultInjector {
public:
    /** @brief Called for every fault that fires. */
    using Fired = std::function<void(const Fault&)>;
    /** @brief Called after each executed primitive (for an event log). */
    using Executed = std::function<void(const PrimitiveCommand&, const PrimitiveResult&)>;

    /** @brief Injects @p plan into @p world (which must outlive the injector); @p seed draws the object and place
    of a displacement the plan does not give. MISSING faults take their objects away now (CV_Error(StsBadArg) for
    an object the world does not have). */
    FaultInjector(ArmWorld& world, const FaultPlan& plan, uint64 seed, const Fired& fired = Fired());

    /** @brief The sensor noise of the next frame, @p executedSteps steps executed so far: heavyNoise() for the
    first frame after a step with a NOISE fault (step 0: the first frame), else @p normal. */
    cv::secperc::DepthNoise frameNoise(int executedSteps, const cv::secperc::DepthNoise& normal);
    /** @brief True when a DISCONNECT fault holds after @p executedSteps steps (fired once). */
    bool disconnected(int executedSteps);
    /** @brief Executes the commands of step @p step (1-based) in order until one fails, with that step's SLIP
    (before), DROP (during the first move with an object held) and DISPLACE (after) faults; @p executed is told
    each primitive's result. Returns the results (a drop adds the failure the gripper feels and ends the step). */
    std::vector<PrimitiveResult> execute(int step, const std::vector<PrimitiveCommand>& commands,
                                         const Executed& executed = Executed());

private:
    void fire(const Fault& f);
    void displace(Fault f);

    ArmWorld& world_;
    FaultPlan plan_;
    cv::RNG rng_;
    Fired fired_;
    std::map<int, bool> noiseFired_;
    bool disconnectFired_ = false;
};

}  // namespace arm
}  // namespace rv

#endif
