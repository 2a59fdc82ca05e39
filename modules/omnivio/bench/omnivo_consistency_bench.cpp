// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_consistency_bench: consistency of the fused EKF of OmniVisualOdometry (issue #19) over many seeds. For each
// flight and seed it renders the flight (320 x 320 by default, no supersampling; scene, image noise and IMU noise from
// the seed), runs the odometry with the IMU and, every frame the EKF is fused, takes the NEES of its position,
// velocity and attitude against the simulator's truth (ekfNees, in the EKF's world: the start's position and yaw)
// and the NIS of every VO update (ImuEkfOptions::updateObserver). It prints per flight the NEES averaged over the runs
// at each frame with the two-sided chi-square interval of that average (omnieval::chiSquareMeanInterval of dof N over
// N runs) and the share of the frames inside it, and the mean NIS with its interval over all updates.
//   omnivo_consistency_bench [--flights office_eight,fast_yaw] [--seeds A-B] [--frames N] [--size PX] [--threads N]
//                            [--vision-cov-scale X] [--drift-rate X] [--rotation-drift X] [--timeline S]
//                            [--keyframes-only] [--time-offset S] [--online-time-offset] [--per-seed]
// --vision-cov-scale, --drift-rate, --rotation-drift and --keyframes-only set OmniVoOptions::visionCovarianceScale,
// visionDriftRate, visionRotationDrift and fuseKeyframesOnly (the defaults otherwise); --timeline S prints the run-averaged NEES and NIS per S seconds.
// --time-offset S moves the IMU stamps by S (the IMU clock ahead of the camera's: omni_sim --time-offset), and
// --online-time-offset estimates it in the EKF (ImuEkfOptions::estimateTimeOffset; its end value per seed).
// Seeds: 21-25 tune (any setting chosen with this bench), 1-10 report (the README's tables).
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
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;
using namespace cv::omnivio;
using namespace cv::omnivio::test_support;

