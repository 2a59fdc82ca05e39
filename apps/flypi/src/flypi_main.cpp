// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// flypi: the FlyPi quadrotor app (issue #13).
//   flypi --sequence DIR --out DIR [--config FILE] [--force] [--quiet]
//   flypi --simulate --mission FILE --out DIR [--config FILE] [--seed S] [--budget-ms B] [--cpu-slowdown K]
//         [--max-seconds T] [--force] [--quiet]
// Exit codes: 0 success, 1 ran but no result (no pose / the mission failed), 2 bad input.
#include "flypi/config.hpp"
#include "flypi/pipeline.hpp"
#include "flypi/simulation.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"
#include "robovision/apps/csv_table.hpp"
#include "robovision/apps/output_folder.hpp"
#include "robovision/apps/sequence_source.hpp"
#include "robovision/cli.hpp"
#include "robovision/json_writer.hpp"
#include <opencv2/core/utility.hpp>
#include <cstdio>
#include <iostream>

using namespace rv::apps;
using cv::omnieval::StampedPose;
using cv::omnieval::Trajectory;

namespace {

const char* kProgram = "flypi";

const std::vector<std::string> kStages = {"imu_filter", "imu_fuse", "vo", "controller", "total", "cpu"};

std::string commandLine(int argc, char** argv) {
    std::string s;
    for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
    return s;
}

FlyPiConfig readConfig(const rv::cli::Args& a) {
    if (!a.has("--config")) return defaultFlyPiConfig();
    return loadFlyPiConfig(rv::cli::requireFile("--config", a.str("--config")).string());
}

/** The sequence's own camera-to-IMU transform (cam0/sensor.yaml) replaces the default rig, as omnivo_run does. */
void applySequenceRig(const SequenceSource& src, FlyPiConfig& cfg) {
    if (src.sequence().cameraYaml.empty()) return;
    const cv::omnidata::SensorYaml cam = cv::omnidata::readSensorYaml(src.sequence().cameraYaml);
    cfg.vo.ekf.R_BC = cam.R_BS;
    cfg.vo.ekf.t_BC = cam.t_BS;
}

int runSequence(const rv::cli::Args& a, const std::string& cmd) {
    FlyPiConfig cfg = readConfig(a);
    const std::string dir = rv::cli::requireFolder("--sequence", a.required("--sequence")).string();
    SequenceSource src(dir, cfg.vo.useImu);
    applySequenceRig(src, cfg);
    const cv::omnicam::PolynomialCamera camera =
        cfg.calibrationFile.empty() ? *src.sequence().camera
                                    : cv::omnicam::PolynomialCamera::readOCamCalib(cfg.calibrationFile);
    const OutputFolder out("--out", a.required("--out"), a.flag("--force"), {dir});  // inputs are valid by now
    for (const std::string& w : src.warnings()) std::cerr << kProgram << ": warning: " << w << "\n";
    const bool stopAtImuEnd = cfg.vo.useImu && src.framesAfterImu() > 0;
    if (stopAtImuEnd)
        std::cerr << kProgram << ": warning: the last " << src.framesAfterImu()
                  << " frames have no IMU and are not processed (the EKF would dead-reckon on a held sample)\n";
    cv::setNumThreads(1);  // the estimator runs on one core of the robot
    FlyPiPipeline pipe(cfg, camera, src.sequence().mask);
    OdometryCsv odometry;
    TimingCsv timing(kStages);
    Trajectory estimate;
    SourceEvent e;
    size_t frames = 0;
    while (src.next(e)) {
        if (e.kind == SourceEvent::IMU) {
            pipe.feedImu(e.imu);
            continue;
        }
        if (stopAtImuEnd && e.t > src.imuEnd()) break;
        const FlyPiFrameResult& r = pipe.feedImage(e.t, src.image(e.frameIndex));
        ++frames;
        const cv::Matx66d& P = r.covariance;
        odometry.add(r.bodyPose, r.velocity, cv::Vec3d(std::sqrt(P(3, 3)), std::sqrt(P(4, 4)), std::sqrt(P(5, 5))),
                     r.valid, cv::omnivio::voStateName(r.voState));
        timing.add((long)e.frameIndex, e.t,
                   {r.timing.imuFilterMs, r.timing.imuFuseMs, r.timing.voMs, 0.0, r.timing.totalMs, r.timing.cpuMs},
                   r.events);
        if (r.valid && (estimate.empty() || r.cameraPose.t > estimate.back().t)) estimate.push_back(r.cameraPose);
        if (!a.flag("--quiet") && frames % 100 == 0)
            std::fprintf(stderr, "\rflypi: frame %zu  %s  %.2f ms   ", frames,
                         cv::omnivio::voStateName(r.voState).c_str(), r.timing.totalMs);
    }
    if (!a.flag("--quiet")) std::fprintf(stderr, "\n");
    odometry.table().save(out, "odometry.csv");
    timing.table().save(out, "timing.csv");
    out.writeVia("cloud.ply", [&](const std::string& p) { pipe.cloud().writePly(p); });
    const std::vector<cv::omnidata::ImuSample>& imu = src.imu();
    const double imuRate = imu.size() > 1 ? (imu.size() - 1) / (imu.back().t - imu.front().t) : 200.0;
    std::printf("frames %zu, poses %zu, cloud %d points, IMU filter latency %.1f ms (at %.0f Hz)\n", frames,
                estimate.size(), pipe.cloud().size(), 1e3 * pipe.imuFilterLatency(imuRate), imuRate);
    if (estimate.empty()) {
        std::cerr << kProgram << ": the estimator gave no pose: no trajectory written\n";
        return rv::cli::kNoResult;
    }
    out.writeTrajectory("trajectory.txt", estimate, cmd + "\ncamera-to-world poses (the ground truth's convention)");
    const Trajectory gt = src.sequence().groundTruth();
    if (gt.size() >= 3) {
        const cv::omnieval::TrajectoryErrors err =
            writeEvaluation(out, gt, estimate, cv::omnieval::Alignment::SE3, "flypi");
        std::printf("eval (se3): ATE %.4f m, final displacement %.4f m over %.2f m\n", err.ate_rmse_m,
                    err.final_displacement_m, err.path_length_m);
    }
    return rv::cli::kOk;
}

void writeSimJson(const OutputFolder& out, const SimReport& r, const Mission& m, const SimRunOptions& o,
                  const std::string& cmd, const cv::omnieval::TrajectoryErrors* err) {
    rv::JsonWriter w;
    w.beginObject();
    w.key("command").value(cmd).key("mission").value(m.name).key("seed").value((long long)o.seed);
    w.key("budget_ms").value(o.budgetMs).key("cpu_slowdown").value(o.cpuSlowdown);
    w.key("completed").value(r.completed).key("failure").value(r.failure);
    w.key("flight_seconds").value(r.flightSeconds, 3);
    w.key("tracking_rms_m").value(r.trackingRms, 4).key("tracking_max_m").value(r.trackingMax, 4);
    w.key("estimate_rms_m").value(r.estimateRms, 4).key("estimate_max_m").value(r.estimateMax, 4);
    w.key("landing_error_m").value(r.landingError, 4);
    w.key("frames").value((long long)r.frames).key("processed").value((long long)r.processed);
    w.key("dropped").value((long long)r.dropped).key("vo_init_frame").value(r.voInitFrame);
    w.key("ready_time_s").value(r.readyTime, 3).key("held_seconds").value(r.heldSeconds, 3);
    w.key("estimator_ms_mean").value(r.estimatorMsMean, 3).key("estimator_ms_p99").value(r.estimatorMsP99, 3);
    w.key("controller_ms_mean").value(r.controllerMsMean, 4);
    w.key("per_frame_ms_mean").value(r.perFrameMsMean, 3).key("per_frame_ms_p99").value(r.perFrameMsP99, 3);
    w.key("per_frame_cpu_ms_mean")
        .value(r.perFrameCpuMsMean, 3)
        .key("per_frame_cpu_ms_p99")
        .value(r.perFrameCpuMsP99, 3);
    w.key("imu_filter_latency_ms").value(r.imuFilterLatencyMs, 2);
    w.key("waypoints").beginArray();
    for (size_t i = 0; i < r.reached.size(); ++i)
        w.beginObject()
            .key("closest_m")
            .value(r.waypointMiss[i], 4)
            .key("reached")
            .value((bool)r.reached[i])
            .endObject();
    w.endArray();
    w.key("warnings").beginArray();
    for (const std::string& s : r.warnings) w.value(s);
    w.endArray();
    if (err) {
        w.key("estimate_vs_truth");
        writeTrajectoryErrors(w, *err);
    }
    w.endObject();
    out.writeText("eval.json", w.str() + "\n");
}

int runSimulation(const rv::cli::Args& a, const std::string& cmd) {
    const FlyPiConfig cfg = readConfig(a);
    const std::string missionFile = rv::cli::requireFile("--mission", a.required("--mission")).string();
    const Mission mission = loadMission(missionFile, cfg.sim.bounds);
    SimRunOptions o;
    o.seed = (uint64)a.integer("--seed", 0, 0, 1000000);
    o.budgetMs = a.real("--budget-ms", 0.0, 0.0, 10000.0);
    o.cpuSlowdown = a.real("--cpu-slowdown", 1.0, 1.0, 1000.0);
    o.maxSeconds = a.real("--max-seconds", 0.0, 0.0, 3600.0);
    if (o.cpuSlowdown != 1.0 && o.budgetMs == 0) throw rv::cli::BadInput{"option --cpu-slowdown needs --budget-ms"};
    std::vector<std::string> inputs = {missionFile};
    if (a.has("--config")) inputs.push_back(a.str("--config"));
    cv::setNumThreads(1);  // the estimator runs on one core of the robot (the renderer too, so timing is fair)
    ClosedLoopSimulation sim(cfg, mission, o);
    const OutputFolder out("--out", a.required("--out"), a.flag("--force"), inputs);
    OdometryCsv odometry;
    TimingCsv timing(kStages);
    const bool quiet = a.flag("--quiet");
    const SimReport r = sim.run([&](const SimFrameRecord& f) {
        const FlyPiTiming& t = f.estimate.timing;
        const std::string note =
            f.processed ? f.phase + " " + cv::omnivio::voStateName(f.estimate.voState) + " tracks " +
                              std::to_string(f.estimate.tracks) +
                              (f.estimate.hasVisionFrame
                                   ? cv::format(" scale %.4g sigma %.3g", f.estimate.scale, f.estimate.scaleSigma)
                                   : std::string()) +
                              (f.estimate.events.empty() ? "" : "; " + f.estimate.events)
                        : "dropped";
        timing.add(f.frame, f.t,
                   {t.imuFilterMs, t.imuFuseMs, t.voMs, f.controllerMs, t.totalMs + f.controllerMs,
                    t.cpuMs + f.controllerCpuMs},
                   note);
        if (f.processed)
            odometry.add(f.estimateWorld, f.estimate.velocity,
                         cv::Vec3d(std::sqrt(f.estimate.covariance(3, 3)), std::sqrt(f.estimate.covariance(4, 4)),
                                   std::sqrt(f.estimate.covariance(5, 5))),
                         f.estimate.valid, cv::omnivio::voStateName(f.estimate.voState));
        if (!quiet && f.frame % 60 == 0)
            std::fprintf(stderr, "\rflypi: t %6.2f s  %-7s true (%5.2f %5.2f %5.2f)  cmd (%5.2f %5.2f %5.2f)   ", f.t,
                         f.phase.c_str(), f.truth.position[0], f.truth.position[1], f.truth.position[2], f.commanded[0],
                         f.commanded[1], f.commanded[2]);
    });
    if (!quiet) std::fprintf(stderr, "\n");
    odometry.table().save(out, "odometry.csv");
    timing.table().save(out, "timing.csv");
    out.writeVia("cloud.ply", [&](const std::string& p) { sim.pipeline().cloud().writePly(p); });
    cv::omnieval::TrajectoryErrors err;
    const bool canEval = r.estimate.size() >= 3;
    if (!r.estimate.empty())
        out.writeTrajectory("trajectory.txt", r.estimate, cmd + "\nestimated body poses, world frame");
    if (!r.truth.empty()) out.writeTrajectory("truth.txt", r.truth, cmd + "\ntrue body positions");
    if (!r.commanded.empty()) out.writeTrajectory("commanded.txt", r.commanded, cmd + "\ncommanded positions");
    if (canEval) {
        err = cv::omnieval::evaluateTrajectory(r.truth, r.estimate, cv::omnieval::Alignment::NONE);
        out.writeImage("trajectory.png", cv::omnieval::plotTrajectories({err}, {"flypi estimate (no alignment)"}));
    }
    writeSimJson(out, r, mission, o, cmd, canEval ? &err : nullptr);
    std::printf(
        "| mission | seed | completed | tracking RMS [m] | tracking max [m] | estimate RMS [m] | landing error [m] | "
        "frames (dropped) | estimator+controller wall mean / p99 [ms] | CPU mean / p99 [ms] |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
    std::printf("| %s | %llu | %s | %.3f | %.3f | %.3f | %.3f | %ld (%ld) | %.2f / %.2f | %.2f / %.2f |\n",
                mission.name.c_str(), (unsigned long long)o.seed, r.completed ? "yes" : "no", r.trackingRms,
                r.trackingMax, r.estimateRms, r.landingError, r.frames, r.dropped, r.perFrameMsMean, r.perFrameMsP99,
                r.perFrameCpuMsMean, r.perFrameCpuMsP99);
    for (const std::string& w : r.warnings) std::cerr << kProgram << ": warning: " << w << "\n";
    if (!r.completed) {
        std::cerr << kProgram << ": the mission failed: " << r.failure << "\n";
        return rv::cli::kNoResult;
    }
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain(kProgram, [&]() {
        const rv::cli::Args a(
            argc, argv,
            {{"--sequence", true, "sequence folder (Multi-FoV layout with imu0/data.csv)"},
             {"--simulate", false, "closed-loop flight in the simulated office"},
             {"--mission", true, "mission YAML (with --simulate)"},
             {"--out", true, "output folder (created; must be empty unless --force)"},
             {"--config", true, "FlyPi YAML (default: built-in defaults, see data/apps/flypi/flypi.yaml)"},
             {"--seed", true, "simulation seed (scene texture, noise), default 0"},
             {"--budget-ms", true, "real-time mode: drop frames that would wait longer than this"},
             {"--cpu-slowdown", true, "real-time mode: processing times times this (a slower CPU)"},
             {"--max-seconds", true, "stop the simulation after this many seconds"},
             {"--force", false, "write into a non-empty output folder"},
             {"--quiet", false, "no progress on stderr"}},
            "--sequence DIR --out DIR [--config FILE] | --simulate --mission FILE --out DIR [...]");
        if (a.helpRequested()) {
            std::cout << a.helpText(kProgram);
            return (int)rv::cli::kOk;
        }
        const std::string cmd = commandLine(argc, argv);
        const bool simulate = a.flag("--simulate");
        if (simulate == a.has("--sequence"))
            throw rv::cli::BadInput{"give exactly one of --sequence DIR and --simulate"};
        if (!simulate) {
            for (const char* k : {"--mission", "--seed", "--budget-ms", "--cpu-slowdown", "--max-seconds"})
                if (a.has(k)) throw rv::cli::BadInput{std::string("option ") + k + " needs --simulate"};
            return runSequence(a, cmd);
        }
        return runSimulation(a, cmd);
    });
}
