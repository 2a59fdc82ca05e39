// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_vo_cpu: thread CPU time per frame of OmniVisualOdometry (one OpenCV thread), the figure that stays
// comparable when other work shares the machine (wall clock does not). Decodes the sequence's images first, then
// times every frame with CLOCK_THREAD_CPUTIME_ID and prints a Markdown table (header and one row): thread CPU mean,
// 99th percentile and maximum over the frames, then the mean / p99 of each stage of VoFrameResult::timing (wall
// clock inside feedImage: on one thread of an idle core close to its CPU time, inflated by preemption on a busy one).
// With --imu the sequence's imu0/data.csv is fed as omnivo_run --imu feeds it (every sample up to the frame's stamp,
// the rig from the sequence's sensor.yaml files) and a frame's time includes the feedImu() calls before it.
//   omnivo_vo_cpu --sequence DIR [--frames N] [--method inverse|forward] [--imu] [--hand-on-anchors] [--n6]
#include "opencv2/omnidata.hpp"
#include "opencv2/omnivio.hpp"
#include "robovision/cli.hpp"
#include "../tools/sequence_rig.hpp"
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnivio;

namespace {

double threadCpuMs() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/** Per-frame values of one column: mean and 99th percentile (the value below which 99 % of the frames fall). */
struct Column {
    std::vector<double> values;
    double mean() const {
        double sum = 0;
        for (double v : values) sum += v;
        return values.empty() ? 0 : sum / (double)values.size();
    }
    double quantile(double q) const {
        if (values.empty()) return 0;
        std::vector<double> s = values;
        std::sort(s.begin(), s.end());
        return s[std::min(s.size() - 1, (size_t)(q * (double)s.size()))];
    }
};

/** The IMU samples of the sequence up to time t into the odometry, from index next on (omnivo_run's feeding: up to
    the frame stamp plus a positive EKF time offset). */
void feedImuUntil(OmniVisualOdometry& vo, const std::vector<ImuSample>& imu, double t, size_t& next) {
    const double until = t + std::max(0.0, vo.ekf().timeOffset());
    for (; next < imu.size() && imu[next].t <= until; ++next) vo.feedImu(imu[next].t, imu[next].gyro, imu[next].acc);
}

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args = rv::cli::Args::fromNames(argc, argv, {"--sequence", "--frames", "--method"},
                                                        {"--hand-on-anchors", "--n6", "--imu"});
    const std::string folder = args.required("--sequence");
    const std::string method = args.choice("--method", {"inverse", "forward"}, "inverse");
    const long frames = args.integer("--frames", -1, 1, 100000000L);  // -1 (absent): all
    const bool useImu = args.flag("--imu");
    OmniVoOptions o;
    o.window.method = parseMotionMethod(method);
    o.keepAnchors = !args.flag("--hand-on-anchors");
    if (args.flag("--n6")) {  // the thesis' N + 6 solve on every frame, no window refinement
        o.refineKeyframeInterval = 0;
        o.window.anchorRay = AnchorRay::EXACT;
    }
    const OmniSequence seq = OmniSequence::open(folder);
    if (!seq.camera) throw rv::cli::BadInput{"the sequence has no calibration"};
    const size_t n = frames < 0 ? seq.frames.size() : std::min(seq.frames.size(), (size_t)frames);
    if (n == 0) throw rv::cli::BadInput{"the sequence has no frames"};
    std::vector<ImuSample> imu;
    if (useImu) {
        if (seq.imuCsv.empty()) throw rv::cli::BadInput{"--imu: the sequence has no imu0/data.csv"};
        if (!rv::omnitools::setSequenceRig("", "", seq, o).transformFound)
            throw rv::cli::BadInput{"--imu: the sequence has no cam0/sensor.yaml (the camera-to-IMU transform)"};
        imu = readImuCsv(seq.imuCsv);
        o.useImu = true;
    }
    std::vector<Mat> images;
    for (size_t i = 0; i < n; ++i) images.push_back(seq.image(i));
    setNumThreads(1);
    OmniVisualOdometry vo(*seq.camera, o, seq.mask);
    Column cpu, features, flow, motion, depth, fusion;
    size_t imuNext = 0;
    for (size_t i = 0; i < n; ++i) {
        const double t0 = threadCpuMs();
        feedImuUntil(vo, imu, seq.frames[i].t, imuNext);
        const VoFrameTiming timing = vo.feedImage(seq.frames[i].t, images[i]).timing;
        cpu.values.push_back(threadCpuMs() - t0);
        features.values.push_back(timing.featuresMs);
        flow.values.push_back(timing.flowMs);
        motion.values.push_back(timing.motionMs);
        depth.values.push_back(timing.depthMs);
        fusion.values.push_back(timing.fusionMs);
    }
    std::printf(
        "| sequence | method | frames | thread CPU ms mean | p99 | max | features ms mean / p99 | flow | motion | "
        "depth | fusion |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::printf("| %s | %s%s | %zu | %.2f | %.2f | %.2f |", folder.c_str(), method.c_str(), useImu ? "+imu" : "", n,
                cpu.mean(), cpu.quantile(0.99), cpu.quantile(1.0));
    for (const Column* c : {&features, &flow, &motion, &depth, &fusion})
        std::printf(" %.2f / %.2f |", c->mean(), c->quantile(0.99));
    std::printf("\n");
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_vo_cpu", [&] { return run(argc, argv); });
}
