// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_vo_cpu: thread CPU time per frame of OmniVisualOdometry (vision only, one OpenCV thread), the figure
// that stays comparable when other work shares the machine (wall clock does not). Decodes the sequence's images
// first, then times every feedImage() with CLOCK_THREAD_CPUTIME_ID and prints one Markdown table row:
// mean, 99th percentile and maximum over the frames.
//   omnivo_vo_cpu --sequence DIR [--frames N] [--method inverse|forward] [--hand-on-anchors] [--n6]
#include "opencv2/omnidata.hpp"
#include "opencv2/omnivio.hpp"
#include "robovision/cli.hpp"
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

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args =
        rv::cli::Args::fromNames(argc, argv, {"--sequence", "--frames", "--method"}, {"--hand-on-anchors", "--n6"});
    const std::string folder = args.required("--sequence");
    const std::string method = args.choice("--method", {"inverse", "forward"}, "inverse");
    const long frames = args.integer("--frames", -1, 1, 100000000L);  // -1 (absent): all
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
    std::vector<Mat> images;
    for (size_t i = 0; i < n; ++i) images.push_back(seq.image(i));
    setNumThreads(1);
    OmniVisualOdometry vo(*seq.camera, o, seq.mask);
    std::vector<double> ms;
    for (size_t i = 0; i < n; ++i) {
        const double t0 = threadCpuMs();
        vo.feedImage(seq.frames[i].t, images[i]);
        ms.push_back(threadCpuMs() - t0);
    }
    double sum = 0;
    for (double v : ms) sum += v;
    std::sort(ms.begin(), ms.end());
    const size_t p99 = std::min(ms.size() - 1, (size_t)(0.99 * (double)ms.size()));
    std::printf("| %s | %s | %zu | %.2f | %.2f | %.2f |\n", folder.c_str(), method.c_str(), n, sum / (double)n, ms[p99],
                ms.back());
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_vo_cpu", [&] { return run(argc, argv); });
}
