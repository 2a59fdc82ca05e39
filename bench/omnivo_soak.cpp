// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_soak: the VO soak run of issue #17: cv::omnivio::OmniVisualOdometry with the IMU over 10^5 frames of an
// endless flight, with the resident memory sampled every block of frames.
// The flight is omni_sim's office figure-of-eight (38.4 s, 1152 frames at 30 Hz), which starts and ends at rest
// at the same pose: one loop is rendered once at --size pixels (and its 200 Hz IMU synthesised once, "good"
// preset), kept in memory and replayed with the timestamps shifted by the loop period, so the camera and the IMU
// see one continuous flight of frames / 1152 loops (rendering 10^5 frames would take longer than the run; the
// closure of the loop, pose and velocity at the end against the start, is printed). The odometry keeps running
// across the loops; nothing here stores its output (the bench keeps the first loop's poses only, to align the
// estimate with the truth once and measure the position error each time the flight passes its start again).
//   omnivo_soak [--frames N] [--size PX] [--no-imu] [--threads N] [--every N] [--bound-mib M] [--seed S]
//               [--out FILE.json]
// Prints a Markdown table (frame, RSS, peak RSS, wall and VO time per frame, live tracks, cloud points, the
// position error at the latest pass of the start), the statuses and events counted over the run, the non-finite
// poses (must be 0) and the memory verdict. Exit 0 if the memory stayed flat and every pose was finite, 1 if not,
// 2 on bad input, 130 if stopped by Ctrl-C (what is done so far is printed and written).
#include "opencv2/omnieval.hpp"
#include "opencv2/omnisim.hpp"
#include "opencv2/omnivio.hpp"
#include "soak_monitor.hpp"
#include "rendered_flight.hpp"  // modules/omnivio/test: the rendered flights and small-image options of the tests
#include <array>
#include <cmath>
#include <map>

using namespace cv;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;
using namespace cv::omnivio;
using namespace cv::omnivio::test_support;

namespace {

const double kRate = 30;  // camera Hz

/** How far the flight's end is from its start: position (m), attitude (rad), speed (m/s). */
Vec3d loopClosure(const Flight& flight) {
    const FlightState a = flight.state(0), b = flight.state(flight.duration());
    const Matx33d dR = a.R.t() * b.R;
    const double angle = std::acos(std::min(1.0, std::max(-1.0, (dR(0, 0) + dR(1, 1) + dR(2, 2) - 1) / 2)));
    return Vec3d(cv::norm(b.position - a.position), angle, cv::norm(b.velocity - a.velocity));
}

/** What the run counted. */
struct RunCounts {
    std::array<long, 6> statuses{};  // by VoTrackingStatus
    std::map<std::string, long> events;
    long nonFinite = 0, posed = 0;
    int segments = 0;
    std::vector<double> returnErrors;  // position error at each pass of the start after the first loop (m)
};

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args(argc, argv,
                             rv::soak::SoakRun::options(
                                 {{"--size", true, "image size in pixels (default 192)"},
                                  {"--seed", true, "seed of the scene, the image noise and the IMU noise (default 1)"},
                                  {"--no-imu", false, "vision only"}}),
                             "[options]");
    if (rv::soak::SoakRun::printedHelp(args, "omnivo_soak")) return rv::cli::kOk;
    const rv::soak::SoakRun soak = rv::soak::SoakRun::fromArgs(args);
    const int size = (int)args.integer("--size", 192, 128, 1024);
    const uint64 seed = (uint64)args.integer("--seed", 1, 0, 1000000000L);
    const bool useImu = !args.flag("--no-imu");
    rv::cli::stopOnSignals();
    setNumThreads(soak.threads);

    const Flight flight(SceneType::OFFICE_EIGHT);
    const int loopFrames = (int)std::lround(flight.duration() * kRate);
    const double period = loopFrames / kRate;
    const int64 renderStart = getTickCount();
    RenderSeeds seeds;
    seeds.scene = seed;
    seeds.imageBase = seed * 100003;
    seeds.imu = seed + 1;
    // a run shorter than the loop (the CTest smoke run) renders only its frames
    const int rendered = (int)std::min<long>(loopFrames, soak.frames);
    const RenderedFlight loop(SceneType::OFFICE_EIGHT, rendered, size, "good", &flight, seeds);
    std::vector<ImuSample> imu;  // [0, period): the next loop's first sample is this one's first, shifted
    for (const ImuSample& s : synthesizeImu(flight, 200, ImuNoise::preset("good"), seeds.imu))
        if (s.t < period - 1e-9) imu.push_back(s);
    const double renderSeconds = (double)(getTickCount() - renderStart) / getTickFrequency();

