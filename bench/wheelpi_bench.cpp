// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheelpi_bench: the WheelPi sensor-combination table (issue #13). For every seed the simulated robot drives the
// scene's ground route (the 200 m urban loop by default) on its TRUE pose, and the same camera / IMU / encoder
// data go to the estimators: wheels, wheels+imu, vo, vo+imu, all, and wheels+imu / all with the online wheel
// calibration; the wheel estimators also run with 5 % longitudinal slip and with a miscalibrated left wheel
// radius and track width. The wheel faults are applied to the encoder readings of the one rendered drive.
// Prints a Markdown table (final drift = end-point error after aligning the first pose, as omnieval defines the
// final displacement; vo is aligned with sim3, the others se3) plus the command and the machine.
//   wheelpi_bench [--seeds 0,1,2,3] [--tuning-seeds 0] [--slip 0.05] [--radius-error 0.03] [--track-error -0.02]
//                 [--no-vo-baselines] [--no-calibration-rows] [--standstill-rows] [--stop-every 0] [--stop-seconds 0]
//                 [--scene urban_canyon|indoor] [--size 320] [--rate 15] [--speed 1.5] [--imu good]
// --stop-every M --stop-seconds S: the robot stops for S seconds every M metres of the route (StopAndGoFollower);
// --standstill-rows: wheels+imu and all also without the standstill updates ("-still"), on the same drive.
// --image-free: no rendering; for each seed only the IMU and the encoders are simulated (seed + 1 / 31 seed + 7, as
// the WheelPi heading tests) and wheels, wheels+imu and wheels+imu -still run; prints the median / worst table.
#include "wheelpi/closed_loop.hpp"
#include "wheelpi/stops.hpp"
#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnisim.hpp"
#include "robovision/cli.hpp"
#include "opencv2/omnieval/trajectory_eval.hpp"
#include <opencv2/core/utility.hpp>
#include <algorithm>
#include <chrono>
#include <map>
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

/** One estimator of a drive: the sensors, the online wheel calibration on or off, the standstill updates on or
off. */
struct Row {
    WheelPiSensors sensors;
    bool calibrate;
    bool standstill = true;
};

/** A wheel fault every estimator of a drive sees: encoders times (left, right) scale, configured track width
times trackScale. */
struct WheelFault {
    std::string name;
    Vec2d encoderScale;
    double trackScale;
    std::vector<Row> rows;
};

std::string rowName(const Row& r) {
    return wheelPiSensorsName(r.sensors) + (r.calibrate ? " +calib" : "") + (r.standstill ? "" : " -still");
}

WheelPiOptions estimator(const WheelPiOptions& base, const Row& row, const WheelFault& fault, const std::string& imu) {
    WheelPiOptions o = base;
    o.sensors = row.sensors;
    o.calibration.enabled = row.calibrate;
    o.standstill.enabled = o.standstill.enabled && row.standstill;
    o.wheels.trackWidth *= fault.trackScale;
    o.vo.ekf.noise = omnidata::ImuNoise::preset(imu);
    omnisim::Flight::cameraToBody(o.vo.ekf.R_BC, o.vo.ekf.t_BC);
    return o;
}

double meanMs(const ClosedLoopResult& r) {
    double s = 0;
    for (const WheelPiEstimate& e : r.frames) s += e.timing.totalMs;
    return r.frames.empty() ? 0 : s / r.frames.size();
}

/** Prints the row; returns the final drift in % of the path (NaN without an estimate). */
double printRow(int seed, const WheelFault& fault, const Row& row, const ClosedLoopResult& r) {
    const std::string name = rowName(row);
    if (r.estimate.size() < 3) {
        std::printf("| %d | %s | %s | %.1f | no estimate | | | | %.2f | | |\n", seed, fault.name.c_str(), name.c_str(),
                    r.pathLength, meanMs(r));
        return std::nan("");
    }
    const auto align = row.sensors == WheelPiSensors::VO ? omnieval::Alignment::SIM3 : omnieval::Alignment::SE3;
    const omnieval::TrajectoryErrors e = omnieval::evaluateTrajectory(r.truth, r.estimate, align);
    char calib[96] = "-";
    if (r.calibrated)
        std::snprintf(calib, sizeof(calib), "%.4f / %.4f / %.4f", r.wheelCalibration.leftScale,
                      r.wheelCalibration.rightScale, r.wheelCalibration.trackWidth);
    const double drift = 100 * e.final_displacement_m / e.path_length_m;
    std::printf("| %d | %s | %s | %.1f | %.3f | %.3f | %.3f | %zu/%zu | %.2f | %d / %d | %s |\n", seed,
                fault.name.c_str(), name.c_str(), e.path_length_m, e.final_displacement_m, drift, e.ate_rmse_m,
                r.estimate.size(), r.frames.size(), meanMs(r), r.stops, r.standstillUpdates, calib);
    std::fflush(stdout);
    return drift;
}

