// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_degraded_bench: OmniVisualOdometry on degraded sensor data over many seeds (issue #17). For each seed it
// renders the first seconds of the office flight (scene, IMU noise and degradation from the seed), runs every case
// of cv::omnisim::SequenceDegradation (and a sudden fast yaw) with and without the IMU, and prints per case:
// the runs finishing with finite poses, the runs tracking at the end, after a 2 s blackout with the IMU the runs
// recovered within 1 s of the camera's return, and without the IMU the number of VO segments.
//   omnivo_degraded_bench [--seeds A-B] [--frames N] [--size PX] [--threads N] [--margin M] [--cases A,B,..]
//                         [--imu-only] [--details] [--trace]
// --cases and --imu-only run a part of the table (e.g. --cases lens-covered --imu-only for the blackout study);
// the runs of the blackout with the IMU that did not recover are listed after the table with the condition they
// failed (--details: every run of that row; --trace: a line per frame of those runs on stderr, with the EKF's
// velocity error and scale).
// Seed 0 is the tuning seed (the scene of the unit tests, test_degraded_data.cpp, where the 0.15 m margin and the
// 5 s start of the window were chosen); the report seeds are 1-20 (the default).
#include "opencv2/omnieval.hpp"
#include "opencv2/omnisim.hpp"
#include "opencv2/omnivio.hpp"
#include "robovision/cli.hpp"
#include "../test/rendered_flight.hpp"  // the flights and small-image options of the unit tests
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;
using namespace cv::omnivio;
using namespace cv::omnivio::test_support;

