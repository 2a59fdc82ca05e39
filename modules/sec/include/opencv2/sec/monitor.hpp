// Execution monitoring with replanning (thesis Fig. 3.11).
#ifndef OPENCV_SEC_MONITOR_HPP
#define OPENCV_SEC_MONITOR_HPP

#include "opencv2/sec/symbolic.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** Follows the execution of a plan step by step (Fig. 3.11). After each step the caller gives the
observed SEM; if it differs from the predicted one the remaining goals are replanned from the observed
scene, and if no plan exists the monitor reports failure (the error is escalated to the human). */
class CV_EXPORTS ExecutionMonitor {
public:
    /** Outcome of observe(). */
    enum Status {
        STEP_OK = 0,    //!< observation as predicted, continue with nextStep()
        REPLANNED = 1,  //!< unexpected relation change: a new plan from the observed scene
        FAILED = 2,     //!< unexpected relation change and no plan from the observed scene
        DONE = 3        //!< the last step was observed as predicted
    };
    /** Monitors the SEC-level @p goals (one user goal, or the expansion of the symbolic layer). */
    ExecutionMonitor(const Ontology& ontology, const std::vector<Goal>& goals,
                     const PlannerOptions& options = PlannerOptions());
    /** Plans from the first observed scene; returns false if no plan exists. */
    bool start(const Scene& scene);
    /** The step the robot executes next (CV_Error if the plan is finished or failed). */
    const PlanStep& nextStep() const;
    /** Gives the SEM observed after executing nextStep(). Its size must be the size of the scene before
        or after the step (a piece may or may not have appeared); CV_Error(StsBadArg) otherwise. */
    Status observe(const SemanticEventMatrix& observed);
    /** The current plan (remaining steps, the next one first). */
    const Plan& plan() const { return plan_; }
    /** The current (believed) scene. */
    const Scene& scene() const { return scene_; }
    /** Why the last replan failed (empty otherwise). */
    const std::string& failure() const { return failure_; }

private:
    void replan();
    const Ontology& ontology_;
    std::vector<Goal> goals_;
    std::vector<int> goalStepCount_;
    PlannerOptions options_;
    Scene scene_;
    Plan plan_;
    std::string failure_;
    bool failed_ = false;
};

//! @}

}  // namespace sec
}  // namespace cv

#endif
