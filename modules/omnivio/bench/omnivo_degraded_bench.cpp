// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_degraded_bench: OmniVisualOdometry on degraded sensor data over many seeds (issue #17). For each seed it
// renders the first seconds of the office flight (scene, IMU noise and degradation from the seed), runs every case
// of cv::omnisim::SequenceDegradation (and a sudden fast yaw) with and without the IMU, and prints per case:
// the runs finishing with finite poses, the runs tracking at the end, after a 2 s blackout with the IMU the runs
// recovered within 1 s of the camera's return, and without the IMU the number of VO segments.
//   omnivo_degraded_bench [--seeds A-B] [--frames N] [--size PX] [--threads N] [--margin M]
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
    double errorBefore = -1, errorAfter = -1;  // blackout runs: at the last frame before and kRecoverBy after
};

bool finitePose(const StampedPose& p) {
    return std::isfinite(cv::norm(p.position)) &&
           std::isfinite(p.orientation.w + p.orientation.x + p.orientation.y + p.orientation.z);
}

/** Position error at time t after an se3 alignment on the estimate before the blackout (-1: no pose then). */
double errorAt(const RenderedFlight& f, const Trajectory& est, double t) {
    Trajectory head;
    for (const StampedPose& p : est)
        if (p.t < kBlackout) head.push_back(p);
    if (head.size() < 3) return -1;
    const Similarity S = evaluateTrajectory(f.truth, head, Alignment::SE3).transform;
    for (const StampedPose& p : est)
        if (std::abs(p.t - t) < 1e-6)
            return cv::norm(S.apply(p.position) - f.truth[(size_t)std::lround(t * kRate)].position);
    return -1;
}

RunOutcome runCase(const RenderedFlight& f, const DegradationOptions& d, bool imu, double margin) {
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
        bool trackedAgain = false;
        const double back = kBlackout + kWindow;
        for (size_t i = 0; i < f.images.size(); ++i) {
            for (; k < samples.size() && samples[k].t <= times[i]; ++k)
                vo.feedImu(samples[k].t, samples[k].gyro, samples[k].acc);
            if (!degradation.keepFrame((int)i, times[i])) continue;
            Mat image = f.images[i].clone();
            degradation.degradeImage((int)i, times[i], image);
            const VoFrameResult& r = vo.feedImage(delivered[i], image);
            for (const StampedPose& p : r.backfill) out.finite = out.finite && finitePose(p);
            if (r.poseValid) {
                out.finite = out.finite && finitePose(r.pose) && std::isfinite(cv::norm(Mat(r.covariance)));
                if (est.empty() || r.pose.t > est.back().t) est.push_back(r.pose);
            }
            maxSegment = std::max(maxSegment, r.segment);
            if (r.t >= back && r.t <= back + kRecoverBy + 1e-6 && r.status == VoTrackingStatus::TRACKING)
                trackedAgain = true;
            out.trackingAtEnd = r.status == VoTrackingStatus::TRACKING;
        }
        out.segments = maxSegment + 1;
        if (d.kind == DegradationCase::LENS_COVERED && imu) {
            out.errorBefore = errorAt(f, est, std::floor(kBlackout * kRate - 1e-9) / kRate);
            out.errorAfter = errorAt(f, est, std::round((back + kRecoverBy) * kRate) / kRate);
            out.recovered = trackedAgain && out.errorBefore >= 0 && out.errorAfter >= 0 &&
                            out.errorAfter <= 2 * out.errorBefore + margin;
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
        rv::cli::Args::fromNames(argc, argv, {"--seeds", "--frames", "--size", "--threads", "--margin"}, {});
    const std::string seedRange = args.str("--seeds", "1-20");
    int first = 0, last = -1;
    char tail = 0;
    if (std::sscanf(seedRange.c_str(), "%d-%d%c", &first, &last, &tail) != 2 || first < 0 || last < first)
        throw rv::cli::BadInput{"--seeds must be A-B with 0 <= A <= B, got '" + seedRange + "'"};
    const int frames = (int)args.integer("--frames", 300, (long)((kBlackout + kWindow + kRecoverBy) * kRate) + 2, 3000);
    const int size = (int)args.integer("--size", 320, 128, 1024);
    const int threads = (int)args.integer("--threads", 2, 1, 64);
    const double margin = args.real("--margin", 0.15, 0, 10);
    const std::vector<Row> table = rows();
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
                const RenderedFlight plain = render(seed, frames, size, false), yaw = render(seed, frames, size, true);
                for (size_t r = 0; r < table.size(); ++r) {
                    DegradationOptions d;
                    d.kind = table[r].kind;
                    d.seed = seed;
                    d.start = kBlackout;
                    d.duration = table[r].kind == DegradationCase::IMU_GAP ? 0.5 : kWindow;
                    outcomes[r][s] = runCase(table[r].fastYaw ? yaw : plain, d, table[r].imu, margin);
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
        const bool blackoutImu = table[r].kind == DegradationCase::LENS_COVERED && table[r].imu;
        const std::string recoveredText =
            blackoutImu ? format("%d / %d = %.0f %% (median error %.3f m before, %.3f m after)", recovered, seeds,
                                 100.0 * recovered / seeds, median(before), median(after))
                        : std::string("-");
        std::printf("| %s | %s | %d / %d = %.0f %% | %d / %d = %.0f %% | %s | %.0f, %.0f-%.0f |\n",
                    table[r].name.c_str(), table[r].imu ? "yes" : "no", finite, seeds, 100.0 * finite / seeds, tracking,
                    seeds, 100.0 * tracking / seeds, recoveredText.c_str(), median(segs),
                    *std::min_element(segs.begin(), segs.end()), *std::max_element(segs.begin(), segs.end()));
    }
    std::printf("\nCommand: omnivo_degraded_bench --seeds %s --frames %d --size %d --threads %d --margin %g\n",
                seedRange.c_str(), frames, size, threads, margin);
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
