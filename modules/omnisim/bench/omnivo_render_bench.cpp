// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Render speed of omni_sim's ray caster: seconds per 480x480 frame with 2x2 supersampling (issue #4 target:
// <= 0.1 s on 2 cores). Prints a Markdown table with the machine and command.
//   omnivo_render_bench [--frames N] [--threads T] [--size PX] [--supersample K]
#include "robovision/cli.hpp"
#include "opencv2/omnisim.hpp"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;

static std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

static int run(int argc, char** argv) {
    const rv::cli::Args args =
        rv::cli::Args::fromNames(argc, argv, {"--frames", "--threads", "--size", "--supersample"}, {});
    const int frames = (int)args.integer("--frames", 20, 1, 100000);
    const int threads = (int)args.integer("--threads", 2, 1, 256);
    const int size = (int)args.integer("--size", 480, 16, 8192);
    const int ss = (int)args.integer("--supersample", 2, 1, 4);
    const std::string command = args.commandLine();
    setNumThreads(threads);
    const HyperbolicMirrorParams p = HyperbolicMirrorParams::standardForSize(size);
    RenderOptions ro;
    ro.supersample = ss;
    const OmniRenderer renderer(HyperbolicCamera(p), ro);
    std::printf("Machine: %u hardware threads (nproc), CPU %s, OpenCV %s, cv::getNumThreads() = %d\n",
                std::thread::hardware_concurrency(), cpuModel().c_str(), CV_VERSION, getNumThreads());
    std::printf("Command: `%s`\n\n", command.c_str());
    std::printf("| scene | image | supersampling | threads | frames | median s/frame | mean s/frame | min s/frame |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (SceneType scene : {SceneType::URBAN_CANYON, SceneType::INDOOR, SceneType::OFFICE_EIGHT}) {
        const SyntheticScene world = SyntheticScene::create(scene, 0);
        const Flight flight(scene);
        std::vector<double> times;
        Mat image;
        for (int i = 0; i < frames; ++i) {
            const double t = flight.duration() * (i + 0.5) / frames;
            const FlightState st = flight.state(t);
            const auto t0 = std::chrono::steady_clock::now();
            renderer.render(world, StampedPose::fromRotation(t, st.position, st.R), image, nullptr, i);
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::vector<double> sorted = times;
        std::sort(sorted.begin(), sorted.end());
        double mean = 0;
        for (double t : times) mean += t / times.size();
        std::printf("| %s | %dx%d | %dx%d | %d | %d | %.4f | %.4f | %.4f |\n", sceneName(scene).c_str(), size, size, ss,
                    ss, threads, frames, sorted[sorted.size() / 2], mean, sorted.front());
    }
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_render_bench", [&] { return run(argc, argv); });
}