/** Heading error (mrad, estimate minus truth, the yaw of the world-frame rotation error) of the valid frames. */
std::vector<double> headingErrors(const ClosedLoopResult& r) {
    std::vector<double> err;
    for (size_t i = 0; i < r.frames.size() && i < r.truth.size(); ++i) {
        if (!r.frames[i].valid) continue;
        const Matx33d E = r.frames[i].camera.rotation() * r.truth[i].rotation().t();
        err.push_back(1e3 * std::atan2(E(1, 0), E(0, 0)));
    }
    return err;
}

/** The heading row: the error at a quarter, half, three quarters and the end of the drive, and its largest size. */
std::string headingRow(int seed, const WheelFault& fault, const Row& row, const ClosedLoopResult& r) {
    const std::vector<double> e = headingErrors(r);
    if (e.empty()) return "";
    double worst = 0;
    for (double x : e) worst = std::max(worst, std::abs(x));
    const size_t n = e.size() - 1;
    char line[256];
    std::snprintf(line, sizeof(line), "| %d | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f |\n", seed, fault.name.c_str(),
                  rowName(row).c_str(), e[n / 4], e[n / 2], e[3 * n / 4], e[n], worst);
    return line;
}

std::string percent(double x) {
    char b[32];
    std::snprintf(b, sizeof(b), "%+.0f %%", 100 * x);
    return b;
}

