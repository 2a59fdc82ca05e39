// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// flypi_bench: the FlyPi goals of issue #13 in closed loop (office figure-of-eight): tracking error of the true
// path against the commanded one, estimate error, landing error and estimator + controller time per frame, on
// the tuning seed and on other seeds; then the effect of --budget-ms (dropped frames, slower CPUs) on one seed.
// Prints Markdown tables with the command and the machine.
//   flypi_bench [--mission FILE] [--config FILE] [--seeds 0,1,2,3,4,5] [--budget-seed 0] [--budgets 33:1,33:4,33:8]
#include "flypi/config.hpp"
#include "flypi/simulation.hpp"
#include "robovision/cli.hpp"
#include <opencv2/core/utility.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

using namespace rv::apps;

namespace {

std::string cpuModel() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep))
        if (!item.empty()) out.push_back(item);
    return out;
}

double number(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
        throw rv::cli::BadInput{"option " + option + ": '" + text + "' is not a number >= 0"};
    return v;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double worst(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

/** The seeds the FlyPi settings were chosen on (apps/flypi/README.md); every other seed is a report seed. */
bool isTuningSeed(uint64 seed) { return seed == 0 || seed == 100; }

void row(const char* label, const SimReport& r) {
    std::printf(
        "| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %ld / %ld | %.2f / %.2f | %.2f / %.2f | %.3f | %d / %d / %d / "
        "%d "
        "|\n",
        label, r.completed ? "yes" : ("no: " + r.failure).c_str(), r.trackingRms, r.trackingMax, r.estimateRms,
        r.landingError, r.heldSeconds, r.dropped, r.frames, r.perFrameCpuMsMean, r.perFrameCpuMsP99, r.perFrameMsMean,
        r.perFrameMsP99, r.controllerMsMean, r.revisit.anchors, r.revisit.attempts, r.revisit.accepted,
        r.revisit.rejected);
    std::fflush(stdout);
}

const char* kHeader =
    "| run | completed | tracking RMS [m] | tracking max [m] | estimate RMS [m] | landing error [m] "
    "| hold for the estimator [s] | dropped / frames | estimator+controller CPU mean / p99 [ms] "
    "| wall mean / p99 [ms] | controller wall [ms] | revisit anchors / attempts / fused / rejected |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|\n";

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("flypi_bench", [&]() {
        const rv::cli::Args a(
            argc, argv,
            {{"--mission", true, "mission (default data/apps/flypi/office_eight.yaml)"},
             {"--config", true, "FlyPi YAML (default: built-in defaults)"},
             {"--seeds", true, "comma-separated seeds (default 0,1,2,3,4,5; 0 and 100 are the tuning seeds)"},
             {"--budget-seed", true, "seed of the --budget-ms table (default 0)"},
             {"--budgets", true, "budget_ms:cpu_slowdown list (default 33:1,33:4,33:8; empty: none)"}},
            "[--mission FILE] [--config FILE] [--seeds LIST] [--budget-seed S] [--budgets LIST]");
        if (a.helpRequested()) {
            std::printf("%s", a.helpText("flypi_bench").c_str());
            return 0;
        }
        const std::string missionFile = a.str("--mission", std::string(RV_FLYPI_DATA_DIR) + "/office_eight.yaml");
        const FlyPiConfig cfg = a.has("--config") ? loadFlyPiConfig(a.str("--config")) : defaultFlyPiConfig();
        const Mission mission = loadMission(rv::cli::requireFile("--mission", missionFile).string(), cfg.sim.bounds);
        std::vector<uint64> seeds;
        for (const std::string& s : split(a.str("--seeds", "0,1,2,3,4,5"), ','))
            seeds.push_back((uint64)number("--seeds", s));
        const uint64 budgetSeed = (uint64)a.integer("--budget-seed", 0, 0, 1000000);
        std::vector<std::pair<double, double>> budgets;
        for (const std::string& b : split(a.str("--budgets", "33:1,33:4,33:8"), ',')) {
            const std::vector<std::string> p = split(b, ':');
            if (p.size() != 2) throw rv::cli::BadInput{"option --budgets: '" + b + "' is not budget_ms:slowdown"};
            budgets.push_back({number("--budgets", p[0]), std::max(1.0, number("--budgets", p[1]))});
        }
        cv::setNumThreads(1);
        std::string cmd;
        for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
        std::printf(
            "FlyPi closed loop, mission %s (%s), %d x %d images, %dx%d supersampling, %.0f Hz camera, %.0f Hz IMU "
            "(%s), EPF on the IMU %s (latency %d samples)\n\n",
            mission.name.c_str(), missionFile.c_str(), cfg.sim.imageSize, cfg.sim.imageSize, cfg.sim.supersample,
            cfg.sim.supersample, cfg.sim.cameraRate, cfg.sim.imuRate, cfg.sim.imuPreset.c_str(),
            cfg.epf.enabled ? "on" : "off", cfg.epf.delaySamples);
        std::printf("%s", kHeader);
        std::vector<double> trackingRms, landing;  // over the report seeds (all but the tuning seeds)
        for (uint64 seed : seeds) {
            SimRunOptions o;
            o.seed = seed;
            ClosedLoopSimulation sim(cfg, mission, o);
            const SimReport r = sim.run();
            row(cv::format("seed %llu%s", (unsigned long long)seed, isTuningSeed(seed) ? " (tuning)" : "").c_str(), r);
            if (!isTuningSeed(seed)) {
                trackingRms.push_back(r.completed ? r.trackingRms : HUGE_VAL);  // a failed run is the worst case
                landing.push_back(r.completed ? r.landingError : HUGE_VAL);
            }
        }
        if (!trackingRms.empty())
            std::printf(
                "\nreport seeds (%zu): tracking RMS median %.3f m, worst %.3f m; landing error median %.3f m, "
                "worst %.3f m\n",
                trackingRms.size(), median(trackingRms), worst(trackingRms), median(landing), worst(landing));
        if (!budgets.empty()) {
            std::printf(
                "\n--budget-ms (real-time mode) on seed %llu: a frame that would wait longer than the budget for "
                "the estimator is dropped; processing times are the measured ones times the CPU slowdown\n\n",
                (unsigned long long)budgetSeed);
            std::printf("%s", kHeader);
            for (const auto& b : budgets) {
                SimRunOptions o;
                o.seed = budgetSeed;
                o.budgetMs = b.first;
                o.cpuSlowdown = b.second;
                ClosedLoopSimulation sim(cfg, mission, o);
                row(cv::format("budget %.0f ms, CPU x%.0f", b.first, b.second).c_str(), sim.run());
            }
        }
        std::printf(
            "\ncommand: %s\nmachine: nproc %u, %s, OpenCV %s; one thread (cv::setNumThreads(1)); the machine was "
            "shared with other jobs, so times are noisy\n",
            cmd.c_str(), std::thread::hardware_concurrency(), cpuModel().c_str(), CV_VERSION);
        return 0;
    });
}
