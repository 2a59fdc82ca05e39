// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The simulated closed loop (see simulation.hpp).
#include "arm/simulation.hpp"

#include "arm/fault_injector.hpp"

#include <opencv2/secperc/renderer.hpp>

namespace rv {
namespace arm {

namespace {

class Simulation {
public:
    Simulation(const ArmTask& task, const cv::sec::Ontology& ontology, const cv::sec::SymbolicRules& rules,
               const LoopParams& params, const FaultPlan& faults, const SimulationOptions& options)
        : world_(task.scene, ArmWorldParams(), task.properties, task.pieceColours),
          loop_(ontology, rules, objectModels(task), task.goal, task.symbolic, params),
          options_(options),
          frameTimeout_(params.frameTimeout),
          faults_(world_, faults, options.seed, [this](const Fault& f) { fired(f); }) {
        CV_CheckGE(options.view, 0, "runSimulation: options.view");
        CV_CheckLT(options.view, 10, "runSimulation: options.view");
        view_ = cv::secperc::frontView(options.view);
    }

    SimulationResult run() {
        while (loop_.state() == ArmLoop::NEED_FRAME || loop_.state() == ArmLoop::EXECUTE) {
            if (loop_.state() == ArmLoop::NEED_FRAME)
                look();
            else
                execute();
        }
        result_.state = loop_.state();
        result_.reason = loop_.reason();
        result_.cycles = loop_.cycles();
        result_.plans = loop_.plans();
        result_.startMs = loop_.startMs();
        result_.frameCycleMs = loop_.frameCycleMs();
        result_.frameCpuMs = loop_.frameCpuMs();
        result_.framePerception = loop_.framePerception();
        result_.truth = world_.trueSecScene();
        if (!loop_.plans().empty() && loop_.state() == ArmLoop::DONE) {
            result_.believed = loop_.believed();
            result_.goalReached = result_.truth.sem == result_.believed.sem;
        }
        for (const CycleRecord& c : result_.cycles) result_.collisions += c.collision;
        result_.events.push_back(loop_.state() == ArmLoop::DONE
                                     ? std::string("done: ") + (result_.goalReached
                                                                    ? "goal reached"
                                                                    : "the true scene differs from the believed one")
                                     : "stopped: " + loop_.reason());
        return std::move(result_);
    }

private:
    void look() {
        if (faults_.disconnected(executed_)) {  // no frame comes: the loop waits frameTimeout (simulated time)
            loop_.sensorLost(frameTimeout_);
            return;
        }
        cv::secperc::DepthNoise normal;
        normal.enabled = options_.noise;
        const cv::secperc::DepthNoise noise = faults_.frameNoise(executed_, normal);
        const cv::secperc::RenderedFrame r =
            cv::secperc::renderFrame(world_.scene().primitives(), view_, noise, options_.seed * 7919 + result_.frames);
        ++result_.frames;
        const size_t before = loop_.cycles().size();
        const bool starting = loop_.plans().empty();
        loop_.feed(frameOf(r, view_.camera), view_);
        const Perception& p = loop_.lastPerception();
        if (!loop_.setAside().empty()) {
            event("frame " + std::to_string(result_.frames) + ": " + loop_.setAside());
            return;
        }
        if (starting || loop_.cycles().size() != before) {
            std::string line =
                "frame " + std::to_string(result_.frames) + ": perceived " + std::to_string(p.milliseconds) + " ms";
            if (!loop_.cycles().empty() && !starting)
                line += ", step " + std::to_string(loop_.cycles().back().step) + " " + loop_.cycles().back().status +
                        (loop_.cycles().back().changedAfterwards ? " (it happened, then something changed)" : "") +
                        (loop_.cycles().back().contactFelt
                             ? cv::format(" (the hidden contact accepted: felt, the target %.1f mm ahead)",
                                          1000 * loop_.cycles().back().feltGap)
                             : std::string());
            event(line);
            if (!loop_.plans().empty() && (starting || loop_.plans().back().afterStep == (int)loop_.cycles().size()))
                event("plan (" + loop_.plans().back().why +
                      "): " + std::to_string(loop_.plans().back().plan.steps.size()) + " steps");
            if (options_.keyframes && !p.labels.empty())
                result_.keyframes.push_back({(int)loop_.cycles().size(), r.colour, p.labels, namesOf(p.scene)});
        }
    }

    static std::vector<std::string> namesOf(const cv::sec::Scene& s) {
        std::vector<std::string> n;
        for (const cv::sec::Object& o : s.objects) n.push_back(o.name);
        return n;
    }

    void execute() {
        const int step = ++executed_;
        const std::vector<PrimitiveResult> results =
            faults_.execute(step, loop_.commands().commands, [&](const PrimitiveCommand& c, const PrimitiveResult& r) {
                const std::string touched = c.kind == PrimitiveCommand::PUSH && r.ok && r.object >= 0
                                                ? " (stopped touching " + world_.scene().objects[r.object].name + ")"
                                                : "";
                event("step " + std::to_string(step) + ": " + formatCommand(c) + ": " + (r.ok ? "ok" : r.reason) +
                      touched);
            });
        loop_.executed(results);
    }

    void fired(const Fault& f) {
        ++result_.faultsFired;
        loop_.noteFault(describeFault(f));
        event("fault " + describeFault(f));
    }

    void event(const std::string& line) { result_.events.push_back(line); }

    ArmWorld world_;
    ArmLoop loop_;
    SimulationOptions options_;
    double frameTimeout_;
    cv::secperc::RenderView view_;
    SimulationResult result_;
    FaultInjector faults_;  // after world_, loop_ and result_: it reports to them while it is constructed
    int executed_ = 0;
};

}  // namespace

SimulationResult runSimulation(const ArmTask& task, const cv::sec::Ontology& ontology,
                               const cv::sec::SymbolicRules& rules, const LoopParams& params, const FaultPlan& faults,
                               const SimulationOptions& options) {
    return Simulation(task, ontology, rules, params, faults, options).run();
}

}  // namespace arm
}  // namespace rv
