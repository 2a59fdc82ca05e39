// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheelpi_bench: the WheelPi sensor-combination table (issue #13). For every seed the simulated robot drives the
// scene's ground route (the 200 m urban loop by default) on its TRUE pose, and the same camera / IMU / encoder
// data go to five estimators: wheels, wheels+imu, vo, vo+imu, all; a second drive with wheel slip feeds the three
// that use the wheels.
// Prints a Markdown table (final drift = end-point error after aligning the first pose, as omnieval defines the
// final displacement; vo is aligned with sim3, the others se3) plus the command and the machine.
//   wheelpi_bench [--seeds 0,1,2,3] [--slip 0.05] [--scene urban_canyon|indoor] [--size 320] [--rate 15]
//                 [--speed 1.5] [--imu good]
#include "wheelpi/closed_loop.hpp"
#include "robovision/cli.hpp"
#include "opencv2/omnieval/trajectory_eval.hpp"
#include <opencv2/core/utility.hpp>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

using namespace cv;
using namespace rv::apps;

namespace {

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

std::vector<int> parseSeeds(const std::string& text) {
    std::vector<int> seeds;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || v < 0 || v > 1000000)
            throw rv::cli::BadInput{"--seeds: '" + item + "' is not a seed"};
        seeds.push_back((int)v);
    }
    if (seeds.empty()) throw rv::cli::BadInput{"--seeds: empty list"};
    return seeds;
}

WheelPiOptions estimator(WheelPiSensors s, const std::string& imu) {
    WheelPiOptions o;
    o.sensors = s;
    o.vo.ekf.noise = omnidata::ImuNoise::preset(imu);
    omnisim::Flight::cameraToBody(o.vo.ekf.R_BC, o.vo.ekf.t_BC);
    return o;
}

double meanMs(const ClosedLoopResult& r) {
    double s = 0;
    for (const WheelPiEstimate& e : r.frames) s += e.timing.totalMs;
    return r.frames.empty() ? 0 : s / r.frames.size();
}

void printRow(int seed, double slip, WheelPiSensors s, const ClosedLoopResult& r) {
    const std::string name = wheelPiSensorsName(s);
    if (r.estimate.size() < 3) {
        std::printf("| %d | %.0f %% | %s | %.1f | no estimate | | | | %.2f |\n", seed, 100 * slip, name.c_str(),
                    r.pathLength, meanMs(r));
        return;
    }
    const auto align = s == WheelPiSensors::VO ? omnieval::Alignment::SIM3 : omnieval::Alignment::SE3;
    const omnieval::TrajectoryErrors e = omnieval::evaluateTrajectory(r.truth, r.estimate, align);
    std::printf("| %d | %.0f %% | %s | %.1f | %.3f | %.3f | %.3f | %zu/%zu | %.2f |\n", seed, 100 * slip, name.c_str(),
                e.path_length_m, e.final_displacement_m, 100 * e.final_displacement_m / e.path_length_m, e.ate_rmse_m,
                r.estimate.size(), r.frames.size(), meanMs(r));
    std::fflush(stdout);
}

int body(int argc, char** argv) {
    const rv::cli::Args args(argc, argv,
                             {{"--seeds", true, "comma-separated seeds (default 0,1,2,3; 0 is the tuning seed)"},
                              {"--slip", true, "longitudinal wheel slip of the second drive (default 0.05; 0: none)"},
                              {"--scene", true, "urban_canyon (200 m loop, default) or indoor (3 m circle twice)"},
                              {"--size", true, "image side in pixels (default 320)"},
                              {"--rate", true, "camera frames per second (default 15)"},
                              {"--speed", true, "cruise speed m/s (default 1.5)"},
                              {"--imu", true, "IMU preset ideal|good|cheap (default good)"}});
    if (args.helpRequested()) {
        std::cout << args.helpText("wheelpi_bench");
        return rv::cli::kOk;
    }
    const std::vector<int> seeds = parseSeeds(args.str("--seeds", "0,1,2,3"));
    const double slip = args.real("--slip", 0.05, 0, 0.5);
    const std::string imu = args.choice("--imu", {"ideal", "good", "cheap"}, "good");
    WheelPiSimulation sim;
    sim.scene = args.choice("--scene", {"urban_canyon", "indoor"}, "urban_canyon");
    sim.imageSize = (int)args.integer("--size", 320, 64, 1024);
    sim.cameraRate = args.real("--rate", 15, 1, 60);
    sim.follower.cruiseSpeed = args.real("--speed", sim.scene == "indoor" ? 0.6 : 1.5, 0.1, 3);
    sim.imuPreset = imu;
    std::string command = "wheelpi_bench";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    setNumThreads(1);  // one core per estimator, as on the robot; the renderer runs single-threaded too
    const std::vector<Vec2d> route = omnisim::groundRoute(omnisim::parseScene(sim.scene));
    std::printf(
        "| seed | slip | sensors | path m | final drift m | final drift %% | ATE m | poses/frames | ms/frame |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    const auto start = std::chrono::steady_clock::now();
    double renderS = 0;
    for (int seed : seeds) {
        sim.seed = seed;
        sim.encoder.longitudinalSlip = 0;
        const std::vector<WheelPiSensors> all = {WheelPiSensors::WHEELS, WheelPiSensors::WHEELS_IMU, WheelPiSensors::VO,
                                                 WheelPiSensors::VO_IMU, WheelPiSensors::ALL};
        std::vector<WheelPiOptions> est;
        for (WheelPiSensors s : all) est.push_back(estimator(s, imu));
        const std::vector<ClosedLoopResult> r = runSimulatedDrive(sim, est, route, -1);
        for (size_t k = 0; k < all.size(); ++k) printRow(seed, 0, all[k], r[k]);
        renderS += r.front().renderSeconds;
        if (slip <= 0) continue;
        sim.encoder.longitudinalSlip = slip;
        const std::vector<WheelPiSensors> slipped = {WheelPiSensors::WHEELS, WheelPiSensors::WHEELS_IMU,
                                                     WheelPiSensors::ALL};
        est.clear();
        for (WheelPiSensors s : slipped) est.push_back(estimator(s, imu));
        const std::vector<ClosedLoopResult> rs = runSimulatedDrive(sim, est, route, -1);
        for (size_t k = 0; k < slipped.size(); ++k) printRow(seed, slip, slipped[k], rs[k]);
        renderS += rs.front().renderSeconds;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "\nCommand: `%s` (scene %s, %dx%d px, supersampling %d, %.0f Hz camera, 200 Hz IMU '%s', %.0f Hz "
        "encoders, %.1f m/s cruise)\n",
        command.c_str(), sim.scene.c_str(), sim.imageSize, sim.imageSize, sim.supersample, sim.cameraRate, imu.c_str(),
        sim.encoder.rate, sim.follower.cruiseSpeed);
    std::printf("Machine: %u hardware threads (nproc), CPU %s, OpenCV %s; wall %.0f s, of which rendering %.0f s\n",
                std::thread::hardware_concurrency(), cpuModel().c_str(), CV_VERSION, wall, renderS);
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("wheelpi_bench", [&] { return body(argc, argv); });
}
