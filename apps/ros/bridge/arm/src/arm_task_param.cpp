// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/arm_task_param.hpp"

#include "robovision/cli.hpp"

namespace rv {
namespace ros_bridge {

rv::arm::ArmTask readArmTaskParam(const NodeParams& params) {
    const int scenario = params.integer("scenario", 0, 0, 4);
    const std::string scene = params.string("scene", "");
    if ((scenario > 0) == !scene.empty())
        throw rv::cli::BadInput{"give exactly one of the parameters ~scenario (1..4) and ~scene (a world file)"};
    rv::arm::ArmTask task;
    try {
        task = scenario > 0 ? rv::arm::scenarioTask(scenario, RV_ARM_DATA_DIR)
                            : rv::arm::loadArmTask(rv::cli::requireFile("~scene", scene).string());
    } catch (const cv::Exception& e) {
        throw rv::cli::BadInput{"parameter ~" + std::string(scenario > 0 ? "scenario" : "scene") + ": " +
                                rv::cli::oneLine(e)};
    }
    const int placement = params.integer("placement", -1, -1, 1000000000);
    if (placement >= 0) task = rv::arm::randomPlacement(task, (uint64)placement);
    return task;
}

rv::arm::FaultPlan readFaultPlanParam(const NodeParams& params, const rv::arm::ArmTask& task) {
    const std::string file = params.string("faults", "");
    if (file.empty()) return rv::arm::FaultPlan();
    try {
        return rv::arm::FaultPlan::load(rv::cli::requireFile("~faults", file).string(), task);
    } catch (const cv::Exception& e) {
        throw rv::cli::BadInput{"parameter ~faults: " + rv::cli::oneLine(e)};
    }
}

}  // namespace ros_bridge
}  // namespace rv
