// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmLoop: the closed loop of thesis Fig. 3.11 without a simulator inside: frames in, primitive commands out.
//   perceive -> cv::sec scene -> (symbolic layer) -> plan -> first step -> primitives (approach from the
//   geometric reasoning) -> [the caller executes] -> perceive -> monitor: as predicted / replan / give up.
#ifndef RV_ARM_LOOP_HPP
#define RV_ARM_LOOP_HPP

#include "arm/executor.hpp"
#include "arm/perceiver.hpp"
#include "arm/task.hpp"

#include <opencv2/sec/monitor.hpp>
#include <opencv2/sec/symbolic.hpp>

#include <memory>
#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief Parameters of the loop. */
struct LoopParams {
    cv::secperc::PerceptionParams perception = armPerceptionParams();  //!< the perception pipeline
    double chromaTolerance = 0.05;                                     //!< colour matching of segments to object models
    ExecutorParams executor;                                           //!< step -> primitives (reasoning on/off)
    cv::sec::PlannerOptions planner;                                   //!< the SEC planner
    int maxFailures = 3;         //!< steps in a row that do not end as predicted before giving up
    int maxSteps = 15;           //!< executed steps at most
    int relooks = 2;             //!< extra frames taken before an unexpected observation is believed, and before
                                 //!< a step for which a frame gave no primitives (no free approach) counts as failed
    double learnedConeDeg = 30;  //!< an approach that collided is forbidden for that object within this angle
    double frameTimeout = 2.0;   //!< seconds without an RGB-D frame while one is needed: the sensor is lost, stop
    /** A frame whose isolated depth dropouts (dropoutSpeckle()) exceed this fraction is degraded: the arm does not
        plan or judge a step from it but takes the next frame (scenario 2 seed 427: a heavy-noise first frame showed
        neither apple, the board was grasped at once and hit the red apple). Normal frames: about 0.002. */
    double degradedSpeckle = 0.02;
    int degradedLooks = 3;  //!< degraded frames in a row set aside at most; the next one is used whatever it shows
    /** A joining push whose contact is not seen is accepted as touching when the arm felt the contact (the push
        primitive stopped on resistance before its full travel) and, in the frame after it, the first perceived
        object on the pushed object's path along the push direction is the target, within this distance (metres):
        the contact face hidden behind the pushed object (scenario 1 seed 435). 0: never accepted. */
    double feltContactGap = 0.02;
    /** Segments smaller than this are not matched to models (ScenePerceiver's minPixels). */
    int minSegmentPixels = 200;
    /** Segments of no model's mean colour are named and split by their pixels' own colours (ScenePerceiver's
        pixelColours; scenario 4 seeds 605, 614, 635: the holder merged with the knife's lower half). */
    bool pixelColours = true;
};

/** @brief One executed (or attempted) step. */
struct CycleRecord {
    int step = 0;                        //!< 1-based count of executed steps
    std::string action;                  //!< formatStep() of the step
    std::vector<std::string> commands;   //!< formatCommand() of its primitives
    std::vector<std::string> results;    //!< "ok" or the failure reason, per executed primitive
    bool collision = false;              //!< a primitive ran into an object
    std::string noCommands;              //!< why the step had no primitives (empty otherwise)
    std::vector<std::string> predicted;  //!< SEM rows the ontology predicts after the step
    std::vector<std::string> perceived;  //!< SEM rows perceived after the step (the last look)
    std::vector<std::string> names;      //!< object names of those rows
    std::string status;                  //!< "as_predicted", "replanned", "failed", "done", "stopped" (no frame came)
    bool changedAfterwards = false;      //!< the step happened (the object it creates is seen) but other relations
                                         //!< differ from the prediction: accepted, the rest planned from them
    int looks = 0;                       //!< frames taken to observe the step
    int degradedFrames = 0;              //!< degraded frames set aside (not perceived) before those looks
    bool contactFelt = false;            //!< a hidden push contact accepted from the felt stop and the geometry
    double feltGap = 0;                  //!< then: the perceived gap along the push to the target, metres
    double perceptionMs = 0;             //!< perception of those frames
    double monitorMs = 0;                //!< monitor compare + replanning
    double executorMs = 0;               //!< primitives of the next step, reasoning included
    double reasoningMs = 0;              //!< of which geometric reasoning
    double approachHalfAngleDeg = 0;     //!< largest free cone of the approach (reasoning on)
    std::vector<std::string> faults;     //!< faults that fired during this step
};

