// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// What a run writes: plans (JSON like `sec plan --json`), per-step SEMs, the event log, the SEC timeline and
// keyframes with the segmentation overlay.
#ifndef RV_ARM_REPORT_HPP
#define RV_ARM_REPORT_HPP

#include "arm/simulation.hpp"

#include <string>

namespace rv {
namespace arm {

/** @brief The initial plan and every replan: {"status", "plans": [{"after_step", "why", "steps": [{"action", "main",
["primary",] "secondary"}], "actions", "relation_changes"}]}; the steps as `sec plan --json` writes them. */
std::string plansJson(const SimulationResult& run, const cv::sec::Ontology& ontology);
/** @brief The same JSON for the plans of a running loop (ArmLoop::plans(); what arm_node publishes). */
std::string plansJson(const std::vector<PlanRecord>& plans, const cv::sec::Ontology& ontology);
/** @brief The SEC the loop believes so far as YAML text: `keyframes`, one per SEM (the initial scene, then the one
perceived after every observed step), each `{after_step, action, status, objects: [names], sem: [rows]}` with the
SEM rows as the thesis prints them ("0 N T T"). What arm_node publishes on `sec`. */
std::string eventChainYaml(const std::vector<PlanRecord>& plans, const std::vector<CycleRecord>& cycles);
/** @brief Per executed step: action, commands, results, collision, status, looks, object names, predicted and perceived
SEM rows, faults, timings (ms). */
std::string stepsJson(const SimulationResult& run);
/** @brief Status, reason, goal reached, collisions, frames, per-cycle timing (median, max) and the true final scene. */
std::string summaryJson(const SimulationResult& run, const std::string& goal, const std::string& command);
/** @brief The event log, one line per event. */
std::string eventLog(const SimulationResult& run);
/** @brief Per-cycle time as issue #14 counts it (perception + monitoring + replanning of one executed step; the first
cycle also plans), milliseconds, one value per step. */
std::vector<double> cycleTimes(const SimulationResult& run);

/** @brief The SEC over time: one row per object pair that touches at some point, one column per perceived scene
(start, then after every step), T green / N grey / A dark; the steps listed below with their monitor status. */
cv::Mat drawTimeline(const SimulationResult& run);
/** @brief The colour image with every perceived object's pixels tinted and its name written at their centre. */
cv::Mat drawKeyframe(const Keyframe& frame);

}  // namespace arm
}  // namespace rv

#endif
