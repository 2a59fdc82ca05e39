// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_vo_memory: memory of OmniVisualOdometry over a long run (issue #5: flat over 10^4 frames).
// Feeds the frames of a sequence again and again (timestamps keep increasing; each wrap-around is a jump the VO
// recovers from) and prints the process's resident set and heap in use after every block of frames.
//   omnivo_vo_memory --sequence DIR [--frames N] [--block N] [--imu]
#include "opencv2/omnidata.hpp"
#include "opencv2/omnieval.hpp"
#include "opencv2/omnisim/flight.hpp"  // omni_sim's camera rig, the fallback without cam0/sensor.yaml
#include "opencv2/omnivio.hpp"
#include "robovision/cli.hpp"
#include <malloc.h>
#include <cstdio>
#include <fstream>
#include <string>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnivio;
using cv::omnisim::Flight;

namespace {

long residentKiB() {
    std::ifstream in("/proc/self/status");
    std::string key;
    long value = 0;
    while (in >> key) {
        if (key == "VmRSS:") {
            in >> value;
            return value;
        }
        std::getline(in, key);
    }
    return -1;
}

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args = rv::cli::Args::fromNames(argc, argv, {"--sequence", "--frames", "--block"}, {"--imu"});
    const std::string folder = args.required("--sequence");
    const long frames = args.integer("--frames", 10000, 1, 100000000L);
    const long block = args.integer("--block", 1000, 1, 100000000L);
    const bool imu = args.flag("--imu");
    setNumThreads(1);
    const OmniSequence seq = OmniSequence::open(folder);
    if (!seq.camera) throw rv::cli::BadInput{"the sequence has no calibration"};
    std::vector<Mat> images;  // decoded once, so only the VO's memory changes
    for (size_t i = 0; i < seq.frames.size(); ++i) images.push_back(seq.image(i));
    const std::vector<ImuSample> samples =
        imu && !seq.imuCsv.empty() ? readImuCsv(seq.imuCsv) : std::vector<ImuSample>();
    OmniVoOptions o;
    o.useImu = imu && !samples.empty();
    Flight::cameraToBody(o.ekf.R_BC, o.ekf.t_BC);
    OmniVisualOdometry vo(*seq.camera, o, seq.mask);
    const double period = seq.frames.back().t + 1.0;  // one loop of the sequence plus a 1 s gap
    std::printf("| frames | resident MiB | heap in use MiB | cloud points | state |\n|---|---|---|---|---|\n");
    size_t k = 0;
    for (long n = 0; n < frames; ++n) {
        const size_t i = (size_t)n % images.size();
        const double loop = (double)(n / (long)images.size());
        const double t = seq.frames[i].t + loop * period;
        if (i == 0) k = 0;
        for (; o.useImu && k < samples.size() && samples[k].t <= seq.frames[i].t; ++k)
            vo.feedImu(samples[k].t + loop * period, samples[k].gyro, samples[k].acc);
        const VoFrameResult& r = vo.feedImage(t, images[i]);
        if ((n + 1) % block == 0) {
            const struct mallinfo2 mi = mallinfo2();
            std::printf("| %ld | %.1f | %.1f | %d | %s |\n", n + 1, residentKiB() / 1024.0, mi.uordblks / 1048576.0,
                        vo.cloud().size(), voStateName(r.state).c_str());
            std::fflush(stdout);
        }
    }
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_vo_memory", [&] { return run(argc, argv); });
}
