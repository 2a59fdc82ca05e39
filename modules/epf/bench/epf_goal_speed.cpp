// The speed goals of issue #2 at 640x480 8UC3, d = 9, tau = 20, measured without the heap counter that
// epf_speed links in (its malloc interposer slows ximgproc's many allocations, which would flatter the ratio):
// best frame of an EdgePreservingFilter object on 1 and 2 threads, and ximgproc::edgePreservingFilter, in
// interleaved rounds so both see the same machine load. Prints a Markdown table (README "Speed and memory").
// Input: bundled fruits.jpg resized, Gaussian noise sigma 5 (as epf_speed). Also per round: bilateralFilter(9)
// on 2 threads (the goal: epf on 2 threads faster), the worst case of the impulse stage (uniform random
// noise, where most values go through the exact test: goal no slower than 2x the photo) and the automatic
// threshold (EPF_THRESHOLD_AUTO: the noise estimate on every frame), both on 1 thread.
// Options: --rounds N (default 3), --frames N (epf frames per round and thread count, default 200),
//          --data DIR (default bundled images), --quick (160x120, 1 round, 3 frames: smoke test)
#include "bench_util.hpp"

#include <opencv2/epf.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edgepreserving_filter.hpp>

#include <functional>
#include <iostream>
#include <limits>

using namespace epf_bench;

namespace {

/** Best of `frames` calls of f on `threads` threads (ms). */
double bestMs(int threads, int frames, const std::function<void()>& f) {
    cv::setNumThreads(threads);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < frames; ++i) {
        const int64 t0 = cv::getTickCount();
        f();
        best = std::min(best, double(cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
    }
    return best;
}

int run(int argc, char** argv) {
    const Options o(argc, argv, {"--rounds", "--frames", "--data"}, {"--quick"});
    const bool quick = o.flag("--quick");
    const int rounds = o.integer("--rounds", quick ? 1 : 3), frames = o.integer("--frames", quick ? 3 : 200);
    if (rounds < 1 || frames < 1) throw UsageError{"--rounds and --frames must be >= 1"};
    const cv::Mat src =
        noisySpeedInput(o.str("--data", EPF_BUNDLED_IMAGES), quick ? cv::Size(160, 120) : cv::Size(640, 480));
    printPreamble(std::cout, o);
    cv::Ptr<cv::epf::EdgePreservingFilter> filter = cv::epf::createEdgePreservingFilter();
    cv::Mat dst;
    std::cout
        << "### Goal figures (" << src.cols << "x" << src.rows << " 8UC3, d = 9, tau = 20; best of " << frames
        << " frames per round and thread count, ximgproc one call per round, interleaved)\n\n"
        << "| round | epf default 1 thr [ms] | epf default 2 thr [ms] | ximgproc(9,20) 1 thr [ms] | ximgproc / epf (1 "
           "thr) "
           "| bilateral(9) 2 thr [ms] | epf, uniform noise, 1 thr [ms] | uniform / photo | epf auto tau 1 thr [ms] |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    cv::Mat uniform(src.size(), src.type());
    cv::RNG(7).fill(uniform, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
    cv::epf::EdgePreservingParams autoParams;
    autoParams.threshold = cv::epf::EPF_THRESHOLD_AUTO;
    cv::Ptr<cv::epf::EdgePreservingFilter> autoFilter = cv::epf::createEdgePreservingFilter(autoParams);
    const double inf = std::numeric_limits<double>::infinity();
    double best1 = inf, best2 = inf, bestX = inf, worst1 = 0, worstX = 0;
    for (int r = 0; r < rounds; ++r) {
        const double e1 = bestMs(1, frames, [&] { filter->apply(src, dst); });
        const double e2 = bestMs(2, frames, [&] { filter->apply(src, dst); });
        const double x = bestMs(1, 1, [&] { cv::ximgproc::edgePreservingFilter(src, dst, 9, 20); });
        const double b2 = bestMs(2, frames, [&] { cv::bilateralFilter(src, dst, 9, 20, 5); });
        const double u1 = bestMs(1, frames, [&] { filter->apply(uniform, dst); });
        const double a1 = bestMs(1, frames, [&] { autoFilter->apply(src, dst); });
        std::cout << "| " << r + 1 << " | " << fmt(e1, 2) << " | " << fmt(e2, 2) << " | " << fmt(x, 0) << " | "
                  << fmt(x / e1, 0) << "x | " << fmt(b2, 2) << " | " << fmt(u1, 2) << " | " << fmt(u1 / e1, 2) << " | "
                  << fmt(a1, 2) << " |\n";
        best1 = std::min(best1, e1), best2 = std::min(best2, e2), bestX = std::min(bestX, x);
        worst1 = std::max(worst1, e1), worstX = std::max(worstX, x);
    }
    std::cout << "\nBest against best: epf " << fmt(best1, 2) << " ms on 1 thread, " << fmt(best2, 2)
              << " ms on 2; ximgproc " << fmt(bestX, 0) << " ms: " << fmt(bestX / best1, 0) << "x. Least favourable "
              << "pairing (fastest ximgproc round, slowest epf round): " << fmt(bestX / worst1, 0)
              << "x. Slowest ximgproc round: " << fmt(worstX, 0) << " ms.\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) { return runMain("epf_goal_speed", argc, argv, run); }
