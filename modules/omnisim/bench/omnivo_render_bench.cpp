// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Render speed of omni_sim's ray caster: seconds per 480x480 frame with 2x2 supersampling (issue #4 target:
// <= 0.1 s on 2 cores). Prints a Markdown table with the machine and command.
//   omnivo_render_bench [--frames N] [--threads T] [--size PX] [--supersample K]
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

int main(int argc, char** argv) {
    int frames = 20, threads = 2, size = 480, ss = 2;
    std::string command = argv[0];
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        command += " " + a;
        if (i + 1 >= argc) { std::fprintf(stderr, "omnivo_render_bench: %s needs a value\n", a.c_str()); return 2; }
        const int v = std::atoi(argv[++i]);
        command += std::string(" ") + argv[i];
        if (v < 1) { std::fprintf(stderr, "omnivo_render_bench: %s must be >= 1\n", a.c_str()); return 2; }
        if (a == "--frames") frames = v;
        else if (a == "--threads") threads = v;
        else if (a == "--size") size = v;
        else if (a == "--supersample") ss = v;
        else { std::fprintf(stderr, "omnivo_render_bench: unknown argument %s\n", a.c_str()); return 2; }
    }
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
        std::printf("| %s | %dx%d | %dx%d | %d | %d | %.4f | %.4f | %.4f |\n", sceneName(scene).c_str(), size, size, ss, ss,
                    threads, frames, sorted[sorted.size() / 2], mean, sorted.front());
    }
    return 0;
}