    OmniVisualOdometry vo(loop.camera, smallImageOptions(useImu), loop.mask);
    rv::soak::SoakMonitor monitor(soak.every, {{"VO ms/frame", 2},
                                               {"live tracks", 0},
                                               {"cloud points", 0},
                                               {"loops done", 0},
                                               {"error at the last pass of the start m", 3}});
    RunCounts counts;
    Trajectory firstLoop;  // the estimate of loop 0, to align the estimate with the truth once
    Similarity toTruth;
    bool aligned = false;
    double voMs = 0, lastReturnError = -1;
    long n = 0, imuFed = 0;
    while (n < soak.frames && !rv::cli::stopRequested()) {
        const long loopIndex = n / loopFrames;
        const int i = (int)(n % loopFrames);
        const double t = loop.truth[(size_t)i].t + loopIndex * period;
        for (;; ++imuFed) {  // the replayed IMU up to the frame
            const ImuSample& s = imu[(size_t)(imuFed % (long)imu.size())];
            const double ts = s.t + (double)(imuFed / (long)imu.size()) * period;
            if (!useImu || ts > t + 1e-9) break;
            vo.feedImu(ts, s.gyro, s.acc);
        }
        const VoFrameResult& r = vo.feedImage(t, loop.images[(size_t)i]);
        voMs += r.timing.totalMs;
        ++counts.statuses[(size_t)r.status];
        for (const VoEvent& e : r.events) ++counts.events[voEventTypeName(e.type)];
        counts.segments = std::max(counts.segments, r.segment + 1);
        for (const StampedPose& p : r.backfill) counts.nonFinite += !finitePose(p);
        if (r.poseValid) {
            ++counts.posed;
            counts.nonFinite += !finitePose(r.pose) || !std::isfinite(cv::norm(Mat(r.covariance)));
            if (loopIndex == 0) {
                for (const StampedPose& p : r.backfill)
                    if (firstLoop.empty() || p.t > firstLoop.back().t) firstLoop.push_back(p);
                if (firstLoop.empty() || r.pose.t > firstLoop.back().t) firstLoop.push_back(r.pose);
            } else if (i == 0) {
                if (!aligned && firstLoop.size() >= 3) {
                    toTruth =
                        evaluateTrajectory(loop.truth, firstLoop, useImu ? Alignment::SE3 : Alignment::SIM3).transform;
                    aligned = true;
                    Trajectory().swap(firstLoop);
                }
                if (aligned) {
                    lastReturnError = cv::norm(toTruth.apply(r.pose.position) - loop.truth[0].position);
                    counts.returnErrors.push_back(lastReturnError);
                }
            }
        }
        ++n;
        if (!monitor.due(n)) continue;
        const long block = n - (monitor.samples().empty() ? 0 : monitor.samples().back().frame);
        monitor.sample(
            n, {voMs / block, (double)r.tracks, (double)vo.cloud().size(), (double)(n / loopFrames), lastReturnError});
        voMs = 0;
    }

    const Vec3d closure = loopClosure(flight);
    std::printf(
        "Command: `%s` (%ld frames, %dx%d, %s; %d frames of the %d-frame loop rendered in %.1f s and replayed, "
        "loop closure %.2g m / %.2g rad / %.2g m/s)\n\n",
        args.commandLine().c_str(), n, size, size, useImu ? "with the IMU" : "vision only", rendered, loopFrames,
        renderSeconds, closure[0], closure[1], closure[2]);
    std::printf("Machine: %s\n\n", rv::soak::machineLine().c_str());
    monitor.printTable();
    const rv::soak::MemoryVerdict verdict = monitor.verdict(n, soak.warmupFraction, soak.boundMiB, soak.boundFraction);
    std::printf("\n");
    rv::soak::SoakMonitor::printVerdict(verdict);
    std::printf("Poses: %ld frames posed, %ld non-finite poses; %d VO segment(s).\nStatuses:", counts.posed,
                counts.nonFinite, counts.segments);
    for (size_t s = 0; s < counts.statuses.size(); ++s)
        std::printf(" %s %ld;", voTrackingStatusName((VoTrackingStatus)s).c_str(), counts.statuses[s]);
    std::printf("\nEvents:");
    for (const auto& e : counts.events) std::printf(" %s %ld;", e.first.c_str(), e.second);
    double worstReturn = 0;
    for (double e : counts.returnErrors) worstReturn = std::max(worstReturn, e);
    std::printf("\nPasses of the start after the first loop: %zu, position error last %.3f m, worst %.3f m\n",
                counts.returnErrors.size(), lastReturnError, worstReturn);

    if (!soak.out.empty()) {
        rv::JsonWriter json;
        json.beginObject().key("program").value("omnivo_soak").key("command").value(args.commandLine());
        json.key("machine").value(rv::soak::machineLine()).key("frames").value((long long)n);
        json.key("size").value(size).key("imu").value(useImu).key("loop_frames").value(loopFrames);
        json.key("rendered_frames").value(rendered);
        json.key("render_seconds").value(renderSeconds, 2).key("posed").value((long long)counts.posed);
        json.key("non_finite_poses").value((long long)counts.nonFinite).key("segments").value(counts.segments);
        json.key("statuses").beginObject();
        for (size_t s = 0; s < counts.statuses.size(); ++s)
            json.key(voTrackingStatusName((VoTrackingStatus)s)).value((long long)counts.statuses[s]);
        json.endObject().key("events").beginObject();
        for (const auto& e : counts.events) json.key(e.first).value((long long)e.second);
        json.endObject().key("return_errors_m").beginArray();
        for (double e : counts.returnErrors) json.value(e, 4);
        json.endArray();
        monitor.writeJson(json, verdict);
        json.endObject();
        rv::cli::writeOptionFile("--out", soak.out, json.str() + "\n");
    }
    if (rv::cli::stopRequested()) return rv::cli::kInterrupted;
    return verdict.flat && counts.nonFinite == 0 ? rv::cli::kOk : rv::cli::kNoResult;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_soak", [&] { return run(argc, argv); });
}
