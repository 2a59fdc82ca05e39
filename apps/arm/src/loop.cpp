// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmLoop: perceive -> plan -> primitives -> observe -> monitor (thesis Fig. 3.11); see loop.hpp.
#include "arm/loop.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include <opencv2/sec/planner.hpp>

namespace rv {
namespace arm {

namespace {

double msSince(int64 start) { return (cv::getTickCount() - start) * 1000.0 / cv::getTickFrequency(); }

double cpuMs() { return 1000.0 * (double)std::clock() / CLOCKS_PER_SEC; }

bool isPieceOfAnother(const std::string& name, const std::vector<ObjectModel>& models) {
    const std::string suffix = "_piece";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    const std::string whole = name.substr(0, name.size() - suffix.size());
    for (const ObjectModel& m : models)
        if (m.name == whole) return true;
    return false;
}

/** "red_apple-table: T (predicted N), ..." for the pairs where @p seen differs from @p predicted. */
std::string differences(const cv::sec::Scene& predicted, const cv::sec::SemanticEventMatrix& seen) {
    std::string out;
    for (int i = 0; i < seen.size(); ++i)
        for (int j = i + 1; j < seen.size(); ++j)
            if (seen.at(i, j) != predicted.sem.at(i, j))
                out += (out.empty() ? "" : ", ") + predicted.name(i) + "-" + predicted.name(j) + ": " +
                       cv::sec::relationLetter(seen.at(i, j)) + " (predicted " +
                       cv::sec::relationLetter(predicted.sem.at(i, j)) + ")";
    return out;
}

/** Goal objects the scene holds as absent, "knife is not seen". */
std::string unseenGoalObjects(const cv::sec::Scene& scene, const std::vector<cv::sec::Goal>& goals,
                              const cv::sec::Goal* user) {
    std::vector<cv::sec::Goal> all = goals;
    if (user) all.push_back(*user);
    std::string out;
    for (const cv::sec::Goal& g : all)
        for (int id : {g.roles.main, g.roles.primary, g.roles.secondary})
            if (id > 0 && id < scene.size() && scene.isAbsent(id) && out.find(scene.name(id)) == std::string::npos)
                out += (out.empty() ? "" : ", ") + scene.name(id) + " is not seen";
    return out;
}

/** Does @p seen show an object that @p predicted makes appear and @p before does not have (a cut's piece, a poured
load)? Such an object exists only if the step happened, whatever else changed afterwards. */
bool createdObjectSeen(const cv::sec::Scene& before, const cv::sec::Scene& predicted, const cv::sec::Scene& seen) {
    if (seen.size() != predicted.size()) return false;
    for (int i = 1; i < predicted.size(); ++i)
        if ((i >= before.size() || before.isAbsent(i)) && !predicted.isAbsent(i) && !seen.isAbsent(i)) return true;
    return false;
}

}  // namespace

std::vector<ObjectModel> objectModels(const ArmTask& task) {
    std::vector<ObjectModel> models;
    for (const cv::secperc::SceneObject& o : task.scene.objects) {
        if (o.hand) continue;
        auto p = task.properties.find(o.name);
        const std::vector<std::string> props = p == task.properties.end() ? std::vector<std::string>() : p->second;
        models.push_back({o.name, o.solid.colour, props});
    }
    for (const auto& piece : task.pieceColours) {
        auto p = task.properties.find(piece.first);
        models.push_back({piece.first + "_piece", piece.second,
                          p == task.properties.end() ? std::vector<std::string>() : p->second});
    }
    return models;
}

ArmLoop::ArmLoop(const cv::sec::Ontology& ontology, const cv::sec::SymbolicRules& rules,
                 const std::vector<ObjectModel>& models, const std::string& goal, bool symbolic,
                 const LoopParams& params)
    : ontology_(ontology),
      rules_(rules),
      perceiver_(models, params.perception, params.chromaTolerance, params.minSegmentPixels, params.pixelColours),
      goalText_(goal),
      symbolic_(symbolic),
      params_(params) {
    CV_CheckGE(params_.maxFailures, 1, "ArmLoop: params.maxFailures");
    CV_CheckGE(params_.maxSteps, 1, "ArmLoop: params.maxSteps");
    CV_CheckGE(params_.relooks, 0, "ArmLoop: params.relooks");
    CV_CheckGE(params_.executor.minFreeHalfAngleDeg, 0.0, "ArmLoop: params.executor.minFreeHalfAngleDeg");
    CV_CheckLT(params_.executor.minFreeHalfAngleDeg, 90.0, "ArmLoop: params.executor.minFreeHalfAngleDeg");
    // the goal's words must name an action and known objects before anything runs
    cv::sec::Scene names;
    for (const ObjectModel& m : models)
        if (!isPieceOfAnother(m.name, models)) {
            cv::sec::Object o;
            o.id = names.size();
            o.name = m.name;
            names.objects.push_back(o);
            initialNames_.push_back(m.name);
        }
    names.supports = {0};
    names.sem = cv::sec::SemanticEventMatrix(names.size());
    cv::sec::parseGoal(goal, names, ontology_);
}

void ArmLoop::dropUnseenNewObjects() {
    // a piece the step should have created but that is not seen: observe the scene as it was before the step
    // (the monitor accepts either size), so a repeated cut does not predict a second, phantom piece
    const int before = monitor_->scene().size();
    if (seen_.scene.size() <= before) return;
    for (int i = before; i < seen_.scene.size(); ++i)
        if (seen_.objects[i].seen) return;
    seen_.scene.objects.resize(before);
    seen_.objects.resize(before);
    cv::sec::SemanticEventMatrix sem(before);
    for (int i = 0; i < before; ++i)
        for (int j = i + 1; j < before; ++j) sem.set(i, j, seen_.scene.sem.at(i, j));
    seen_.scene.sem = sem;
}

void ArmLoop::fail(const std::string& why) {
    reason_ = why;
    state_ = FAILED;
}

void ArmLoop::noteFault(const std::string& what) { current_.faults.push_back(what); }

void ArmLoop::stopUnobserved(const char* caller, double seconds, bool keepStep, const std::string& why) {
    if (!(std::isfinite(seconds) && seconds >= 0))
        CV_Error(cv::Error::StsBadArg, cv::format("ArmLoop::%s: seconds = %g is not a duration", caller, seconds));
    if (keepStep) {  // a step was commanded but its outcome never observed: keep it in the record
        current_.status = "stopped";
        cycles_.push_back(current_);
    }
    commands_ = StepCommands();
    fail(why);
}

void ArmLoop::sensorLost(double seconds) {
    CV_Assert(state_ == NEED_FRAME || state_ == EXECUTE);
    stopUnobserved("sensorLost", seconds, started_ && !current_.results.empty(),
                   cv::format("no RGB-D frame for %.1f s", seconds));
}

void ArmLoop::executionTimedOut(double seconds) {
    CV_Assert(state_ == EXECUTE);
    stopUnobserved("executionTimedOut", seconds, true,
                   cv::format("no execution result for %.1f s after the commands of step %d (%s)", seconds,
                              current_.step, current_.action.c_str()));
}

void ArmLoop::feed(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view) {
    const int64 t = cv::getTickCount();
    const double cpu = cpuMs();
    executorMsInFeed_ = executorCpuMsInFeed_ = 0;
    lastTiming_ = cv::secperc::StepTiming();
    setAside_.clear();
    CV_Assert(state_ == NEED_FRAME);
    cv::secperc::checkOrganizedFrame(frame, "ArmLoop::feed: frame");
    if (!setAsideIfDegraded(frame)) feedFrame(frame, view);
    frameCycleMs_.push_back(msSince(t) - executorMsInFeed_);
    frameCpuMs_.push_back(cpuMs() - cpu - executorCpuMsInFeed_);
    framePerception_.push_back(lastTiming_);
}

bool ArmLoop::setAsideIfDegraded(const cv::secperc::RgbdFrame& frame) {
    // a degraded frame may hide objects or invent relations: neither plan nor judge a step from it, look again
    // (bounded: after degradedLooks such frames in a row the next one is used)
    const double speckle = dropoutSpeckle(frame);
    if (speckle <= params_.degradedSpeckle || degradedInRow_ >= params_.degradedLooks) {
        degradedInRow_ = 0;
        return false;
    }
    ++degradedInRow_;
    ++degradedPending_;
    setAside_ = cv::format("degraded (%.1f %% isolated depth dropouts), set aside, looking again (%d of at most %d)",
                           100 * speckle, degradedInRow_, params_.degradedLooks);
    return true;
}

void ArmLoop::feedFrame(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view) {
    viewpoint_ = view.position;
    if (retryStep_) {
        retryStep_ = false;
        lookBeforeStep(frame, view);
        return;
    }
    cv::sec::Scene predicted;
    if (started_) {
        const cv::sec::PlanStep& step = monitor_->nextStep();
        predicted = cv::sec::simulateAction(monitor_->scene(), ontology_.actions()[step.action], step.roles);
    }
    std::vector<std::string> names = initialNames_;
    if (started_) {
        names.clear();
        for (const cv::sec::Object& o : predicted.objects) names.push_back(o.name);
    }
    ++pendingLooks_;
    const int64 t = cv::getTickCount();
    try {
        // only objects that existed before the step can be occluded; a piece the step should create must be seen
        cv::sec::Scene expected = predicted;
        // (and so must a load the step should make appear)
        for (int i = 1; started_ && i < expected.size(); ++i)
            if (i >= monitor_->scene().size() || monitor_->scene().isAbsent(i))
                for (int j = 0; j < expected.size(); ++j)
                    if (j != i) expected.sem.set(i, j, cv::sec::REL_ABSENT);
        seen_ = perceiver_.perceive(frame, view, names, started_ ? &expected : nullptr);
        lastTiming_ = seen_.timing;
        if (started_) dropUnseenNewObjects();
        lookFailed_ = false;
    } catch (const cv::Exception& e) {
        lookFailed_ = true;  // e.g. no support plane in a frame of heavy noise
        lastLookError_ = e.err;
    }
    pendingPerceptionMs_ += msSince(t);
    if (!started_) {
        if (!lookFailed_)
            start(seen_.scene);
        else if (pendingLooks_ > params_.relooks)
            fail("no usable frame: " + lastLookError_);
        return;
    }
    observe();
}

void ArmLoop::lookBeforeStep(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view) {
    const cv::sec::Scene& now = monitor_->scene();  // nothing was executed: the believed scene is expected
    std::vector<std::string> names;
    for (const cv::sec::Object& o : now.objects) names.push_back(o.name);
    const int64 t = cv::getTickCount();
    try {
        seen_ = perceiver_.perceive(frame, view, names, &now);
        lastTiming_ = seen_.timing;
    } catch (const cv::Exception& e) {  // an unusable frame: the primitives are planned from the previous one
        lastLookError_ = e.err;
    }
    pendingPerceptionMs_ += msSince(t);
    prepareStep();
}

void ArmLoop::start(const cv::sec::Scene& scene) {
    const int64 t = cv::getTickCount();
    started_ = true;
    std::string why;
    const cv::sec::Goal user = cv::sec::parseGoal(goalText_, scene, ontology_);
    if (symbolic_) {
        if (!rules_.expand(scene, ontology_, user, goals_, why)) {
            fail("ask the human: the symbolic layer cannot expand '" + goalText_ + "': " + why);
            return;
        }
    } else {
        goals_ = {user};
    }
    // a goal object that is not seen (a missing tool): the planner would treat it as a hidden load (pour makes the
    // lowest absent object appear), so the arm asks for it instead of planning around it
    const std::string unseen = unseenGoalObjects(scene, goals_, &user);
    if (!unseen.empty() && pendingLooks_ <= params_.relooks) {
        started_ = false;  // look again: a noisy frame may have hidden it
        return;
    }
    if (!unseen.empty()) {
        plans_.push_back({0, scene, cv::sec::Plan(), "not planned: " + unseen});
        startMs_ = pendingPerceptionMs_ + msSince(t);
        fail("ask the human: " + unseen + " (needed for '" + goalText_ + "')");
        return;
    }
    monitor_.reset(new cv::sec::ExecutionMonitor(ontology_, goals_, params_.planner));
    const bool planned = monitor_->start(scene);
    plans_.push_back({0, scene, monitor_->plan(), "initial"});
    startMs_ = pendingPerceptionMs_ + msSince(t);
    pendingLooks_ = 0;
    degradedPending_ = 0;
    pendingPerceptionMs_ = 0;
    if (!planned) {
        fail("ask the human: no plan for '" + goalText_ + "' from the perceived scene");
        return;
    }
    prepareStep();
}

void ArmLoop::prepareStep() {
    current_ = CycleRecord();
    current_.step = (int)cycles_.size() + 1;
    if (current_.step > params_.maxSteps) {
        fail("ask the human: the goal is not reached after " + std::to_string(params_.maxSteps) + " steps");
        return;
    }
    const cv::sec::PlanStep& step = monitor_->nextStep();
    current_.action = cv::sec::formatStep(step, monitor_->scene(), ontology_);
    const int64 t = cv::getTickCount();
    const double cpu = cpuMs();
    commands_ = planPrimitives(step, monitor_->scene(), ontology_, seen_, viewpoint_, params_.executor, learned_);
    current_.executorMs = msSince(t);
    executorMsInFeed_ += current_.executorMs;
    executorCpuMsInFeed_ += cpuMs() - cpu;
    current_.reasoningMs = commands_.reasoningMs;
    // a cone barely open in this frame may be shut by the next frame's noise: look again before trusting it
    const bool narrow = commands_.ok && !commands_.approachObject.empty() && params_.executor.reasoning &&
                        commands_.freeHalfAngleDeg < params_.executor.minFreeHalfAngleDeg;
    if (narrow && (!widest_.ok || commands_.freeHalfAngleDeg > widest_.freeHalfAngleDeg)) widest_ = commands_;
    if ((!commands_.ok || narrow) && stepRetries_ < params_.relooks) {
        // nothing (or nothing safe) to execute from this frame (the noise of one frame can close every approach
        // cone of a thin tool in its holder): a fresh look at the unchanged scene first, as an unexpected
        // observation is looked at again
        ++stepRetries_;
        retryStep_ = true;
        state_ = NEED_FRAME;
        return;
    }
    stepRetries_ = 0;
    if (widest_.ok && (!commands_.ok || commands_.freeHalfAngleDeg < widest_.freeHalfAngleDeg)) commands_ = widest_;
    widest_ = StepCommands();
    current_.approachHalfAngleDeg = commands_.freeHalfAngleDeg;
    for (const PrimitiveCommand& c : commands_.commands) current_.commands.push_back(formatCommand(c));
    if (!commands_.ok) {  // still nothing to execute: look again after counting it as a failed step
        current_.noCommands = commands_.reason;
        lastExecutionFailed_ = true;
        lastFailure_ = commands_.reason;
        state_ = NEED_FRAME;
        return;
    }
    state_ = EXECUTE;
}

void ArmLoop::executed(const std::vector<PrimitiveResult>& results) {
    CV_Assert(state_ == EXECUTE);
    lastExecutionFailed_ = false;
    for (size_t i = 0; i < results.size(); ++i) {
        const PrimitiveResult& r = results[i];
        current_.results.push_back(r.ok ? "ok" : r.reason);
        current_.collision |= r.collision;
        // the approach is that of the step's first command (and of the lift that retreats along it)
        const bool onApproach =
            i == 0 || (i < commands_.commands.size() && commands_.commands[i].kind == PrimitiveCommand::LIFT);
        if (r.collision && onApproach && !commands_.commands.empty() && cv::norm(commands_.approach) > 0) {
            // the arm felt the collision on the approach: it is forbidden for this object from now on (a collision
            // of the transport says nothing about the approach)
            const PrimitiveCommand& first = commands_.commands.front();
            const std::string taken = first.kind == PrimitiveCommand::CUT ? first.other : first.object;
            cv::secperc::DirectionCone cone;
            cone.axis = cv::normalize(commands_.approach);
            cone.halfAngle = params_.learnedConeDeg * CV_PI / 180;
            learned_[taken].push_back(cone);
        }
        if (!r.ok && !lastExecutionFailed_) {
            lastExecutionFailed_ = true;
            lastFailure_ = r.reason;
        }
    }
    state_ = NEED_FRAME;
}

bool ArmLoop::acceptFeltContact(const cv::sec::Scene& predicted) {
    // the evidence for a contact the camera cannot see: the arm felt it (the push stopped on resistance before its
    // full travel: its result is ok) and nothing but the target lies on the perceived path ahead, within
    // feltContactGap; without both the contact is not believed
    if (params_.feltContactGap <= 0 || lastExecutionFailed_ || commands_.commands.size() != 1 ||
        current_.results.size() != 1 || current_.results[0] != "ok")
        return false;
    const PrimitiveCommand& push = commands_.commands.front();
    if (push.kind != PrimitiveCommand::PUSH) return false;
    const int main = seen_.scene.find(push.object), target = seen_.scene.find(push.other);
    if (main <= 0 || target <= 0 || main >= predicted.size() || target >= predicted.size() ||
        !seen_.objects[main].seen || !seen_.objects[target].seen ||
        predicted.sem.at(main, target) != cv::sec::REL_TOUCHING ||
        seen_.scene.sem.at(main, target) != cv::sec::REL_NOT_TOUCHING)
        return false;
    for (int i = 0; i < predicted.size(); ++i)  // any other difference: the contact may have been with something else
        for (int j = i + 1; j < predicted.size(); ++j)
            if ((i != std::min(main, target) || j != std::max(main, target)) &&
                seen_.scene.sem.at(i, j) != predicted.sem.at(i, j))
                return false;
    int first = -1;
    const double gap = pushPathGap(seen_, main, push.direction, params_.executor.pushPathWiden, &first);
    if (first != target || gap > params_.feltContactGap) return false;
    current_.feltGap = gap;
    seen_.scene.sem.set(main, target, cv::sec::REL_TOUCHING);
    return true;
}

void ArmLoop::observe() {
    const cv::sec::PlanStep step = monitor_->nextStep();
    const cv::sec::Scene predicted =
        cv::sec::simulateAction(monitor_->scene(), ontology_.actions()[step.action], step.roles);
    if (!lookFailed_ && seen_.scene.sem != predicted.sem) current_.contactFelt = acceptFeltContact(predicted);
    const bool unexpected = lookFailed_ || seen_.scene.sem != predicted.sem;
    const cv::sec::Scene& compared = seen_.scene.size() == predicted.size() ? predicted : monitor_->scene();
    // an unexpected observation after a step that reported no failure is looked at again before it is believed
    if (unexpected && !lastExecutionFailed_ && pendingLooks_ <= params_.relooks) return;
    if (lookFailed_) {
        fail("no usable frame after step " + std::to_string(current_.step) + ": " + lastLookError_);
        return;
    }
    current_.predicted = predicted.sem.rows();
    current_.perceived = seen_.scene.sem.rows();
    for (const cv::sec::Object& o : predicted.objects) current_.names.push_back(o.name);
    current_.looks = pendingLooks_;
    current_.degradedFrames = degradedPending_;
    degradedPending_ = 0;
    current_.perceptionMs = pendingPerceptionMs_;
    pendingLooks_ = 0;
    pendingPerceptionMs_ = 0;
    const std::string diff = differences(compared, seen_.scene.sem);
    const int64 t = cv::getTickCount();
    // a step whose created object is seen happened: its goal action is done even if something was moved
    // afterwards (someone took the cut cucumber off the board); the remaining goals are planned from what is seen
    const bool happened =
        unexpected && !lastExecutionFailed_ && createdObjectSeen(monitor_->scene(), predicted, seen_.scene);
    cv::sec::ExecutionMonitor::Status status = monitor_->observe(happened ? predicted.sem : seen_.scene.sem);
    if (happened) {
        cv::sec::Scene observed = predicted;
        observed.sem = seen_.scene.sem;
        const bool planned = monitor_->start(observed);
        status = !planned                         ? cv::sec::ExecutionMonitor::FAILED
                 : monitor_->plan().steps.empty() ? cv::sec::ExecutionMonitor::DONE
                                                  : cv::sec::ExecutionMonitor::REPLANNED;
    }
    current_.monitorMs = msSince(t);
    const int done = (int)cycles_.size() + 1;
    switch (status) {
        case cv::sec::ExecutionMonitor::DONE:
            current_.status = "done";
            break;
        case cv::sec::ExecutionMonitor::STEP_OK:
            current_.status = "as_predicted";
            break;
        case cv::sec::ExecutionMonitor::REPLANNED:
            current_.status = "replanned";
            break;
        default:
            current_.status = "failed";
            break;
    }
    current_.changedAfterwards = happened;
    cycles_.push_back(current_);
    if (status == cv::sec::ExecutionMonitor::STEP_OK || happened) failures_ = 0;
    if (status == cv::sec::ExecutionMonitor::REPLANNED || status == cv::sec::ExecutionMonitor::FAILED) {
        failures_ += !happened;
        const std::string why = (lastExecutionFailed_ ? "step failed: " + lastFailure_ + "; " : std::string()) +
                                (happened ? "it happened (its new object is seen), then " : "") + "observed " +
                                (diff.empty() ? "no change" : diff);
        plans_.push_back({done, monitor_->scene(), monitor_->plan(), why});
        lastCause_ = current_.action + ": " + why;
    }
    lastExecutionFailed_ = false;
    if (status == cv::sec::ExecutionMonitor::DONE) {
        state_ = DONE;
        return;
    }
    if (status == cv::sec::ExecutionMonitor::FAILED) {
        const std::string unseen = unseenGoalObjects(monitor_->scene(), goals_, nullptr);
        fail("ask the human: no plan from the scene observed after step " + std::to_string(done) + " (" + lastCause_ +
             ")" + (unseen.empty() ? "" : ": " + unseen));
        return;
    }
    if (failures_ >= params_.maxFailures) {
        fail("ask the human: " + std::to_string(failures_) +
             " steps in a row did not end as predicted (last: " + lastCause_ + ")");
        return;
    }
    prepareStep();
}

}  // namespace arm
}  // namespace rv
