// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The simulated closed loop (see simulation.hpp).
#include "arm/simulation.hpp"

#include <opencv2/secperc/renderer.hpp>

namespace rv {
namespace arm {

namespace {

/** A random place on the table at least 4 cm from every other object (for a DISPLACE fault without one). */
cv::Vec2d randomFreePlace(const ArmWorld& world, int object, cv::RNG& rng) {
    const cv::secperc::TabletopScene& s = world.scene();
    const double r = footprintRadius(s.objects[object].solid);
    for (int attempt = 0; attempt < 500; ++attempt) {
        const cv::Vec2d c(rng.uniform(-0.3, 0.3), rng.uniform(-0.15, 0.2));
        bool free = true;
        for (int i = 1; i < (int)s.objects.size() && free; ++i) {
            const cv::secperc::SceneObject& o = s.objects[i];
            if (i == object || o.hand || !o.solid.visible) continue;
            free = std::hypot(o.solid.centre[0] - c[0], o.solid.centre[1] - c[1]) > r + footprintRadius(o.solid) + 0.04;
        }
        if (free) return c;
    }
    const cv::Vec3d c = s.objects[object].solid.centre;
    return cv::Vec2d(c[0], c[1]);
}

/** A visible object that is neither the support nor the hand, at random. */
int randomObject(const ArmWorld& world, cv::RNG& rng) {
    std::vector<int> candidates;
    for (int i = 1; i < (int)world.scene().objects.size(); ++i)
        if (!world.scene().objects[i].hand && world.scene().objects[i].solid.visible) candidates.push_back(i);
    return candidates[rng.uniform(0, (int)candidates.size())];
}

class Simulation {
public:
    Simulation(const ArmTask& task, const cv::sec::Ontology& ontology, const cv::sec::SymbolicRules& rules,
               const LoopParams& params, const FaultPlan& faults, const SimulationOptions& options)
        : world_(task.scene, ArmWorldParams(), task.properties, task.pieceColours),
          loop_(ontology, rules, objectModels(task), task.goal, task.symbolic, params),
          faults_(faults),
          options_(options),
          frameTimeout_(params.frameTimeout),
          rng_(options.seed * 6364136223846793005ULL + 1) {
        CV_CheckGE(options.view, 0, "runSimulation: options.view");
        CV_CheckLT(options.view, 10, "runSimulation: options.view");
        view_ = cv::secperc::frontView(options.view);
        for (const Fault& f : faults_.faults)
            if (f.kind == Fault::MISSING) {
                world_.remove(world_.require(f.object));
                result_.events.push_back("fault " + describeFault(f));
                ++result_.faultsFired;
            }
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
        if (disconnected()) return;
        cv::secperc::DepthNoise noise;
        noise.enabled = options_.noise;
        for (const Fault& f : faults_.at(Fault::NOISE, executed_))
            if (!noiseFired_[executed_]) {
                noise = heavyNoise();
                noiseFired_[executed_] = true;
                event("fault " + describeFault(f));
                ++result_.faultsFired;
                if (!loop_.plans().empty()) loop_.noteFault(describeFault(f));
            }
        const cv::secperc::RenderedFrame r =
            cv::secperc::renderFrame(world_.scene().primitives(), view_, noise, options_.seed * 7919 + result_.frames);
        ++result_.frames;
        const size_t before = loop_.cycles().size();
        const bool starting = loop_.plans().empty();
        loop_.feed(frameOf(r, view_.camera), view_);
        const Perception& p = loop_.lastPerception();
        if (starting || loop_.cycles().size() != before) {
            std::string line =
                "frame " + std::to_string(result_.frames) + ": perceived " + std::to_string(p.milliseconds) + " ms";
            if (!loop_.cycles().empty() && !starting)
                line += ", step " + std::to_string(loop_.cycles().back().step) + " " + loop_.cycles().back().status;
            event(line);
            if (!loop_.plans().empty() && (starting || loop_.plans().back().afterStep == (int)loop_.cycles().size()))
                event("plan (" + loop_.plans().back().why +
                      "): " + std::to_string(loop_.plans().back().plan.steps.size()) + " steps");
            if (options_.keyframes && !p.labels.empty())
                result_.keyframes.push_back({(int)loop_.cycles().size(), r.colour, p.labels, namesOf(p.scene)});
        }
    }

    /** A DISCONNECT fault from this step on: no frame comes, the loop waits frameTimeout and stops (simulated
    time: nothing sleeps). */
    bool disconnected() {
        for (const Fault& f : faults_.faults)
            if (f.kind == Fault::DISCONNECT && f.step <= executed_) {
                fired(f);
                loop_.sensorLost(frameTimeout_);
                return true;
            }
        return false;
    }

    static std::vector<std::string> namesOf(const cv::sec::Scene& s) {
        std::vector<std::string> n;
        for (const cv::sec::Object& o : s.objects) n.push_back(o.name);
        return n;
    }

    void execute() {
        ++executed_;
        const int step = executed_;
        for (const Fault& f : faults_.at(Fault::SLIP, step)) {
            world_.slipNextGrasp();
            fired(f);
        }
        std::vector<PrimitiveResult> results;
        for (const PrimitiveCommand& c : loop_.commands().commands) {
            if (c.kind == PrimitiveCommand::MOVE && world_.holding() >= 0 && !faults_.at(Fault::DROP, step).empty()) {
                // half way the object falls: the gripper feels it, so the next primitive reports it
                const cv::Vec3d from = world_.scene().objects[world_.holding()].solid.centre;
                world_.move(0.5 * (from + c.target));
                world_.dropHeld();
                fired(faults_.at(Fault::DROP, step).front());
                results.push_back(PrimitiveResult::failure("the object fell from the gripper while it was carried"));
                break;
            }
            const PrimitiveResult r = executeCommand(world_, c);
            results.push_back(r);
            const std::string touched = c.kind == PrimitiveCommand::PUSH && r.ok && r.object >= 0
                                            ? " (stopped touching " + world_.scene().objects[r.object].name + ")"
                                            : "";
            event("step " + std::to_string(step) + ": " + formatCommand(c) + ": " + (r.ok ? "ok" : r.reason) + touched);
            if (!r.ok) break;
        }
        for (Fault f : faults_.at(Fault::DISPLACE, step)) {
            const int object = f.object.empty() ? randomObject(world_, rng_) : world_.require(f.object);
            f.object = world_.scene().objects[object].name;
            if (!f.hasPlace) {
                f.place = randomFreePlace(world_, object, rng_);
                f.hasPlace = true;
            }
            world_.displace(object, f.place);
            fired(f);
        }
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
    FaultPlan faults_;
    SimulationOptions options_;
    double frameTimeout_;
    cv::RNG rng_;
    cv::secperc::RenderView view_;
    SimulationResult result_;
    std::map<int, bool> noiseFired_;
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