namespace {

const double kRate = 30;        // camera Hz
const double kBlackout = 5.0;   // the degradation window starts here (s; the fused velocity settles before) ...
const double kWindow = 2.0;     // ... and lasts this long
const double kRecoverBy = 1.0;  // recovered within this after the camera's return (s)

/** The first `frames` of the office flight (optionally with a fast yaw) for a seed: scene, image noise, IMU. */
RenderedFlight render(uint64 seed, int frames, int size, bool fastYaw) {
    Flight flight(SceneType::OFFICE_EIGHT);
    if (fastYaw) flight.addYawTurn(kBlackout, 0.5, CV_PI / 2);  // 90 degrees in 0.5 s: peak 5.9 rad/s
    RenderSeeds seeds;
    seeds.scene = seed;
    seeds.imageBase = seed * 100003;
    seeds.imu = seed + 1;
    return RenderedFlight(SceneType::OFFICE_EIGHT, frames, size, "good", &flight, seeds);
}

/** The options of the tests' small images, and the IMU's full scale, which its user knows. */
OmniVoOptions voOptions(bool imu, const DegradationOptions& d) {
    OmniVoOptions o = smallImageOptions(imu);
    if (d.kind == DegradationCase::IMU_SATURATION) {
        o.imuGyroRange = d.gyroRange;
        o.imuAccRange = d.accRange;
    }
    return o;
}

struct RunOutcome {
    bool finite = true, threw = false, trackingAtEnd = false, recovered = false;
    int segments = 0;
    // Blackout runs: the error at the last frame before, at the camera's return and kRecoverBy after it, and the
    // time from the return to the first tracking frame (-1: none within kRecoverBy).
    double errorBefore = -1, errorReturn = -1, errorAfter = -1, trackingAfter = -1;
    bool trackedAgain() const { return trackingAfter >= 0; }
    bool errorWithin(double margin) const {
        return errorBefore >= 0 && errorAfter >= 0 && errorAfter <= 2 * errorBefore + margin;
    }
};

/** The se3 alignment of the estimate's poses before the blackout on the truth (false: too few poses). */
bool alignHead(const RenderedFlight& f, const Trajectory& est, Similarity& S) {
    Trajectory head;
    for (const StampedPose& p : est)
        if (p.t < kBlackout) head.push_back(p);
    if (head.size() < 3) return false;
    S = evaluateTrajectory(f.truth, head, Alignment::SE3).transform;
    return true;
}

/** Position error at time t after an se3 alignment on the estimate before the blackout (-1: no pose then). */
double errorAt(const RenderedFlight& f, const Trajectory& est, double t) {
    Similarity S;
    if (!alignHead(f, est, S)) return -1;
    for (const StampedPose& p : est)
        if (std::abs(p.t - t) < 1e-6)
            return cv::norm(S.apply(p.position) - f.truth[(size_t)std::lround(t * kRate)].position);
    return -1;
}

/** What --trace prints of a frame of a blackout run: the output and the EKF's state. */
struct TraceLine {
    VoFrameResult result;
    Vec3d velocity;  // the EKF's body velocity (world)
    double scale = 1, scaleSigma = 0;
};

/** --trace: a line per frame, errors after the se3 alignment of the head
    (the EKF velocity against the camera's by central differences of the truth). */
void printTrace(uint64 seed, const RenderedFlight& f, const Trajectory& est, const std::vector<TraceLine>& lines) {
    Similarity S;
    if (!alignHead(f, est, S)) return;
    for (const TraceLine& l : lines) {
        const VoFrameResult& r = l.result;
        const size_t i = (size_t)std::lround(r.t * kRate);
        if (i == 0 || i + 1 >= f.truth.size()) continue;
        const Vec3d vTrue = (f.truth[i + 1].position - f.truth[i - 1].position) * (kRate / 2);
        const double posError = r.poseValid ? cv::norm(S.apply(r.pose.position) - f.truth[i].position) : -1;
        std::fprintf(stderr,
                     "trace seed %d t %.3f %s seg %d pos_err %.3f vel_err %.3f |v| %.2f scale %.3f +- %.3f %s\n",
                     (int)seed, r.t, voTrackingStatusName(r.status).c_str(), r.segment, posError,
                     cv::norm(S.R * l.velocity - vTrue), cv::norm(vTrue), l.scale, l.scaleSigma, r.eventText().c_str());
    }
}

RunOutcome runCase(const RenderedFlight& f, const DegradationOptions& d, bool imu, double margin, bool trace) {
    RunOutcome out;
    try {
        OmniVisualOdometry vo(f.camera, voOptions(imu, d), f.mask);
        const SequenceDegradation degradation(d);
        std::vector<double> times;
        for (const StampedPose& p : f.truth) times.push_back(p.t);
        const std::vector<double> delivered = degradation.frameTimes(times);
        const std::vector<ImuSample> samples = imu ? degradation.imu(f.imu) : std::vector<ImuSample>();
        Trajectory est;
        size_t k = 0;
        int maxSegment = -1;
        const double back = kBlackout + kWindow;
        double returnTime = -1;  // the first frame at or after the camera's return
        std::vector<TraceLine> traceLines;
        for (size_t i = 0; i < f.images.size(); ++i) {
            for (; k < samples.size() && samples[k].t <= times[i]; ++k)
                vo.feedImu(samples[k].t, samples[k].gyro, samples[k].acc);
            if (!degradation.keepFrame((int)i, times[i])) continue;
            Mat image = f.images[i].clone();
            degradation.degradeImage((int)i, times[i], image);
            const VoFrameResult& r = vo.feedImage(delivered[i], image);
            if (trace && vo.ekf().isInitialized())
                traceLines.push_back(
                    TraceLine{r, vo.ekf().state().v, vo.ekf().state().scale, std::sqrt(vo.ekf().covariance()(15, 15))});
            for (const StampedPose& p : r.backfill) out.finite = out.finite && finitePose(p);
            if (r.poseValid) {
                out.finite = out.finite && finitePose(r.pose) && std::isfinite(cv::norm(Mat(r.covariance)));
                if (est.empty() || r.pose.t > est.back().t) est.push_back(r.pose);
            }
            maxSegment = std::max(maxSegment, r.segment);
            if (r.t >= back - 1e-6 && returnTime < 0) returnTime = r.t;
            if (r.t >= back - 1e-6 && r.t <= back + kRecoverBy + 1e-6 && r.status == VoTrackingStatus::TRACKING &&
                out.trackingAfter < 0)
                out.trackingAfter = r.t - back;
            out.trackingAtEnd = r.status == VoTrackingStatus::TRACKING;
        }
        out.segments = maxSegment + 1;
        if (d.kind == DegradationCase::LENS_COVERED && imu) {
            out.errorBefore = errorAt(f, est, std::floor(kBlackout * kRate - 1e-9) / kRate);
            out.errorReturn = returnTime < 0 ? -1 : errorAt(f, est, returnTime);
            out.errorAfter = errorAt(f, est, std::round((back + kRecoverBy) * kRate) / kRate);
            out.recovered = out.trackedAgain() && out.errorWithin(margin);
            if (trace) printTrace(d.seed, f, est, traceLines);
        }
    } catch (const cv::Exception& e) {
        out.threw = true;
        out.finite = false;
        std::fprintf(stderr, "omnivo_degraded_bench: %s %s: %s\n", degradationCaseName(d.kind).c_str(),
                     imu ? "imu" : "vision", e.what());
    }
    return out;
}

struct Row {
    std::string name;
    bool imu;
    DegradationCase kind;
    bool fastYaw;
};

std::vector<Row> rows() {
    std::vector<Row> r;
    const DegradationCase camera[] = {DegradationCase::NONE,
                                      DegradationCase::BLACK_FRAMES,
                                      DegradationCase::BLANK_FRAMES,
                                      DegradationCase::OVEREXPOSED_FRAMES,
                                      DegradationCase::LENS_COVERED,
                                      DegradationCase::DROPPED_FRAMES,
                                      DegradationCase::DUPLICATE_TIMESTAMPS,
                                      DegradationCase::NONMONOTONIC_TIMESTAMPS};
    for (bool imu : {true, false}) {
        for (DegradationCase c : camera) r.push_back(Row{degradationCaseName(c), imu, c, false});
        r.push_back(Row{"fast-yaw", imu, DegradationCase::NONE, true});
    }
    for (DegradationCase c : {DegradationCase::IMU_GAP, DegradationCase::IMU_SPIKES, DegradationCase::IMU_SATURATION,
                              DegradationCase::CLOCK_JUMP})
        r.push_back(Row{degradationCaseName(c), true, c, false});
    return r;
}

/** The rows named in `cases` (comma-separated; empty: all), with the IMU only if imuOnly. */
std::vector<Row> selectRows(const std::string& cases, bool imuOnly) {
    const std::vector<Row> all = rows();
    std::vector<std::string> names;
    for (size_t begin = 0; begin <= cases.size() && !cases.empty();) {
        const size_t end = std::min(cases.find(',', begin), cases.size());
        names.push_back(cases.substr(begin, end - begin));
        begin = end + 1;
    }
    for (const std::string& name : names)
        if (std::none_of(all.begin(), all.end(), [&](const Row& r) { return r.name == name; }))
            throw rv::cli::BadInput{"--cases: unknown case '" + name + "'"};
    std::vector<Row> chosen;
    for (const Row& r : all)
        if ((!imuOnly || r.imu) && (names.empty() || std::count(names.begin(), names.end(), r.name)))
            chosen.push_back(r);
    return chosen;
}

bool isBlackoutWithImu(const Row& r) { return r.kind == DegradationCase::LENS_COVERED && r.imu; }

/** One line per blackout run with the IMU (or per failed one): which condition failed, the errors. */
void printBlackoutRuns(const std::vector<RunOutcome>& runs, int firstSeed, double margin, bool all) {
    std::printf(
        "\n| seed | recovered | failed | error before (m) | at the return (m) | %.0f s after (m) | "
        "tracking after the return (s) | VO segments |\n|---|---|---|---|---|---|---|---|\n",
        kRecoverBy);
    for (size_t s = 0; s < runs.size(); ++s) {
        const RunOutcome& o = runs[s];
        if (o.recovered && !all) continue;
        std::string failed = o.threw ? "threw" : "";
        if (!o.threw && !o.trackedAgain()) failed = "not tracking within 1 s";
        if (!o.threw && !o.errorWithin(margin)) failed += std::string(failed.empty() ? "" : ", ") + "error too big";
        std::printf("| %d | %s | %s | %.3f | %.3f | %.3f | %s | %d |\n", firstSeed + (int)s, o.recovered ? "yes" : "no",
                    failed.empty() ? "-" : failed.c_str(), o.errorBefore, o.errorReturn, o.errorAfter,
                    o.trackedAgain() ? format("%.2f", o.trackingAfter).c_str() : "-", o.segments);
    }
}

std::string cpuModel() {
    std::ifstream f("/proc/cpuinfo");
    for (std::string line; std::getline(f, line);)
        if (line.compare(0, 10, "model name") == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args =
        rv::cli::Args::fromNames(argc, argv, {"--seeds", "--frames", "--size", "--threads", "--margin", "--cases"},
                                 {"--imu-only", "--details", "--trace"});
    const bool trace = args.flag("--trace");
    const std::string seedRange = args.str("--seeds", "1-20");
    int first = 0, last = -1;
    char tail = 0;
    if (std::sscanf(seedRange.c_str(), "%d-%d%c", &first, &last, &tail) != 2 || first < 0 || last < first)
        throw rv::cli::BadInput{"--seeds must be A-B with 0 <= A <= B, got '" + seedRange + "'"};
    const int frames = (int)args.integer("--frames", 300, (long)((kBlackout + kWindow + kRecoverBy) * kRate) + 2, 3000);
    const int size = (int)args.integer("--size", 320, 128, 1024);
    const int threads = (int)args.integer("--threads", 2, 1, 64);
    const double margin = args.real("--margin", 0.15, 0, 10);
    const std::vector<Row> table = selectRows(args.str("--cases"), args.flag("--imu-only"));
    if (table.empty()) throw rv::cli::BadInput{"--cases and --imu-only leave no case to run"};
    const bool needYaw = std::any_of(table.begin(), table.end(), [](const Row& r) { return r.fastYaw; });
    const bool needPlain = std::any_of(table.begin(), table.end(), [](const Row& r) { return !r.fastYaw; });
    const int seeds = last - first + 1;
    std::vector<std::vector<RunOutcome>> outcomes(table.size(), std::vector<RunOutcome>(seeds));
    setNumThreads(threads);
    const int64 start = getTickCount();
    // One task per seed: its two renders, then every case (the odometry itself is single-threaded).
    parallel_for_(
        Range(0, seeds),
        [&](const Range& range) {
            for (int s = range.start; s < range.end; ++s) {
                const uint64 seed = (uint64)(first + s);
                // Only the flights the chosen cases need (a render is most of a run's time).
                std::unique_ptr<RenderedFlight> plain, yaw;
                if (needPlain) plain.reset(new RenderedFlight(render(seed, frames, size, false)));
                if (needYaw) yaw.reset(new RenderedFlight(render(seed, frames, size, true)));
                for (size_t r = 0; r < table.size(); ++r) {
                    DegradationOptions d;
                    d.kind = table[r].kind;
                    d.seed = seed;
                    d.start = kBlackout;
                    d.duration = table[r].kind == DegradationCase::IMU_GAP ? 0.5 : kWindow;
                    outcomes[r][s] = runCase(table[r].fastYaw ? *yaw : *plain, d, table[r].imu, margin, trace);
                }
                std::fprintf(stderr, "omnivo_degraded_bench: seed %d done\n", (int)seed);
            }
        },
        threads);
    const double seconds = (getTickCount() - start) / getTickFrequency();

    std::printf(
        "| case | IMU | finite poses | tracking at the end | recovered within %.0f s of the camera's return | "
        "VO segments (median, min-max) |\n|---|---|---|---|---|---|\n",
        kRecoverBy);
    for (size_t r = 0; r < table.size(); ++r) {
        int finite = 0, tracking = 0, recovered = 0;
        std::vector<double> segs, before, after;
        for (const RunOutcome& o : outcomes[r]) {
            finite += o.finite && !o.threw;
            tracking += o.trackingAtEnd;
            recovered += o.recovered;
            segs.push_back(o.segments);
            if (o.errorBefore >= 0) before.push_back(o.errorBefore);
            if (o.errorAfter >= 0) after.push_back(o.errorAfter);
        }
        const bool blackoutImu = isBlackoutWithImu(table[r]);
        const std::string recoveredText =
            blackoutImu ? format("%d / %d = %.0f %% (median error %.3f m before, %.3f m after)", recovered, seeds,
                                 100.0 * recovered / seeds, median(before), median(after))
                        : std::string("-");
        std::printf("| %s | %s | %d / %d = %.0f %% | %d / %d = %.0f %% | %s | %.0f, %.0f-%.0f |\n",
                    table[r].name.c_str(), table[r].imu ? "yes" : "no", finite, seeds, 100.0 * finite / seeds, tracking,
                    seeds, 100.0 * tracking / seeds, recoveredText.c_str(), median(segs),
                    *std::min_element(segs.begin(), segs.end()), *std::max_element(segs.begin(), segs.end()));
    }
    for (size_t r = 0; r < table.size(); ++r)
        if (isBlackoutWithImu(table[r])) printBlackoutRuns(outcomes[r], first, margin, args.flag("--details"));
    std::printf("\nCommand: omnivo_degraded_bench --seeds %s --frames %d --size %d --threads %d --margin %g%s%s%s%s\n",
                seedRange.c_str(), frames, size, threads, margin, args.has("--cases") ? " --cases " : "",
                args.str("--cases").c_str(), args.flag("--imu-only") ? " --imu-only" : "",
                args.flag("--details") ? " --details" : "");
    std::printf(
        "Office flight, first %.1f s, %d x %d, no supersampling, IMU preset good (200 Hz); degradation window "
        "%.0f-%.0f s (IMU gap: 0.5 s); recovered = tracking again within %.0f s of the camera's return and "
        "position error then <= 2 x the error before the blackout + %.2f m (se3 alignment on the poses "
        "before the blackout)\n",
        frames / kRate, size, size, kBlackout, kBlackout + kWindow, kRecoverBy, margin);
    std::printf("Machine: %d cores (nproc), %s, OpenCV %s; wall time %.0f s\n", getNumberOfCPUs(), cpuModel().c_str(),
                CV_VERSION, seconds);
    return rv::cli::kOk;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_degraded_bench", [&] { return run(argc, argv); });
}
