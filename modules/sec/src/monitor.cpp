// Execution monitoring (thesis Fig. 3.11): compare each observed SEM with the prediction, replan on an
// unexpected relation change, fail when no plan exists.
#include "precomp.hpp"

namespace cv {
namespace sec {

ExecutionMonitor::ExecutionMonitor(const Ontology& ontology, const std::vector<Goal>& goals,
                                   const PlannerOptions& options)
    : ontology_(ontology), goals_(goals), options_(options) {
    if (goals_.empty()) CV_Error(cv::Error::StsBadArg, "ExecutionMonitor: no goal given");
}

bool ExecutionMonitor::start(const Scene& scene) {
    scene_ = scene;
    replan();
    return !failed_;
}

void ExecutionMonitor::replan() {
    failure_.clear();
    failed_ = false;
    // goalStepCount_: how many steps belong to each goal, so that confirmed goal actions can be dropped.
    PlanResult r = planSequence(scene_, ontology_, goals_, options_, &goalStepCount_);
    if (!r.found()) {
        failed_ = true;
        plan_ = Plan();
        failure_ = "no plan from the observed scene";
        return;
    }
    plan_ = r.plans.front();
}

const PlanStep& ExecutionMonitor::nextStep() const {
    if (failed_ || plan_.steps.empty())
        CV_Error(cv::Error::StsError, "ExecutionMonitor::nextStep: no step left (plan finished or failed)");
    return plan_.steps.front();
}

ExecutionMonitor::Status ExecutionMonitor::observe(const SemanticEventMatrix& observed) {
    const PlanStep step = nextStep();
    Scene predicted = simulateAction(scene_, ontology_.actions()[step.action], step.roles);
    if (observed.size() != scene_.size() && observed.size() != predicted.size())
        CV_Error(cv::Error::StsBadArg, cv::format("ExecutionMonitor::observe: observed SEM has %d objects, expected %d "
                                                  "(before the step) or %d (after it)",
                                                  observed.size(), scene_.size(), predicted.size()));
    if (observed == predicted.sem) {
        scene_ = predicted;
        plan_.steps.erase(plan_.steps.begin());
        if (--goalStepCount_.front() == 0) {  // the goal action of the first goal was observed as predicted
            goals_.erase(goals_.begin());
            goalStepCount_.erase(goalStepCount_.begin());
        }
        return plan_.steps.empty() ? DONE : STEP_OK;
    }
    // Unexpected relation change (Fig. 3.11): believe the observation and plan the remaining goals again.
    Scene seen = observed.size() == predicted.size() ? predicted : scene_;
    seen.sem = observed;
    scene_ = seen;
    replan();
    return failed_ ? FAILED : REPLANNED;
}

}  // namespace sec
}  // namespace cv