/** @brief A plan (the first one or a replan) as planned. */
struct PlanRecord {
    int afterStep = 0;     //!< 0: the initial plan; k: replanned after step k
    cv::sec::Scene scene;  //!< the scene it was planned from
    cv::sec::Plan plan;    //!< the plan (empty: none)
    std::string why;       //!< "initial" or why it was replanned
};

/** @brief The closed loop as a state machine a ROS node or the simulation can drive:
@code
    ArmLoop loop(ontology, rules, models, "pick_and_place cutting_board plate", false, params);
    while (loop.state() == ArmLoop::NEED_FRAME || loop.state() == ArmLoop::EXECUTE) {
        if (loop.state() == ArmLoop::NEED_FRAME) loop.feed(nextFrame(), cameraPose);
        else loop.executed(execute(loop.commands()));   // the robot runs the primitives
    }
    // DONE, or FAILED with reason()
@endcode */
class ArmLoop {
public:
    /** @brief What the loop waits for. */
    enum State { NEED_FRAME = 0, EXECUTE = 1, DONE = 2, FAILED = 3 };

    /** @brief Loop for @p goal ("<action> <main> [<secondary>]", names of @p models) on the SEC level, or through
    the symbolic layer @p rules when @p symbolic. CV_Error(StsBadArg) naming the word for an unknown action or
    object, and for bad models (see ScenePerceiver). The references must outlive the loop. */
    ArmLoop(const cv::sec::Ontology& ontology, const cv::sec::SymbolicRules& rules,
            const std::vector<ObjectModel>& models, const std::string& goal, bool symbolic,
            const LoopParams& params = LoopParams());

    /** @brief The current state. */
    State state() const { return state_; }
    /** @brief Gives the next frame (state NEED_FRAME) and its calibrated camera pose; CV_Error(StsBadArg) on a bad
    frame. A frame the perception cannot use (no support plane in heavy noise) counts as a look without result. */
    void feed(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view);
    /** @brief The primitives of the current step (state EXECUTE). */
    const StepCommands& commands() const { return commands_; }
    /** @brief Reports the executed primitives (state EXECUTE): their results in order (a failed one ends the step). */
    void executed(const std::vector<PrimitiveResult>& results);

    /** @brief The sensor delivered no frame for @p seconds while the loop needed one (state NEED_FRAME or
    EXECUTE): the defined stop of a disconnected sensor, FAILED with reason "no RGB-D frame for <seconds> s"
    and no further commands. CV_Error(StsBadArg) for a negative or non-finite @p seconds. */
    void sensorLost(double seconds);
    /** @brief The robot reported no result for @p seconds after the commands of the current step were sent (state
    EXECUTE): a defined stop like sensorLost, FAILED with reason "no execution result for <seconds> s after the
    commands of step <k> (<action>)"; the step is kept in cycles() with status "stopped". CV_Error(StsBadArg) for
    a negative or non-finite @p seconds. */
    void executionTimedOut(double seconds);

    /** @brief Notes a fault that fired during the current step (kept in its CycleRecord). */
    void noteFault(const std::string& what);

