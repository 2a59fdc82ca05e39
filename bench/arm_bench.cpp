// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// arm_bench: the goal table of issue #14 for the arm app (apps/arm/README.md).
//   arm_bench [--runs N] [--seed S] [--scenarios 1,2,3,4] [--failures] [--faults-only] [--events]
// Per scenario and run r = S .. S+N-1: random placement r, front view r mod 10, noise seed r; three variants:
// no fault with the geometric reasoning, one random fault (drop / displace / slip / noise) with it, no fault
// without it (naive approach from the robot's side). Prints Markdown tables with the command and the machine.
// --faults-only runs the fault variant alone (for tuning; the other columns stay empty), --events prints the
// event log of every run that did not reach the goal (and of every fault run that collided) to stderr.
#include "arm/report.hpp"
#include "arm/simulation.hpp"
#include "bench_machine.hpp"
#include "robovision/cli.hpp"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <thread>

using namespace rv::arm;

namespace {

/** Where step cycle @p i of @p r (cycleTimes) went: the first perception and plan (step 1), the perception of the
    step's looks, the monitor. */
std::string stepCycleParts(const SimulationResult& r, size_t i, uint64 seed) {
    const CycleRecord& c = r.cycles[i];
    return cv::format("seed %llu step %zu: %s%d looks %.1f + monitor %.2f", (unsigned long long)seed, i + 1,
                      i == 0 ? cv::format("first perception(s) and plan %.1f + ", r.startMs).c_str() : "", c.looks,
                      c.perceptionMs, c.monitorMs);
}

struct Tally {
    int runs = 0, reached = 0, thesisPlan = 0, collisionRuns = 0, collisions = 0;
    std::vector<double> cycleMs, frameCycleMs, frameCpuMs, perceptionMs, monitorMs, reasoningMs;
    std::vector<std::string> cycleParts;  //!< per step cycle: where its time went (stepCycleParts)
    std::vector<cv::secperc::StepTiming> framePerception;
    std::map<std::string, std::pair<int, int>> byFault;  // kind -> (reached, runs)
    std::vector<std::string> failures;

