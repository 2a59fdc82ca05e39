// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheelpi: the WheelPi estimator on a recorded sequence, or the closed-loop simulation (issue #13).
//   wheelpi --sequence DIR --out DIR [--config FILE] [--sensors wheels|wheels+imu|vo|vo+imu|all] [--frames N] [--force]
//   wheelpi --simulate --mission FILE --out DIR [--config FILE] [--sensors ...] [--force]
// Writes trajectory.txt (rpg, camera poses), odometry.csv (body), timing.csv and, with ground truth, eval.json and
// trajectory.png. Exit codes: 0 success, 1 no estimate (or the mission was not finished), 2 bad input.
#include "wheelpi/closed_loop.hpp"
#include "wheelpi/stops.hpp"
#include "robovision/apps/csv_table.hpp"
#include "robovision/apps/mission.hpp"
#include "robovision/apps/output_folder.hpp"
#include "robovision/apps/sequence_source.hpp"
#include "robovision/cli.hpp"
#include "robovision/json_writer.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"
#include "opencv2/omnieval/trajectory_eval.hpp"
#include <opencv2/core/utility.hpp>
#include <iostream>

using namespace cv;
using namespace rv::apps;
using cv::omnieval::StampedPose;
using cv::omnieval::Trajectory;

namespace {

const char* kProgram = "wheelpi";

struct Run {
    std::string label, mode;
    Trajectory estimate, truth;
    std::vector<WheelPiEstimate> frames;
    std::vector<std::string> warnings;
    int wheelUpdates = 0, wheelRejected = 0, wheelGaps = 0;
    bool calibrated = false;  // the EKF estimated the wheel calibration: its final value
    cv::omnivio::WheelCalibration calibration;
};

std::vector<rv::cli::Option> options() {
    return {{"--sequence", true, "sequence folder (Multi-FoV layout with imu0/ and wheels0/data.csv)"},
            {"--simulate", false, "closed loop in the simulator (needs --mission)"},
            {"--mission", true, "mission file (YAML waypoints, z: 0) for --simulate"},
            {"--out", true, "output folder (created; refused if not empty unless --force)"},
            {"--config", true, "WheelPi config YAML (default: built-in defaults, see data/apps/wheelpi/wheelpi.yaml)"},
            {"--sensors", true, "wheels | wheels+imu | vo | vo+imu | all (overrides the config)"},
            {"--frames", true, "--sequence: use only the first N frames"},
            {"--quiet", false, "no progress on stderr"},
            {"--force", false, "write into a non-empty output folder"}};
}

/** Warnings are kept with the run and printed once it ran (bad input then stays one stderr line). */
void warn(Run& run, const std::string& w, bool quiet) {
    (void)quiet;
    run.warnings.push_back(w);
}

void printWarnings(const Run& run) {
    for (const std::string& w : run.warnings) std::cerr << kProgram << ": warning: " << w << "\n";
}

bool usesWheels(WheelPiSensors s) {
    return s == WheelPiSensors::WHEELS || s == WheelPiSensors::WHEELS_IMU || s == WheelPiSensors::ALL;
}
bool usesImu(WheelPiSensors s) {
    return s == WheelPiSensors::WHEELS_IMU || s == WheelPiSensors::VO_IMU || s == WheelPiSensors::ALL;
}

WheelPiConfig loadConfig(const rv::cli::Args& args) {
    WheelPiConfig c = args.has("--config")
                          ? loadWheelPiConfig(rv::cli::requireFile("--config", args.str("--config")).string())
                          : WheelPiConfig();
    if (!args.has("--config")) cv::omnisim::Flight::cameraToBody(c.estimator.vo.ekf.R_BC, c.estimator.vo.ekf.t_BC);
    if (args.has("--sensors"))
        c.estimator.sensors =
            parseWheelPiSensors(args.choice("--sensors", {"wheels", "wheels+imu", "vo", "vo+imu", "all"}, "all"));
    return c;
}

/** The sequence's rig files override the config: IMU noise (imu0/sensor.yaml), camera-to-body (cam0/sensor.yaml). */
void applySequenceRig(const cv::omnidata::OmniSequence& seq, WheelPiConfig& c, Run& run, bool quiet) {
    if (!seq.imuYaml.empty())
        c.estimator.vo.ekf.noise = cv::omnidata::readSensorYaml(seq.imuYaml).noise;
    else if (usesImu(c.estimator.sensors))
        warn(run, "no imu0/sensor.yaml: IMU noise preset '" + c.imuNoise + "'", quiet);
    if (!seq.cameraYaml.empty()) {
        const cv::omnidata::SensorYaml cam = cv::omnidata::readSensorYaml(seq.cameraYaml);
        c.estimator.vo.ekf.R_BC = cam.R_BS;
        c.estimator.vo.ekf.t_BC = cam.t_BS;
    } else {
        warn(run, "no cam0/sensor.yaml: omni_sim's camera rig (camera 8 cm above the body)", quiet);
    }
}

/** Reads wheels0/data.csv and reports a stream that starts late, ends early or pauses (defined behaviour: the
pipeline just gets no wheel samples there; "all" runs as vo+imu, "wheels" holds its last pose). */
std::vector<cv::omnidata::WheelSample> readWheels(const cv::omnidata::OmniSequence& seq, const WheelPiOptions& o,
                                                  Run& run, bool quiet) {
    if (seq.wheelCsv.empty())
        throw rv::cli::BadInput{"sensors '" + wheelPiSensorsName(o.sensors) + "': sequence '" + seq.folder +
                                "' has no wheels0/data.csv"};
    std::vector<cv::omnidata::WheelSample> w = cv::omnidata::readWheelCsv(seq.wheelCsv);
    const double first = seq.frames.front().t, last = seq.frames.back().t;
    if (w.back().t < last - o.maxWheelGap)
        warn(run,
             format("the wheels end early: last sample at t = %.3f s, last frame at t = %.3f s (after it: %s)",
                    w.back().t, last, o.sensors == WheelPiSensors::ALL ? "vo+imu only" : "the last pose is held"),
             quiet);
    if (w.front().t > first + o.maxWheelGap)
        warn(run, format("the wheels start at t = %.3f s, after the first frame (t = %.3f s)", w.front().t, first),
             quiet);
    return w;
}

/** A sequence run with its inputs read and checked (before the output folder is touched). */
struct SequenceJob {
    std::unique_ptr<SequenceSource> source;
    std::vector<cv::omnidata::WheelSample> wheels;
    Run run;
};

SequenceJob prepareSequence(const rv::cli::Args& args, WheelPiConfig& config, bool quiet) {
    SequenceJob job;
    job.run.mode = "sequence";
    const WheelPiSensors sensors = config.estimator.sensors;
    job.source.reset(new SequenceSource(rv::cli::requireFolder("--sequence", args.required("--sequence")).string(),
                                        usesImu(sensors)));
    const cv::omnidata::OmniSequence& seq = job.source->sequence();
    for (const std::string& w : job.source->warnings()) warn(job.run, w, quiet);
    applySequenceRig(seq, config, job.run, quiet);
    if (usesWheels(sensors)) job.wheels = readWheels(seq, config.estimator, job.run, quiet);
    job.run.truth = seq.groundTruth();
    return job;
}

void processSequence(SequenceJob& job, const WheelPiConfig& config, long maxFrames, bool quiet) {
    SequenceSource& source = *job.source;
    Run& run = job.run;
    const WheelPiSensors sensors = config.estimator.sensors;
    WheelPiPipeline pipeline(*source.sequence().camera, config.estimator, source.sequence().mask);
    size_t nextWheel = 0;
    SourceEvent ev;
    while (source.next(ev)) {
        for (; nextWheel < job.wheels.size() && job.wheels[nextWheel].t <= ev.t; ++nextWheel)
            pipeline.feedWheels(job.wheels[nextWheel].t, job.wheels[nextWheel].left, job.wheels[nextWheel].right);
        if (ev.kind == SourceEvent::IMU) {
            if (usesImu(sensors)) pipeline.feedImu(ev.imu);
            continue;
        }
        if (maxFrames > 0 && (long)run.frames.size() >= maxFrames) break;
        const WheelPiEstimate& e = pipeline.feedImage(ev.t, source.image(ev.frameIndex));
        run.frames.push_back(e);
        if (e.valid) run.estimate.push_back(e.camera);
        if (!quiet && (run.frames.size() % 100 == 0))
            std::fprintf(stderr, "\r%s: frame %zu/%zu  %-14s %.2f ms   ", kProgram, run.frames.size(),
                         source.sequence().frames.size(), e.state.c_str(), e.timing.totalMs);
    }
    if (!quiet) std::fprintf(stderr, "\n");
    run.wheelUpdates = pipeline.wheelUpdates();
    run.wheelRejected = pipeline.wheelRejected();
    run.wheelGaps = pipeline.wheelGaps();
    run.calibrated = pipeline.wheelCalibration(run.calibration);
    if (run.wheelGaps > 0)
        warn(run,
             format("the wheel stream has %d gaps longer than %.3f s", run.wheelGaps, config.estimator.maxWheelGap),
             quiet);
}

/** The mission's waypoints (x, y) and their hover times (stops); its speed, if given, becomes the cruise speed. */
StopRoute missionRoute(const std::string& file, WheelPiConfig& config) {
    WorldBounds bounds;
    bounds.lo = Vec3d(-1e4, -1e4, 0);
    bounds.hi = Vec3d(1e4, 1e4, 0);  // a ground robot: z must be 0
    const Mission m = loadMission(file, bounds);
    if (m.speed > 0) config.simulation.follower.cruiseSpeed = m.speed;
    StopRoute route;
    for (const Waypoint& w : m.waypoints) {
        route.waypoints.push_back(Vec2d(w.position[0], w.position[1]));
        route.holds.push_back(w.hoverSeconds);
    }
    if (route.waypoints.size() < 2)
        throw rv::cli::BadInput{"--mission: '" + file + "' needs at least 2 waypoints (start and goal)"};
    return route;
}

double mean(const std::vector<WheelPiEstimate>& f, double WheelPiTiming::*field) {
    double s = 0;
    for (const WheelPiEstimate& e : f) s += e.timing.*field;
    return f.empty() ? 0 : s / f.size();
}

void writeOutputs(const OutputFolder& out, const Run& run, const WheelPiConfig& config, const ClosedLoopResult* loop) {
    const std::string sensors = wheelPiSensorsName(config.estimator.sensors);
    out.writeTrajectory("trajectory.txt", run.estimate,
                        "wheelpi --" + run.mode + " --sensors " + sensors + " (camera to world)");
    OdometryCsv odo;
    TimingCsv timing({"vo", "wheels", "total"});
    long frame = 0;
    for (const WheelPiEstimate& e : run.frames) {
        Vec3d sigma;
        for (int i = 0; i < 3; ++i) sigma[i] = std::sqrt(std::max(0.0, e.covariance(3 + i, 3 + i)));
        odo.add(e.body, e.velocity, sigma, e.valid, e.state);
        timing.add(frame++, e.t, {e.timing.voMs, e.timing.wheelsMs, e.timing.totalMs}, e.events);
    }
    odo.table().save(out, "odometry.csv");
    timing.table().save(out, "timing.csv");
    rv::JsonWriter w;
    w.beginObject().key("program").value("wheelpi").key("mode").value(run.mode).key("sensors").value(sensors);
    w.key("frames").value((double)run.frames.size()).key("valid_poses").value((double)run.estimate.size());
    w.key("mean_total_ms").value(mean(run.frames, &WheelPiTiming::totalMs));
    w.key("mean_vo_ms").value(mean(run.frames, &WheelPiTiming::voMs));
    w.key("wheel_updates")
        .value((double)run.wheelUpdates)
        .key("wheel_updates_rejected")
        .value((double)run.wheelRejected);
    if (run.calibrated) {
        w.key("wheel_calibration").beginObject().key("left_scale").value(run.calibration.leftScale);
        w.key("right_scale").value(run.calibration.rightScale).key("track_width_m").value(run.calibration.trackWidth);
        w.endObject();
    }
    w.key("warnings").beginArray();
    for (const std::string& s : run.warnings) w.value(s);
    w.endArray();
    if (loop) {
        w.key("closed_loop")
            .beginObject()
            .key("finished")
            .value(loop->finished)
            .key("duration_s")
            .value(loop->duration);
        w.key("path_length_m").value(loop->pathLength).key("cross_track_rms_m").value(loop->crossTrackRms);
        w.key("cross_track_max_m").value(loop->crossTrackMax).key("goal_error_m").value(loop->goalError);
        w.key("stops").value((double)loop->stops).key("standstill_updates").value((double)loop->standstillUpdates);
        w.key("estimate_final_error_m").value(loop->estimateFinalError).key("render_s").value(loop->renderSeconds);
        w.endObject();
    }
    if (run.truth.size() >= 3 && run.estimate.size() >= 3) {
        const auto align = config.estimator.sensors == WheelPiSensors::VO ? cv::omnieval::Alignment::SIM3
                                                                          : cv::omnieval::Alignment::SE3;
        const cv::omnieval::TrajectoryErrors e = cv::omnieval::evaluateTrajectory(run.truth, run.estimate, align);
        w.key("final_drift_pct").value(100 * e.final_displacement_m / std::max(e.path_length_m, 1e-9));
        w.key("trajectory");
        writeTrajectoryErrors(w, e);
        out.writeImage("trajectory.png", cv::omnieval::plotTrajectories({e}, {"wheelpi " + sensors}));
        std::printf("%s: %s, %zu frames, ATE %.3f m, final drift %.3f m = %.3f %% of %.1f m\n", kProgram,
                    sensors.c_str(), run.frames.size(), e.ate_rmse_m, e.final_displacement_m,
                    100 * e.final_displacement_m / std::max(e.path_length_m, 1e-9), e.path_length_m);
    }
    w.endObject();
    out.writeText("eval.json", w.str() + "\n");
}

int body(int argc, char** argv) {
    const rv::cli::Args args(
        argc, argv, options(),
        "--sequence DIR --out DIR [--config FILE] [--sensors S] | --simulate --mission FILE --out DIR ...");
    if (args.helpRequested()) {
        std::cout << args.helpText(kProgram);
        return rv::cli::kOk;
    }
    const bool simulate = args.flag("--simulate");
    if (simulate == args.has("--sequence"))
        throw rv::cli::BadInput{"give exactly one of --sequence DIR and --simulate"};
    if (simulate && !args.has("--mission")) throw rv::cli::BadInput{"--simulate needs --mission FILE"};
    if (!simulate && args.has("--mission")) throw rv::cli::BadInput{"--mission is for --simulate"};
    const bool quiet = args.flag("--quiet");
    WheelPiConfig config = loadConfig(args);
    StopRoute route;
    std::vector<std::string> inputs;
    if (simulate) {
        route = missionRoute(rv::cli::requireFile("--mission", args.str("--mission")).string(), config);
        if (config.estimator.sensors == WheelPiSensors::VO)
            throw rv::cli::BadInput{
                "--simulate: sensors 'vo' have no metric scale for the controller (use wheels, vo+imu or all)"};
        inputs.push_back(args.str("--mission"));
    } else {
        inputs.push_back(args.required("--sequence"));
    }
    if (args.has("--config")) inputs.push_back(args.str("--config"));
    const std::string outDir = args.required("--out");
    setNumThreads(simulate ? 2 : 1);  // the estimator is single-threaded; the renderer may use two cores
    if (simulate) {
        const OutputFolder out("--out", outDir, args.flag("--force"), inputs);
        const ClosedLoopResult loop = runClosedLoop(config, route.waypoints, route.holds);
        Run run;
        run.mode = "simulate";
        run.estimate = loop.estimate;
        run.truth = loop.truth;
        run.frames = loop.frames;
        run.wheelUpdates = loop.wheelUpdates;
        run.wheelRejected = loop.wheelRejected;
        run.calibrated = loop.calibrated;
        run.calibration = loop.wheelCalibration;
        if (!loop.finished)
            warn(run, format("the mission was not finished in %.0f s", config.simulation.maxDuration), quiet);
        writeOutputs(out, run, config, &loop);
        if (!quiet) printWarnings(run);
        std::printf(
            "%s: closed loop %s, %.1f m in %.1f s, %d stops, cross-track RMS %.3f m (max %.3f), goal error %.3f m, "
            "estimate final error %.3f m\n",
            kProgram, loop.finished ? "finished" : "NOT finished", loop.pathLength, loop.duration, loop.stops,
            loop.crossTrackRms, loop.crossTrackMax, loop.goalError, loop.estimateFinalError);
        return loop.finished && !run.estimate.empty() ? rv::cli::kOk : rv::cli::kNoResult;
    }
    const long maxFrames = args.integer("--frames", -1, 1, 10000000);
    SequenceJob job = prepareSequence(args, config, quiet);  // inputs are checked before the output folder
    const OutputFolder out("--out", outDir, args.flag("--force"), inputs);
    processSequence(job, config, maxFrames, quiet);
    printWarnings(job.run);  // also with --quiet: a stream that ends early must not go unnoticed
    writeOutputs(out, job.run, config, nullptr);
    if (job.run.estimate.empty()) {
        std::cerr << kProgram << ": no estimate in " << job.run.frames.size() << " frames\n";
        return rv::cli::kNoResult;
    }
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain(kProgram, [&] { return body(argc, argv); });
}
