// Planner benchmark (issue 3 "Speed"): generated cluttered scenes with towers (makeClutteredScene), task
// "pick_and_place board plate". Prints Markdown tables: best-first search vs objects and plan length, and the
// full thesis tree (listAll) on small scenes. Run: sec_bench_planner [ontology.yml]
#include <opencv2/sec.hpp>
#include "bench_util.hpp"

#include <sys/resource.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

using namespace cv::sec;

namespace {

using sec_bench::cpuModel;

long peakRssKb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

struct Measured {
    PlanResult result;
    double medianMs;
};

Measured measure(const Scene& scene, const Ontology& ontology, const Goal& goal, const PlannerOptions& options,
                 int repeats) {
    std::vector<double> times;
    Measured m;
    for (int r = 0; r < repeats; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        m.result = planSec(scene, ontology, goal, options);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    m.medianMs = times[times.size() / 2];
    return m;
}

void row(int objects, int piled, const Ontology& ontology, const PlannerOptions& options, int repeats) {
    Scene scene = makeClutteredScene(objects, piled);
    Goal goal = parseGoal("pick_and_place board plate", scene, ontology);
    Measured m = measure(scene, ontology, goal, options, repeats);
    const PlanResult& r = m.result;
    std::printf("| %d | %d | %s | %zu | %zu | %.3f | %s |\n", objects, piled + 1,
                r.found() ? std::to_string(r.plans.front().steps.size()).c_str() : "none", r.expandedNodes,
                r.storedNodes, m.medianMs, r.budgetExhausted ? "budget exhausted" : "");
}

}  // namespace

int main(int argc, char** argv) {
    std::string ontologyPath = argc > 1 ? argv[1] : std::string(SEC_DEFAULT_DATA_DIR) + "/ontology.yml";
    Ontology ontology = Ontology::load(ontologyPath);
    std::printf("Machine: nproc %ld, CPU %s, OpenCV %s\n", sysconf(_SC_NPROCESSORS_ONLN), cpuModel().c_str(),
                CV_VERSION);
    std::printf("Command: %s %s\n\n", argv[0], ontologyPath.c_str());

    PlannerOptions best;
    best.maxLength = 8;
    std::printf(
        "Best-first planner (default mode), task `pick_and_place board plate`, median of 5 runs.\n"
        "Memory: a stored node keeps its relation changes against the start scene (a few dozen bytes per\n"
        "step), not a SEM; the peak RSS of the process is printed at the end.\n\n");
    std::printf("| objects | plan length (goal) | plan found | expanded nodes | stored nodes | time ms | note |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int objects : {8, 12, 16, 20, 24, 32, 48}) row(objects, 4, ontology, best, 5);
    for (int piled : {0, 1, 2, 3, 5, 6, 7}) row(20, piled, ontology, best, 5);

    PlannerOptions all;
    all.listAll = true;
    all.maxNodes = 2000000;  // larger than the default: show the full trees
    std::printf(
        "\nFull thesis tree (`--all`: every loop-free branch up to the maximum length), budget %zu stored nodes,"
        " 1 run.\n\n",
        all.maxNodes);
    std::printf("| objects | max length | plans listed | expanded nodes | stored nodes | time ms | note |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int objects : {5, 6, 8})
        for (int maxLength : {2, 3, 4}) {
            all.maxLength = maxLength;
            Scene scene = makeClutteredScene(objects, 1);
            Goal goal = parseGoal("pick_and_place board plate", scene, ontology);
            Measured m = measure(scene, ontology, goal, all, 1);
            std::printf("| %d | %d | %zu | %zu | %zu | %.1f | %s |\n", objects, maxLength, m.result.plans.size(),
                        m.result.expandedNodes, m.result.storedNodes, m.medianMs,
                        m.result.budgetExhausted ? "budget exhausted" : "");
            std::fflush(stdout);
        }
    std::printf("\nPeak RSS of the process: %ld KiB\n", peakRssKb());
    return 0;
}