    /** @brief Why the loop FAILED ("ask the human: ..."); empty otherwise. */
    const std::string& reason() const { return reason_; }
    /** @brief The step being executed or observed (its number, action and commands; results once executed). */
    const CycleRecord& current() const { return current_; }
    /** @brief Executed steps so far. */
    const std::vector<CycleRecord>& cycles() const { return cycles_; }
    /** @brief The initial plan and every replan. */
    const std::vector<PlanRecord>& plans() const { return plans_; }
    /** @brief Why the last fed frame was set aside as degraded ("" if it was used). */
    const std::string& setAside() const { return setAside_; }
    /** @brief The last perception. */
    const Perception& lastPerception() const { return seen_; }
    /** @brief The scene the monitor believes now. */
    const cv::sec::Scene& believed() const {
        CV_Assert(monitor_);
        return monitor_->scene();
    }
    /** @brief The SEC-level goals (one, or the symbolic layer's expansion). */
    const std::vector<cv::sec::Goal>& goals() const { return goals_; }
    /** @brief Per fed frame, one iteration of Fig. 3.11: the wall time of feed() without the primitives of the next
    step (executor and geometric reasoning, CycleRecord::executorMs): the perception of that frame plus the first
    plan, or the monitor's comparison and replanning (ms). */
    const std::vector<double>& frameCycleMs() const { return frameCycleMs_; }
    /** @brief Per fed frame, the process CPU time of the same work (all threads, ms): unlike the wall time it does
    not grow when other processes share the cores. */
    const std::vector<double>& frameCpuMs() const { return frameCpuMs_; }
    /** @brief Per fed frame, the perception pipeline's step times of that frame (zeros if it was unusable). */
    const std::vector<cv::secperc::StepTiming>& framePerception() const { return framePerception_; }
    /** @brief Milliseconds of the initial perception + planning. */
    double startMs() const { return startMs_; }
    /** @brief The ontology. */
    const cv::sec::Ontology& ontology() const { return ontology_; }

private:
    void feedFrame(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view);
    void lookBeforeStep(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view);
    void start(const cv::sec::Scene& scene);
    void observe();
    void prepareStep();
    void fail(const std::string& why);
    void stopUnobserved(const char* caller, double seconds, bool keepStep, const std::string& why);
    void dropUnseenNewObjects();
    bool setAsideIfDegraded(const cv::secperc::RgbdFrame& frame);
    bool acceptFeltContact(const cv::sec::Scene& predicted);

    const cv::sec::Ontology& ontology_;
    const cv::sec::SymbolicRules& rules_;
    ScenePerceiver perceiver_;
    std::string goalText_;
    bool symbolic_;
    LoopParams params_;
    std::vector<cv::sec::Goal> goals_;
    std::unique_ptr<cv::sec::ExecutionMonitor> monitor_;
    State state_ = NEED_FRAME;
    bool started_ = false;
    bool lastExecutionFailed_ = false;
    bool lookFailed_ = false;
    std::string lastLookError_, lastFailure_, lastCause_;
    std::vector<std::string> initialNames_;
    std::map<std::string, std::vector<cv::secperc::DirectionCone>> learned_;
    int failures_ = 0;
    int pendingLooks_ = 0;
    int degradedInRow_ = 0;    // degraded frames set aside in a row
    int degradedPending_ = 0;  // of them, since the step's looks began
    std::string setAside_;
    int stepRetries_ = 0;     // fresh looks taken because a frame gave no primitives for the next step
    bool retryStep_ = false;  // the next frame is such a look
    StepCommands widest_;     // the widest-cone primitives of the looks at the unchanged scene before a step
    double pendingPerceptionMs_ = 0;
    double startMs_ = 0;
    double executorMsInFeed_ = 0;
    std::vector<double> frameCycleMs_, frameCpuMs_;
    std::vector<cv::secperc::StepTiming> framePerception_;
    cv::secperc::StepTiming lastTiming_;
    double executorCpuMsInFeed_ = 0;
    cv::Vec3d viewpoint_;
    Perception seen_;
    StepCommands commands_;
    CycleRecord current_;
    std::string reason_;
    std::vector<CycleRecord> cycles_;
    std::vector<PlanRecord> plans_;
};

/** @brief The arm's object models of @p task: every object but the hand (hidden ones too: the arm knows the sauce
it is asked to pour), and a `<name>_piece` model for every object with a piece colour. */
std::vector<ObjectModel> objectModels(const ArmTask& task);

}  // namespace arm
}  // namespace rv

#endif
