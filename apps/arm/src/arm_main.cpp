// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// arm: the manipulation robot of thesis 3.1 / 3.4.3 (issue #14) on the simulated tabletop.
//   arm --simulate (--scenario 1..4 | --scene FILE [--goal GOAL]) --out DIR [--goal GOAL] [--symbolic]
//       [--seed S] [--placement P] [--view V] [--faults FILE] [--no-reasoning] [--no-noise]
//       [--ontology FILE] [--rules FILE] [--force] [--quiet]
// Exit codes: 0 the goal was reached, 1 the arm stopped and asks the human (reason on stderr), 2 bad input.
#include "arm/report.hpp"
#include "arm/simulation.hpp"
#include "robovision/apps/output_folder.hpp"
#include "robovision/cli.hpp"

#include <iostream>

using namespace rv::arm;
using rv::cli::BadInput;

namespace {

const char* kProgram = "arm";

const char* kUsage =
    "usage: arm --simulate (--scenario 1..4 | --scene FILE [--goal GOAL]) --out DIR [options]\n"
    "Runs the closed loop perceive -> SEC -> plan -> execute -> monitor -> replan on the simulated tabletop.\n"
    "Exit codes: 0 goal reached, 1 stopped (the reason, 'ask the human: ...', on stderr), 2 bad input.";

std::vector<rv::cli::Option> options() {
    return {
        {"--simulate", false, "run in the simulated world (the only mode without ROS)"},
        {"--scenario", true, "thesis 3.3.3 scenario 1..4 (data/apps/arm/scenarioN.yml)"},
        {"--scene", true, "world file (YAML, see apps/arm/README.md)"},
        {"--goal", true, "goal '<action> <main> [<secondary>]' (default: the world file's)"},
        {"--symbolic", false, "plan through the symbolic layer (default: the world file's 'symbolic')"},
        {"--seed", true, "sensor noise seed (default 0)"},
        {"--placement", true, "random placement of the objects with this seed (default: as in the file)"},
        {"--view", true, "camera: front view 0..9 (default 0)"},
        {"--faults", true, "fault file (YAML, see apps/arm/README.md)"},
        {"--no-reasoning", false, "approach from the robot's side instead of the geometric reasoning"},
        {"--no-noise", false, "exact depth (no sensor noise)"},
        {"--frame-timeout", true,
         "seconds without an RGB-D frame before the arm stops (default 2; a disconnect fault)"},
        {"--ontology", true, "action ontology (default data/sec/ontology.yml)"},
        {"--rules", true, "symbolic rules (default data/sec/rules.yml)"},
        {"--out", true, "output folder (created; must be empty unless --force)"},
        {"--force", false, "write into a non-empty output folder"},
        {"--quiet", false, "no summary on stdout"},
    };
}

ArmTask readTask(const rv::cli::Args& a) {
    if (a.has("--scenario") == a.has("--scene")) throw BadInput{"give exactly one of --scenario N and --scene FILE"};
    ArmTask task = a.has("--scenario") ? scenarioTask((int)a.integer("--scenario", 1, 1, 4), RV_ARM_DATA_DIR)
                                       : loadArmTask(rv::cli::requireFile("--scene", a.str("--scene")).string());
    if (a.has("--goal")) task.goal = a.required("--goal");
    if (task.goal.empty()) throw BadInput{"the world file has no goal: give --goal '<action> <main> [<secondary>]'"};
    if (a.flag("--symbolic")) task.symbolic = true;
    if (a.has("--placement")) task = randomPlacement(task, (uint64)a.integer("--placement", 0, 0, 1000000000L));
    return task;
}

void writeOutputs(const rv::apps::OutputFolder& out, const SimulationResult& run, const ArmTask& task,
                  const cv::sec::Ontology& ontology, const std::string& command) {
    out.writeText("plans.json", plansJson(run, ontology));
    out.writeText("steps.json", stepsJson(run));
    out.writeText("summary.json", summaryJson(run, task.goal, command));
    out.writeText("events.log", eventLog(run));
    out.writeImage("timeline.png", drawTimeline(run));
    for (const Keyframe& k : run.keyframes)
        out.writeImage(cv::format("keyframe_%02d.png", k.afterStep), drawKeyframe(k));
}

int run(int argc, char** argv) {
    const rv::cli::Args a(argc, argv, options(), kUsage);
    if (a.helpRequested()) {
        std::cout << a.helpText(kProgram);
        return 0;
    }
    if (!a.flag("--simulate")) throw BadInput{"give --simulate (the simulated world is the only mode without ROS)"};
    const ArmTask task = readTask(a);
    const std::string ontologyFile = a.str("--ontology", std::string(RV_SEC_DATA_DIR) + "/ontology.yml");
    const std::string rulesFile = a.str("--rules", std::string(RV_SEC_DATA_DIR) + "/rules.yml");
    const cv::sec::Ontology ontology =
        cv::sec::Ontology::load(rv::cli::requireFile("--ontology", ontologyFile).string());
    const cv::sec::SymbolicRules rules =
        cv::sec::SymbolicRules::load(rv::cli::requireFile("--rules", rulesFile).string());
    const FaultPlan faults = a.has("--faults")
                                 ? FaultPlan::load(rv::cli::requireFile("--faults", a.str("--faults")).string(), task)
                                 : FaultPlan();
    LoopParams params;
    params.executor.reasoning = !a.flag("--no-reasoning");
    params.frameTimeout = a.real("--frame-timeout", params.frameTimeout, 0.1, 3600);
    SimulationOptions sim;
    sim.view = (int)a.integer("--view", 0, 0, 9);
    sim.seed = (uint64)a.integer("--seed", 0, 0, 1000000000L);
    sim.noise = !a.flag("--no-noise");
    std::vector<std::string> inputs{ontologyFile, rulesFile};
    for (const char* key : {"--scene", "--faults"})
        if (a.has(key)) inputs.push_back(a.str(key));
    ArmLoop check(ontology, rules, objectModels(task), task.goal, task.symbolic, params);  // bad goal: exit 2 now
    const rv::apps::OutputFolder out("--out", a.required("--out"), a.flag("--force"), inputs);
    const SimulationResult result = runSimulation(task, ontology, rules, params, faults, sim);
    writeOutputs(out, result, task, ontology, a.commandLine());
    if (!a.flag("--quiet")) {
        std::cout << task.name << ": " << task.goal << "\n";
        for (const CycleRecord& c : result.cycles)
            std::cout << "  step " << c.step << ": " << c.action << " -> " << c.status
                      << (c.collision ? " (collision)" : "") << "\n";
        std::cout << (result.goalReached ? "goal reached" : "goal not reached") << ", "
                  << result.plans.size() - (result.plans.empty() ? 0 : 1) << " replans, " << result.collisions
                  << " collisions, outputs in " << out.folder() << "\n";
    }
    if (result.state != ArmLoop::DONE) {
        std::cerr << kProgram << ": stopped: " << result.reason << "\n";
        return rv::cli::kNoResult;
    }
    if (!result.goalReached) {
        std::cerr << kProgram << ": the loop ended but the world's true relations differ from the believed ones\n";
        return rv::cli::kNoResult;
    }
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain(kProgram, [&] { return run(argc, argv); });
}