namespace {

const double kRate = 30;  // camera Hz

/** What one run gives per frame (NaN where the EKF was not fused) and over its updates. */
struct RunRecord {
    std::vector<double> t;
    std::vector<EkfNees> nees;
    std::vector<double> yawNees;  // NEES of the heading alone (1 dof): the world-z part of the attitude error
    std::vector<bool> valid;
    ChiSquareMean nis6, nis3;  // the VO pose updates (6 dof) and those fusing only the rotation (3 dof)
    std::vector<double> nisTime, nisValue;
    std::vector<int> nisDof;
    int gated = 0, updates = 0, restarts = 0;
    double timeOffset = 0, timeOffsetSigma = 0;  // the EKF's t_d at the end
    bool abandoned = false, threw = false;
};

/** The truth of a frame time in the EKF's world: its origin and heading are the body's at the start (the static
    initialisation sets position 0 and yaw 0). */
struct EkfWorld {
    Matx33d R;  // true world -> EKF world (a rotation about z)
    Vec3d origin;
    explicit EkfWorld(const FlightState& start) : origin(start.position) {
        const double yaw = std::atan2(start.R(1, 0), start.R(0, 0));
        R = Matx33d(std::cos(yaw), std::sin(yaw), 0, -std::sin(yaw), std::cos(yaw), 0, 0, 0, 1);
    }
};

struct BenchOptions {
    int frames = 0, size = 320;
    double covScale = -1, driftRate = -1, rotationDrift = -1;
    bool keyframesOnly = false;
    double timeOffset = 0;          // the IMU clock runs ahead of the camera's by this (s; IMU = camera + t_d)
    bool onlineTimeOffset = false;  // ImuEkfOptions::estimateTimeOffset
};

OmniVoOptions voOptions(const BenchOptions& b) {
    OmniVoOptions o = smallImageOptions(true);
    if (b.covScale > 0) o.visionCovarianceScale = b.covScale;
    if (b.driftRate >= 0) o.visionDriftRate = b.driftRate;
    if (b.rotationDrift >= 0) o.visionRotationDrift = b.rotationDrift;
    o.fuseKeyframesOnly = b.keyframesOnly;
    o.ekf.estimateTimeOffset = b.onlineTimeOffset;
    return o;
}

/** NEES of the heading: the world-z component of the attitude error R_est dtheta, with its variance. The heading
    is not observable with a VO of its own frame: its error is the VO's rotation drift. */
double headingNees(const ImuEkf& ekf, const Matx33d& trueRotation) {
    const Matx33d R = ekf.state().q.toRotMat3x3();
    const Vec3d dtheta = omnieval::logSO3(R.t() * trueRotation);
    const Matx<double, 16, 16> P = ekf.covariance();
    const Matx33d Ptheta = P.get_minor<3, 3>(6, 6);
    const Vec3d z = R.t() * Vec3d(0, 0, 1);  // world z in the body frame: yaw error = z . dtheta
    const double var = z.dot(Ptheta * z);
    return var > 0 ? std::pow(z.dot(dtheta), 2) / var : 0.0;
}

RunRecord runSeed(SceneType scene, uint64 seed, const BenchOptions& b) {
    const Flight flight(scene);
    const int frames = b.frames > 0 ? b.frames : (int)std::floor(flight.duration() * kRate) + 1;
    RenderSeeds seeds;
    seeds.scene = seed;
    seeds.imageBase = seed * 100003;
    seeds.imu = seed + 1;
    const RenderedFlight f(scene, frames, b.size, "good", &flight, seeds);
    RunRecord rec;
    OmniVoOptions o = voOptions(b);
    o.ekf.updateObserver = [&rec](const ImuEkfUpdate& u) {
        ++rec.updates;
        rec.gated += u.accepted ? 0 : 1;
        (u.dof == 6 ? rec.nis6 : rec.nis3).add(u.nis, u.dof);
        rec.nisTime.push_back(u.t);
        rec.nisValue.push_back(u.nis);
        rec.nisDof.push_back(u.dof);
    };
    const EkfWorld world(flight.state(o.imuInitSeconds));
    try {
        OmniVisualOdometry vo(f.camera, o, f.mask);
        size_t k = 0;
        for (int i = 0; i < frames; ++i) {
            // The IMU up to the frame's stamp plus a positive offset estimate, as omnivo_run feeds it.
            const double ahead = std::max(0.0, vo.ekf().timeOffset());
            for (; k < f.imu.size() && f.imu[k].t + b.timeOffset <= f.truth[i].t + ahead; ++k)
                vo.feedImu(f.imu[k].t + b.timeOffset, f.imu[k].gyro, f.imu[k].acc);
            const VoFrameResult& r = vo.feedImage(f.truth[i].t, f.images[i]);
            rec.restarts += r.hasEvent(VoEventType::SCALE_RESTART) || r.hasEvent(VoEventType::FUSION_INCONSISTENT);
            rec.abandoned = rec.abandoned || r.hasEvent(VoEventType::FUSION_ABANDONED);
            const ImuEkf& ekf = vo.ekf();
            const bool fused = vo.isFusingImu() && ekf.isInitialized() && ekf.hasVisionFrame();
            rec.t.push_back(f.truth[i].t);
            rec.valid.push_back(fused);
            rec.nees.emplace_back();
            rec.yawNees.push_back(0);
            if (!fused) continue;
            const FlightState st =
                flight.state(std::min(flight.duration(), std::max(0.0, ekf.state().t - b.timeOffset)));
            rec.nees.back() = ekfNees(ekf.state(), ekf.covariance(), world.R * (st.position - world.origin),
                                      world.R * st.R, world.R * st.velocity);
            rec.yawNees.back() = headingNees(ekf, world.R * st.R);
        }
        rec.timeOffset = vo.ekf().timeOffset();
        rec.timeOffsetSigma = vo.ekf().timeOffsetSigma();
    } catch (const cv::Exception& e) {
        rec.threw = true;
        std::fprintf(stderr, "omnivo_consistency_bench: %s seed %d: %s\n", sceneName(scene).c_str(), (int)seed,
                     e.what());
    }
    return rec;
}

/** Per frame, the NEES of one component averaged over the runs fused then, against its interval. */
struct FrameAverages {
    int frames = 0, inside = 0, above = 0;
    double meanOfAverages = 0;
};

/** A per-frame NEES of a run: one of EkfNees's fields, or the heading's (field null). */
double neesValue(const RunRecord& r, size_t i, double EkfNees::*field) {
    return field ? r.nees[i].*field : r.yawNees[i];
}

FrameAverages averageOverRuns(const std::vector<RunRecord>& runs, double EkfNees::*field, double dof, double from = -1,
                              double to = 1e18) {
    FrameAverages out;
    size_t n = 0;
    for (const RunRecord& r : runs) n = std::max(n, r.t.size());
    for (size_t i = 0; i < n; ++i) {
        ChiSquareMean m;
        double t = -1;
        for (const RunRecord& r : runs)
            if (i < r.t.size() && r.valid[i]) {
                m.add(neesValue(r, i, field), dof);
                t = r.t[i];
            }
        if (m.count == 0 || t < from || t >= to) continue;
        ++out.frames;
        const ChiSquareInterval iv = m.interval();
        out.inside += iv.contains(m.mean());
        out.above += m.mean() > iv.upper;
        out.meanOfAverages += m.mean();
    }
    if (out.frames) out.meanOfAverages /= out.frames;
    return out;
}

std::string neesCell(const std::vector<RunRecord>& runs, double EkfNees::*field, double dof, double from = -1,
                     double to = 1e18) {
    const FrameAverages a = averageOverRuns(runs, field, dof, from, to);
    if (a.frames == 0) return "-";
    return format("%.2f (%d %% in, %d %% above)", a.meanOfAverages, (int)std::lround(100.0 * a.inside / a.frames),
                  (int)std::lround(100.0 * a.above / a.frames));
}

std::string nisCell(const ChiSquareMean& m) {
    if (m.count == 0) return "-";
    const ChiSquareInterval iv = m.interval();
    return format("%.2f [%.2f, %.2f] (%d)", m.mean(), iv.lower, iv.upper, m.count);
}

void merge(ChiSquareMean& into, const ChiSquareMean& m) {
    into.count += m.count;
    into.sum += m.sum;
    into.dof += m.dof;
}

void printFlight(const std::string& name, const std::vector<RunRecord>& runs, double timeline, bool perSeed,
                 int firstSeed) {
    int fused = 0, restarts = 0, gated = 0, updates = 0, abandoned = 0;
    ChiSquareMean nis6, nis3;
    for (const RunRecord& r : runs) {
        fused += !r.threw && !r.abandoned;
        restarts += r.restarts;
        gated += r.gated;
        updates += r.updates;
        abandoned += r.abandoned;
        merge(nis6, r.nis6);
        merge(nis3, r.nis3);
    }
    const int N = (int)runs.size();
    const ChiSquareInterval b3 = chiSquareMeanInterval(3.0 * N, N), b9 = chiSquareMeanInterval(9.0 * N, N);
    std::printf("\n%s, %d runs (fused to the end: %d; fusion abandoned: %d; restarts: %d; updates gated: %d of %d)\n\n",
                name.c_str(), N, fused, abandoned, restarts, gated, updates);
    std::printf(
        "| NEES averaged over the runs | expected | 95 %% interval of the %d-run average | mean over the frames "
        "(share of frames inside, above) |\n|---|---|---|---|\n",
        N);
    std::printf("| position, velocity, attitude (9 dof) | 9 | [%.2f, %.2f] | %s |\n", b9.lower, b9.upper,
                neesCell(runs, &EkfNees::pose, 9).c_str());
    std::printf("| position (3 dof) | 3 | [%.2f, %.2f] | %s |\n", b3.lower, b3.upper,
                neesCell(runs, &EkfNees::position, 3).c_str());
    std::printf("| velocity (3 dof) | 3 | [%.2f, %.2f] | %s |\n", b3.lower, b3.upper,
                neesCell(runs, &EkfNees::velocity, 3).c_str());
    std::printf("| attitude (3 dof) | 3 | [%.2f, %.2f] | %s |\n", b3.lower, b3.upper,
                neesCell(runs, &EkfNees::attitude, 3).c_str());
    const ChiSquareInterval b1 = chiSquareMeanInterval(1.0 * N, N);
    std::printf("| heading (1 dof, part of the attitude) | 1 | [%.2f, %.2f] | %s |\n", b1.lower, b1.upper,
                neesCell(runs, nullptr, 1).c_str());
    std::printf("\n| NIS of the VO updates | expected | mean [95 %% interval] (updates) |\n|---|---|---|\n");
    std::printf("| pose (6 dof) | 6 | %s |\n| rotation only (3 dof) | 3 | %s |\n", nisCell(nis6).c_str(),
                nisCell(nis3).c_str());
    if (timeline > 0) {
        double end = 0;
        for (const RunRecord& r : runs)
            if (!r.t.empty()) end = std::max(end, r.t.back());
        std::printf(
            "\n| time (s) | NEES 9 dof | position | velocity | attitude | heading | NIS 6 dof "
            "|\n|---|---|---|---|---|---|---|\n");
        for (double from = 0; from < end; from += timeline) {
            ChiSquareMean nis;
            for (const RunRecord& r : runs)
                for (size_t i = 0; i < r.nisTime.size(); ++i)
                    if (r.nisDof[i] == 6 && r.nisTime[i] >= from && r.nisTime[i] < from + timeline)
                        nis.add(r.nisValue[i], 6);
            std::printf("| %.0f-%.0f | %s | %s | %s | %s | %s | %s |\n", from, from + timeline,
                        neesCell(runs, &EkfNees::pose, 9, from, from + timeline).c_str(),
                        neesCell(runs, &EkfNees::position, 3, from, from + timeline).c_str(),
                        neesCell(runs, &EkfNees::velocity, 3, from, from + timeline).c_str(),
                        neesCell(runs, &EkfNees::attitude, 3, from, from + timeline).c_str(),
                        neesCell(runs, nullptr, 1, from, from + timeline).c_str(), nisCell(nis).c_str());
        }
    }
    if (!perSeed) return;
    std::printf(
        "\n| seed | frames fused | mean NEES 9 dof | RMS position error (m) | mean NIS 6 dof | gated | restarts "
        "| EKF time offset ms (sigma) |\n|---|---|---|---|---|---|---|---|\n");
    for (int s = 0; s < N; ++s) {
        const RunRecord& r = runs[s];
        int n = 0;
        double nees = 0, err2 = 0;
        for (size_t i = 0; i < r.t.size(); ++i)
            if (r.valid[i]) {
                ++n;
                nees += r.nees[i].pose;
                err2 += r.nees[i].positionError * r.nees[i].positionError;
            }
        std::printf("| %d | %d | %.2f | %.3f | %.2f | %d | %d%s | %.2f (%.2f) |\n", firstSeed + s, n,
                    n ? nees / n : 0.0, n ? std::sqrt(err2 / n) : 0.0, r.nis6.mean(), r.gated, r.restarts,
                    r.abandoned ? " (abandoned)" : "", 1e3 * r.timeOffset, 1e3 * r.timeOffsetSigma);
    }
}

std::vector<SceneType> parseFlights(const std::string& text) {
    std::vector<SceneType> out;
    for (size_t begin = 0; begin <= text.size();) {
        const size_t end = std::min(text.find(',', begin), text.size());
        const std::string name = text.substr(begin, end - begin);
        try {
            out.push_back(parseScene(name));
        } catch (const cv::Exception&) {
            throw rv::cli::BadInput{"--flights: unknown flight '" + name + "'"};
        }
        begin = end + 1;
    }
    return out;
}

std::string cpuModel() {
    std::ifstream f("/proc/cpuinfo");
    for (std::string line; std::getline(f, line);)
        if (line.compare(0, 10, "model name") == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args =
        rv::cli::Args::fromNames(argc, argv,
                                 {"--flights", "--seeds", "--frames", "--size", "--threads", "--vision-cov-scale",
                                  "--drift-rate", "--rotation-drift", "--timeline", "--time-offset"},
                                 {"--per-seed", "--keyframes-only", "--online-time-offset"});
    const std::string seedRange = args.str("--seeds", "1-10");
    int first = 0, last = -1;
    char tail = 0;
    if (std::sscanf(seedRange.c_str(), "%d-%d%c", &first, &last, &tail) != 2 || first < 0 || last < first)
        throw rv::cli::BadInput{"--seeds must be A-B with 0 <= A <= B, got '" + seedRange + "'"};
    const std::vector<SceneType> flights = parseFlights(args.str("--flights", "office_eight,fast_yaw"));
    BenchOptions b;
    b.frames = (int)args.integer("--frames", 0, 0, 100000);
    b.size = (int)args.integer("--size", 320, 128, 1024);
    b.covScale = args.real("--vision-cov-scale", -1, 1e-3, 1e6);
    b.driftRate = args.real("--drift-rate", -1, 0, 1);
    b.rotationDrift = args.real("--rotation-drift", -1, 0, 1);
    b.keyframesOnly = args.flag("--keyframes-only");
    b.timeOffset = args.real("--time-offset", 0, -0.1, 0.1);
    b.onlineTimeOffset = args.flag("--online-time-offset");
    const double timeline = args.real("--timeline", 0, 0.1, 1e4);
    const int threads = (int)args.integer("--threads", 2, 1, 64);
    const int seeds = last - first + 1;
    setNumThreads(threads);  // one run per thread (the renders inside a run are then serial: nested parallel_for_)
    const int64 start = getTickCount();
    std::printf("Command: %s\n", args.commandLine().c_str());
    for (SceneType scene : flights) {
        std::vector<RunRecord> runs(seeds);
        parallel_for_(
            Range(0, seeds),
            [&](const Range& range) {
                for (int s = range.start; s < range.end; ++s) {
                    runs[s] = runSeed(scene, (uint64)(first + s), b);
                    std::fprintf(stderr, "omnivo_consistency_bench: %s seed %d done\n", sceneName(scene).c_str(),
                                 first + s);
                }
            },
            threads);
        printFlight(sceneName(scene) + " with the IMU (seeds " + seedRange + ")", runs, timeline,
                    args.flag("--per-seed"), first);
    }
    const double seconds = (getTickCount() - start) / getTickFrequency();
    std::printf(
        "\n%d x %d, no supersampling, camera 30 Hz, IMU preset good (200 Hz), the unit tests' small-image "
        "options; NEES every frame the EKF is fused (after the VO's first initialisation)\n",
        b.size, b.size);
    std::printf("Machine: %d cores (nproc), %s, OpenCV %s; wall time %.0f s\n", getNumberOfCPUs(), cpuModel().c_str(),
                CV_VERSION, seconds);
    return rv::cli::kOk;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_consistency_bench", [&] { return run(argc, argv); });
}