std::vector<WheelFault> wheelFaults(double slip, double radiusError, double trackError, bool voBaselines,
                                    bool calibrationRows, bool standstillRows) {
    const Row wheels{WheelPiSensors::WHEELS, false}, wi{WheelPiSensors::WHEELS_IMU, false},
        wiCal{WheelPiSensors::WHEELS_IMU, true}, all{WheelPiSensors::ALL, false}, allCal{WheelPiSensors::ALL, true};
    std::vector<WheelFault> faults;
    WheelFault exact{"none", Vec2d(1, 1), 1, {wheels, wi, wiCal}};
    if (voBaselines) {
        exact.rows.push_back({WheelPiSensors::VO, false});
        exact.rows.push_back({WheelPiSensors::VO_IMU, false});
    }
    exact.rows.push_back(all);
    exact.rows.push_back(allCal);
    faults.push_back(exact);
    if (slip > 0)
        faults.push_back({"slip " + percent(slip), Vec2d(1 + slip, 1 + slip), 1, {wheels, wi, wiCal, all, allCal}});
    if (radiusError != 0 || trackError != 0)
        faults.push_back({"left r " + percent(radiusError) + ", track " + percent(trackError),
                          Vec2d(1 + radiusError, 1),
                          1 + trackError,
                          {wheels, wiCal, all, allCal}});
    if (standstillRows)
        for (WheelFault& f : faults) {
            const Row still[] = {{WheelPiSensors::WHEELS_IMU, false, false}, {WheelPiSensors::ALL, false, false}};
            f.rows.insert(f.rows.end(), std::begin(still), std::end(still));
        }
    if (!calibrationRows)
        for (WheelFault& f : faults)
            f.rows.erase(std::remove_if(f.rows.begin(), f.rows.end(), [](const Row& r) { return r.calibrate; }),
                         f.rows.end());
    return faults;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** Final position error (m) and heading error (rad) of one image-free estimator on a driven vehicle: the IMU and
encoder streams of the seed, the encoders times (1 + slip). */
Vec2d imageFreeErrors(const omnisim::GroundVehicle& car, const WheelPiOptions& o, int seed, double slip) {
    const omnicam::HyperbolicCamera mirror(omnicam::HyperbolicMirrorParams::standardForSize(96));
    const omnicam::PolynomialCamera camera = omnicam::PolynomialCamera::fitToModel(
        mirror, mirror.params().center, Vec2d(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1), 4);
    WheelPiPipeline p(camera, o);  // no frames: the camera is never used
    const std::vector<omnidata::ImuSample> imu = omnisim::synthesizeImu(car, 200, o.vo.ekf.noise, seed + 1);
    const std::vector<omnidata::WheelSample> wheels =
        omnisim::synthesizeWheels(car, omnisim::WheelEncoderOptions(), (uint64)seed * 31 + 7);
    size_t wi = 0;
    for (const omnidata::ImuSample& s : imu) {
        p.feedImu(s);
        for (; wi < wheels.size() && wheels[wi].t <= s.t + 1e-9; ++wi)
            p.feedWheels(wheels[wi].t, (1 + slip) * wheels[wi].left, (1 + slip) * wheels[wi].right);
    }
    bool valid = false;
    const omnieval::StampedPose b = p.bodyPoseNow(valid);
    if (!valid) return Vec2d(HUGE_VAL, HUGE_VAL);
    const Vec3d start = car.planarPose(0), end = car.planarPose(car.time());
    const double c = std::cos(start[2]), sn = std::sin(start[2]), dx = end[0] - start[0], dy = end[1] - start[1];
    const Matx33d R = b.rotation();
    return Vec2d(std::hypot(b.position[0] - (c * dx + sn * dy), b.position[1] - (-sn * dx + c * dy)),
                 std::remainder(std::atan2(R(1, 0), R(0, 0)) - (end[2] - start[2]), 2 * CV_PI));
}

/** --image-free: the summary table of the estimators without vision over many seeds. */
void imageFreeTable(const std::vector<int>& seeds, const StopRoute& route, double slip, const WheelPiOptions& base,
                    const std::string& imu) {
    const omnisim::GroundVehicle car =
        driveRouteWithStops(route, omnisim::GroundVehicleOptions(), omnisim::RouteFollowerOptions());
    const Row rows[] = {{WheelPiSensors::WHEELS, false},
                        {WheelPiSensors::WHEELS_IMU, false},
                        {WheelPiSensors::WHEELS_IMU, false, false}};
    std::printf("Image-free drives: path %.1f m, %.1f s, %zu seeds (%d-%d)\n\n", car.pathLength(), car.time(),
                seeds.size(), seeds.front(), seeds.back());
    std::printf("| wheel fault | sensors | median %% | worst %% | <= 0.5 %% | mean abs heading mrad |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (double k : slip > 0 ? std::vector<double>{0, slip} : std::vector<double>{0})
        for (const Row& row : rows) {
            const WheelFault fault{k > 0 ? "slip " + percent(k) : "none", Vec2d(1 + k, 1 + k), 1, {}};
            const WheelPiOptions o = estimator(base, row, fault, imu);
            std::vector<double> drift;
            double heading = 0;
            for (int seed : seeds) {
                const Vec2d e = imageFreeErrors(car, o, seed, k);
                drift.push_back(100 * e[0] / car.pathLength());
                heading += std::abs(e[1]);
            }
            const long met = std::count_if(drift.begin(), drift.end(), [](double x) { return x <= 0.5; });
            std::printf("| %s | %s | %.3f | %.3f | %ld of %zu | %.1f |\n", fault.name.c_str(), rowName(row).c_str(),
                        median(drift), *std::max_element(drift.begin(), drift.end()), met, drift.size(),
                        1e3 * heading / seeds.size());
        }
}

int body(int argc, char** argv) {
    const rv::cli::Args args(
        argc, argv,
        {{"--seeds", true, "comma-separated seeds (default 0,1,2,3)"},
         {"--tuning-seeds", true, "seeds the settings were tuned on, left out of the summary (default 0)"},
         {"--slip", true, "longitudinal wheel slip of the slip rows (default 0.05; 0: none)"},
         {"--radius-error", true, "left wheel radius error of the miscalibrated rows (default 0.03)"},
         {"--track-error", true, "track width error of the miscalibrated rows (default -0.02; both 0: none)"},
         {"--no-vo-baselines", false, "skip the vo and vo+imu rows (they do not use the wheels)"},
         {"--no-calibration-rows", false, "skip the rows with the online wheel calibration (off by default)"},
         {"--standstill-rows", false, "add wheels+imu and all without the standstill updates (-still)"},
         {"--stop-every", true, "the robot stops every this many metres of the route (default 0: no stops)"},
         {"--stop-seconds", true, "... for this many seconds (default 0: no stops)"},
         {"--image-free", false, "no images: wheels and wheels+imu over the seeds (median / worst table)"},
         {"--config", true,
          "WheelPi YAML whose wheels / calibration / vo sections the estimators use (default: "
          "the built-in defaults)"},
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
    const std::vector<int> tuning = parseSeeds(args.str("--tuning-seeds", "0"));
    const double slip = args.real("--slip", 0.05, 0, 0.5);
    const std::vector<WheelFault> faults = wheelFaults(
        slip, args.real("--radius-error", 0.03, -0.3, 0.3), args.real("--track-error", -0.02, -0.3, 0.3),
        !args.flag("--no-vo-baselines"), !args.flag("--no-calibration-rows"), args.flag("--standstill-rows"));
    const std::string imu = args.choice("--imu", {"ideal", "good", "cheap"}, "good");
    const WheelPiOptions base =
        args.has("--config") ? loadWheelPiConfig(args.str("--config")).estimator : WheelPiOptions();
    WheelPiSimulation sim;
    sim.scene = args.choice("--scene", {"urban_canyon", "indoor"}, "urban_canyon");
    sim.imageSize = (int)args.integer("--size", 320, 64, 1024);
    sim.cameraRate = args.real("--rate", 15, 1, 60);
    sim.follower.cruiseSpeed = args.real("--speed", sim.scene == "indoor" ? 0.6 : 1.5, 0.1, 3);
    sim.imuPreset = imu;
    std::string command = "wheelpi_bench";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    setNumThreads(1);  // one core per estimator, as on the robot; the renderer runs single-threaded too
    const StopRoute route = addStops(omnisim::groundRoute(omnisim::parseScene(sim.scene)),
                                     args.real("--stop-every", 0, 0, 1e4), args.real("--stop-seconds", 0, 0, 600));
    if (args.flag("--image-free")) {
        imageFreeTable(seeds, route, slip, base, imu);
        std::printf("\nCommand: `%s` (IMU '%s', 50 Hz encoders, 1.5 m/s cruise)\n", command.c_str(), imu.c_str());
        return rv::cli::kOk;
    }
    std::printf(
        "| seed | wheel fault | sensors | path m | final drift m | final drift %% | ATE m | poses/frames | "
        "ms/frame | stops / still updates | calibration L / R / track m |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    const auto start = std::chrono::steady_clock::now();
    double renderS = 0;
    std::map<std::string, std::vector<double>> reportDrift;  // fault | sensors -> drift % of the report seeds
    std::vector<std::string> keys;
    std::vector<std::string> headingRows;  // printed after the drift table
    for (int seed : seeds) {
        sim.seed = seed;
        std::vector<WheelPiOptions> est;  // every fault and estimator on ONE rendered drive
        std::vector<Vec2d> scales;
        for (const WheelFault& f : faults)
            for (const Row& row : f.rows) {
                est.push_back(estimator(base, row, f, imu));
                scales.push_back(f.encoderScale);
            }
        const std::vector<ClosedLoopResult> r = runSimulatedDrive(sim, est, route.waypoints, -1, scales, route.holds);
        renderS += r.front().renderSeconds;
        size_t k = 0;
        const bool report = std::find(tuning.begin(), tuning.end(), seed) == tuning.end();
        for (const WheelFault& f : faults)
            for (const Row& row : f.rows) {
                headingRows.push_back(headingRow(seed, f, row, r[k]));
                const double drift = printRow(seed, f, row, r[k++]);
                const std::string key = f.name + " | " + rowName(row);
                if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
                if (report) reportDrift[key].push_back(std::isfinite(drift) ? drift : HUGE_VAL);
            }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("\nHeading error (mrad, estimate - truth) at 1/4, 1/2, 3/4 and the end of the valid frames:\n\n");
    std::printf(
        "| seed | wheel fault | sensors | 1/4 | 1/2 | 3/4 | end | max abs |\n|---|---|---|---|---|---|---|---|\n");
    for (const std::string& line : headingRows) std::printf("%s", line.c_str());
    std::printf("\nFinal drift %% over the report seeds (all seeds but the tuning seeds; inf: no estimate):\n\n");
    std::printf("| wheel fault | sensors | seeds | median %% | worst %% | <= 0.5 %% |\n|---|---|---|---|---|---|\n");
    for (const std::string& key : keys) {
        const std::vector<double>& d = reportDrift[key];
        if (d.empty()) continue;
        const long met = std::count_if(d.begin(), d.end(), [](double x) { return x <= 0.5; });
        std::printf("| %s | %zu | %.3f | %.3f | %ld of %zu |\n", key.c_str(), d.size(), median(d),
                    *std::max_element(d.begin(), d.end()), met, d.size());
    }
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