    void add(const SimulationResult& r, bool asThesis, uint64 seed) {
        ++runs;
        reached += r.goalReached;
        thesisPlan += asThesis;
        collisions += r.collisions;
        collisionRuns += r.collisions > 0;
        const std::vector<double> steps = cycleTimes(r);
        for (size_t i = 0; i < steps.size(); ++i) {
            cycleMs.push_back(steps[i]);
            cycleParts.push_back(stepCycleParts(r, i, seed));
        }
        frameCycleMs.insert(frameCycleMs.end(), r.frameCycleMs.begin(), r.frameCycleMs.end());
        frameCpuMs.insert(frameCpuMs.end(), r.frameCpuMs.begin(), r.frameCpuMs.end());
        framePerception.insert(framePerception.end(), r.framePerception.begin(), r.framePerception.end());
        for (const CycleRecord& c : r.cycles) {
            perceptionMs.push_back(c.perceptionMs);
            monitorMs.push_back(c.monitorMs);
            reasoningMs.push_back(c.reasoningMs);
        }
    }
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double maximum(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

/** "wall / CPU ms: plane, segmentation, tracking, relations" of the frame cycle @p i of @p t. */
std::string frameBreakdown(const Tally& t, size_t i) {
    const cv::secperc::StepTiming& p = t.framePerception[i];
    return cv::format("%.1f / %.1f (%.1f, %.1f, %.1f, %.1f)", t.frameCycleMs[i], t.frameCpuMs[i], p.plane,
                      p.segmentation, p.tracking, p.relations);
}

size_t argmax(const std::vector<double>& v) { return std::max_element(v.begin(), v.end()) - v.begin(); }

std::string percent(int a, int b) { return b == 0 ? "-" : cv::format("%.1f %% (%d/%d)", 100.0 * a / b, a, b); }

/** A run; an exception (a defect: it should not happen) is reported as a failed run with its message. */
SimulationResult runOnce(const ArmTask& task, const cv::sec::Ontology& ontology, const cv::sec::SymbolicRules& rules,
                         const LoopParams& params, const FaultPlan& faults, const SimulationOptions& sim) {
    try {
        return runSimulation(task, ontology, rules, params, faults, sim);
    } catch (const cv::Exception& e) {
        SimulationResult r;
        r.reason = "exception: " + e.err;
        r.faultsFired = (int)faults.faults.size();  // counted as a failed run, not as a fault that did not fire
        return r;
    }
}

std::string failureLine(int scenario, uint64 seed, const char* variant, const SimulationResult& r) {
    std::string why = r.state == ArmLoop::DONE ? "done, but the true scene differs from the believed one" : r.reason;
    if (why.size() > 220) why = why.substr(0, 217) + "...";
    return cv::format("| %d | %llu | %s | %s |", scenario, (unsigned long long)seed, variant, why.c_str());
}

int run(int argc, char** argv) {
    std::vector<std::string> failures;
    std::vector<std::string> rows, timeRows, worstRows, slowestSteps;
    const rv::cli::Args a(
        argc, argv,
        {{"--runs", true, "runs per scenario (default 40)"},
         {"--seed", true, "first seed (default 100; the loop was tuned on seeds 0-9)"},
         {"--scenarios", true, "comma-separated list (default 1,2,3,4)"},
         {"--failures", false, "also list every failed run with its reason"},
         {"--faults-only", false, "run only the one-fault variant (tuning)"},
         {"--events", false, "print the event log of every failed or colliding fault run to stderr"}});
    if (a.helpRequested()) {
        std::cout << a.helpText("arm_bench");
        return 0;
    }
    const int runs = (int)a.integer("--runs", 40, 1, 10000);
    const uint64 first = (uint64)a.integer("--seed", 100, 0, 1000000000L);
    const std::vector<long> scenarios = a.integerList("--scenarios", {1, 2, 3, 4}, 1, 4);
    const bool faultsOnly = a.flag("--faults-only"), events = a.flag("--events");
    auto showEvents = [&](const std::string& line, const SimulationResult& r) {
        if (!events) return;
        std::cerr << line << "\n";
        for (const std::string& e : r.events) std::cerr << "    " << e << "\n";
    };
    auto failed = [&](const std::string& line, const SimulationResult& r) {
        failures.push_back(line);
        showEvents(line, r);
    };
    const cv::sec::Ontology ontology = cv::sec::Ontology::load(std::string(RV_SEC_DATA_DIR) + "/ontology.yml");
    const cv::sec::SymbolicRules rules = cv::sec::SymbolicRules::load(std::string(RV_SEC_DATA_DIR) + "/rules.yml");

    for (long n : scenarios) {
        const ArmTask base = scenarioTask((int)n, RV_ARM_DATA_DIR);
        Tally clean, faulty, naive;
        std::map<std::string, int> notFired;
        for (uint64 seed = first; seed < first + (uint64)runs; ++seed) {
            const ArmTask task = randomPlacement(base, seed);
            SimulationOptions sim;
            sim.view = (int)(seed % 10);
            sim.seed = seed;
            sim.keyframes = false;
            LoopParams params;
            // the plan the thesis gives: planned on the true initial scene (independent of the perception)
            const cv::sec::Scene truth = ArmWorld(task.scene, ArmWorldParams(), task.properties).trueSecScene();
            const cv::sec::Goal goal = cv::sec::parseGoal(task.goal, truth, ontology);
            std::vector<cv::sec::Goal> goals{goal};
            std::string why;
            if (task.symbolic) rules.expand(truth, ontology, goal, goals, why);
            const cv::sec::PlanResult thesis = cv::sec::planSequence(truth, ontology, goals);
            const std::vector<std::string> thesisSteps = cv::sec::formatPlan(truth, ontology, thesis.plans.at(0));
            auto asThesis = [&](const SimulationResult& r) {
                return !r.plans.empty() &&
                       cv::sec::formatPlan(r.plans[0].scene, ontology, r.plans[0].plan) == thesisSteps;
            };

            SimulationResult c, w;
            if (!faultsOnly) {
                c = runOnce(task, ontology, rules, params, FaultPlan(), sim);
                clean.add(c, asThesis(c), seed);
                if (!c.goalReached) failed(failureLine((int)n, seed, "no fault", c), c);
            }

            const FaultPlan fault = FaultPlan::random(seed, (int)thesis.plans[0].steps.size());
            const SimulationResult f = runOnce(task, ontology, rules, params, fault, sim);
            if (f.faultsFired == 0) {
                ++notFired[faultName(fault.faults[0].kind)];  // a drop in a pour / cut macro: nothing is carried
            } else {
                faulty.add(f, asThesis(f), seed);
                auto& k = faulty.byFault[faultName(fault.faults[0].kind)];
                k.first += f.goalReached;
                ++k.second;
            }
            const std::string faultLine =
                failureLine((int)n, seed, ("fault " + describeFault(fault.faults[0])).c_str(), f);
            if (f.faultsFired > 0 && !f.goalReached) failed(faultLine, f);
            if (f.goalReached && f.collisions > 0) showEvents(faultLine + " (reached, collided)", f);

            if (!faultsOnly) {
                params.executor.reasoning = false;
                w = runOnce(task, ontology, rules, params, FaultPlan(), sim);
                naive.add(w, asThesis(w), seed);
                if (!w.goalReached) failed(failureLine((int)n, seed, "no reasoning", w), w);
            }
            std::fprintf(stderr, "scenario %ld seed %llu: reached %d %d %d, collisions %d %d %d\n", n,
                         (unsigned long long)seed, c.goalReached, f.goalReached, w.goalReached, c.collisions,
                         f.collisions, w.collisions);
        }
        std::string kinds;
        for (const auto& k : faulty.byFault)
            kinds += (kinds.empty() ? "" : ", ") + k.first + " " + std::to_string(k.second.first) + "/" +
                     std::to_string(k.second.second);
        for (const auto& k : notFired)
            kinds += (kinds.empty() ? "" : ", ") + k.first + " did not fire " + std::to_string(k.second);
        rows.push_back(cv::format("| %ld | %d | %s | %s | %s | %s | %d (%d runs) | %s | %d (%d runs) |", n, clean.runs,
                                  percent(clean.reached, clean.runs).c_str(),
                                  percent(clean.thesisPlan, clean.runs).c_str(),
                                  percent(faulty.reached, faulty.runs).c_str(), kinds.c_str(),
                                  clean.collisions + faulty.collisions, clean.collisionRuns + faulty.collisionRuns,
                                  percent(naive.reached, naive.runs).c_str(), naive.collisions, naive.collisionRuns));
        timeRows.push_back(
            cv::format("| %ld | %zu | %.1f | %.1f | %zu | %.1f | %.1f | %.1f | %.1f | %.2f | %.1f | %.1f |", n,
                       clean.cycleMs.size(), median(clean.cycleMs), maximum(clean.cycleMs), clean.frameCycleMs.size(),
                       median(clean.frameCycleMs), maximum(clean.frameCycleMs), median(clean.perceptionMs),
                       maximum(clean.perceptionMs), median(clean.monitorMs), median(clean.reasoningMs),
                       maximum(clean.reasoningMs)));
        if (!clean.cycleMs.empty()) {
            const size_t i = argmax(clean.cycleMs);
            slowestSteps.push_back(cv::format("| %ld | %.1f | %s |", n, clean.cycleMs[i], clean.cycleParts[i].c_str()));
        }
        if (!clean.frameCycleMs.empty())
            worstRows.push_back(cv::format("| %ld | %.1f | %.1f | %.1f | %s | %s |", n, median(clean.frameCpuMs),
                                           maximum(clean.frameCpuMs), median(clean.frameCycleMs),
                                           frameBreakdown(clean, argmax(clean.frameCycleMs)).c_str(),
                                           frameBreakdown(clean, argmax(clean.frameCpuMs)).c_str()));
    }
    std::cout << "Machine: nproc " << std::thread::hardware_concurrency() << ", CPU " << cpuModel() << ", OpenCV "
              << CV_VERSION << ", cv::getNumThreads() " << cv::getNumThreads() << "\n";
    std::cout << "Command: " << a.commandLine() << "\n\n";
    std::cout << "Seeds " << first << "-" << first + runs - 1 << " (placement seed, view seed mod 10, noise seed); "
              << "the loop's parameters were tuned on seeds 0-9.\n\n";
    std::cout << "| scenario | runs | goal reached, no fault | initial plan = thesis plan | goal reached, one fault "
                 "(runs where it fired) | "
                 "by fault (reached/runs) | collisions with reasoning (all runs) | goal reached, no reasoning | "
                 "collisions, no reasoning |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& r : rows) std::cout << r << "\n";
    std::cout
        << "\nPer cycle (runs without fault, reasoning on; cycle = perception of all looks + monitor/replanning, "
           "the first cycle also the first perception and plan; frame cycle = one iteration of Fig. 3.11: the "
           "perception of one frame + the first plan or the monitor's comparison / replanning, without the next "
           "step's primitives and reasoning), milliseconds:\n\n"
           "| scenario | step cycles | step cycle median | step cycle max | frame cycles | frame cycle median | frame "
           "cycle max | perception median | perception max | monitor median | reasoning median | reasoning max "
           "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& r : timeRows) std::cout << r << "\n";
    std::cout << "\nFrame cycles, wall and process CPU time (all threads; it does not grow with the load of other "
                 "processes), ms; the slowest frame by wall and by CPU time with its perception steps (wall ms: "
                 "support plane, supervoxels + LCCP, segment statistics + tracking, relations):\n\n"
                 "| scenario | CPU median | CPU max | wall median | slowest by wall: wall / CPU (plane, segmentation, "
                 "tracking, relations) | slowest by CPU: the same |\n|---|---|---|---|---|---|\n";
    for (const std::string& r : worstRows) std::cout << r << "\n";
    std::cout
        << "\nThe slowest step cycle of each scenario (runs without fault), ms:\n\n| scenario | step cycle | where "
           "it went |\n|---|---|---|\n";
    for (const std::string& r : slowestSteps) std::cout << r << "\n";
    if (a.flag("--failures") && !failures.empty()) {
        std::cout << "\n| scenario | seed | variant | why the goal was not reached |\n|---|---|---|---|\n";
        for (const std::string& f : failures) std::cout << f << "\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("arm_bench", [&] { return run(argc, argv); });
}
