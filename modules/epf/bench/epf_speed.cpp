// Speed and memory of cv::epf next to cv::bilateralFilter and cv::ximgproc::edgePreservingFilter, in
// one process. Prints Markdown tables (README "Speed and memory").
//   Table A: thesis Table 2.3 sizes, 8UC3, d = 9, 1 and 2 threads.
//   Table B: window sizes 3..15 at 640x480 8UC3.
//   Table C: other data: 1-D signal of 10^6 samples, 128^3 float volume.
//   Memory: peak extra heap of a filter object's first and later frames (dst preallocated) and its kept
//   buffers, per pixel (the free function keeps one such set between calls as well).
//   Bit identity: the outputs of 1, 2 and 3 threads compared.
// Input: a natural photo (bundled fruits.jpg, resized) with Gaussian noise sigma 5.
// Options: --runs N (default 15), --ximgproc-runs N (default 3), --data DIR (default bundled images),
//          --quick (small sizes, 2 runs: smoke test)
#include "bench_util.hpp"
#include "heap_counter.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edgepreserving_filter.hpp>

#include <iostream>

using namespace epf_bench;

namespace {

double timed(int threads, int runs, const std::function<void()>& fn) {
    cv::setNumThreads(threads);
    return medianMs(fn, runs);
}

void sizesTable(const std::string& dir, int runs, int xRuns, bool quick) {
    std::vector<cv::Size> sizes = {{240, 180}, {320, 240}, {480, 320}, {640, 480}, {800, 600}, {1024, 768}};
    if (quick) sizes = {{240, 180}};
    Table t({"size", "epf default 1 thr [ms]", "epf default 2 thr [ms]", "Hz (2 thr)", "epf thesis 1 thr [ms]",
             "bilateral(9) 1 thr [ms]", "bilateral(9) 2 thr [ms]", "ximgproc(9,20) 1 thr [ms]",
             "speed-up vs ximgproc (1 thr)", "thesis CPU / GPU [Hz]"});
    const std::map<int, std::string> thesisHz = {{240, "2.0 / 80.4"}, {320, "1.1 / 48.0"}, {480, "0.5 / 23.8"},
                                                 {640, "0.3 / 12.4"}, {800, "0.2 / 7.7"},  {1024, "0.1 / 4.2"}};
    cv::epf::EdgePreservingParams thesis;
    thesis.mode = cv::epf::EPF_MODE_THESIS;
    thesis.windowSize = {9};
    for (const cv::Size& s : sizes) {
        const cv::Mat src = noisySpeedInput(dir, s);
        cv::Mat dst(src.size(), src.type());
        const double e1 = timed(1, runs, [&] { cv::epf::edgePreservingFilter(src, dst, 9, 20); });
        const double e2 = timed(2, runs, [&] { cv::epf::edgePreservingFilter(src, dst, 9, 20); });
        const double th = timed(1, std::max(2, runs / 3), [&] { cv::epf::edgePreservingFilter(src, dst, thesis); });
        const double b1 = timed(1, runs, [&] { cv::bilateralFilter(src, dst, 9, 110, 5); });
        const double b2 = timed(2, runs, [&] { cv::bilateralFilter(src, dst, 9, 110, 5); });
        const bool doX = quick || s.width == 640 || s.width == 240;
        const double x1 = doX ? timed(1, xRuns, [&] { cv::ximgproc::edgePreservingFilter(src, dst, 9, 20); }) : 0;
        t.add({std::to_string(s.width) + "x" + std::to_string(s.height), fmt(e1, 2), fmt(e2, 2), fmt(1000 / e2, 1),
               fmt(th, 1), fmt(b1, 2), fmt(b2, 2), doX ? fmt(x1, 0) : "-", doX ? fmt(x1 / e1, 0) + "x" : "-",
               thesisHz.count(s.width) ? thesisHz.at(s.width) : "-"});
    }
    std::cout << "### A. Image sizes (8UC3, d = 9, tau = 20; median of " << runs << " runs)\n\n";
    t.print(std::cout);
    std::cout << "\n";
}

void windowsTable(const std::string& dir, int runs, bool quick) {
    const cv::Mat src = noisySpeedInput(dir, quick ? cv::Size(240, 180) : cv::Size(640, 480));
    cv::Mat dst(src.size(), src.type());
    Table t({"d", "epf default 1 thr [ms]", "epf default 2 thr [ms]", "bilateral(d) 1 thr [ms]"});
    for (int d : {3, 5, 7, 9, 11, 13, 15}) {
        const double e1 = timed(1, runs, [&] { cv::epf::edgePreservingFilter(src, dst, d, 20); });
        const double e2 = timed(2, runs, [&] { cv::epf::edgePreservingFilter(src, dst, d, 20); });
        const double b1 = timed(1, runs, [&] { cv::bilateralFilter(src, dst, d, 110, d / 2.0); });
        t.add({std::to_string(d), fmt(e1, 2), fmt(e2, 2), fmt(b1, 2)});
    }
    std::cout << "### B. Window size (" << src.cols << "x" << src.rows << " 8UC3)\n\n";
    t.print(std::cout);
    std::cout << "\n";
}

void otherDataTable(int runs, bool quick) {
    Table t({"data", "elements", "epf default 1 thr [ms]", "epf default 2 thr [ms]", "ns / element (1 thr)"});
    cv::RNG rng(3);
    const int n1 = quick ? 10000 : 1000000;
    cv::Mat sig(1, n1, CV_32F), sigOut;
    for (int i = 0; i < n1; ++i) sig.at<float>(i) = (float)(std::sin(i * 0.01) + rng.gaussian(0.05));
    // Filter objects keep their buffers: the free function releases sets above 64 MB after each call
    // (the volume needs 62 MB per worker in double precision) and would time allocation and page faults.
    auto filterWith = [](int d, double tau) {
        cv::epf::EdgePreservingParams p;
        p.windowSize = {d};
        p.threshold = tau;
        return cv::epf::createEdgePreservingFilter(p);
    };
    cv::Ptr<cv::epf::EdgePreservingFilter> f1 = filterWith(9, 0.2), f2 = filterWith(9, 0.2);
    const double s1 = timed(1, runs, [&] { f1->apply(sig, sigOut); });
    const double s2 = timed(2, runs, [&] { f2->apply(sig, sigOut); });
    t.add({"1-D CV_32F, d = 9", std::to_string(n1), fmt(s1, 2), fmt(s2, 2), fmt(s1 * 1e6 / n1, 1)});
    const int n = quick ? 32 : 128;
    const int sz[] = {n, n, n};
    cv::Mat vol(3, sz, CV_32F), volOut;
    rng.fill(vol, cv::RNG::NORMAL, 0, 1);
    for (int d : {3, 5}) {
        const int r = std::max(2, runs / 3);
        cv::Ptr<cv::epf::EdgePreservingFilter> g1 = filterWith(d, 0.5), g2 = filterWith(d, 0.5);
        const double v1 = timed(1, r, [&] { g1->apply(vol, volOut); });
        const double v2 = timed(2, r, [&] { g2->apply(vol, volOut); });
        t.add({std::to_string(n) + "^3 CV_32F, d = " + std::to_string(d), std::to_string(n * n * n), fmt(v1, 1),
               fmt(v2, 1), fmt(v1 * 1e6 / (double(n) * n * n), 1)});
    }
    std::cout << "### C. Other data (EdgePreservingFilter objects, buffers kept between calls)\n\n";
    t.print(std::cout);
    std::cout << "\n";
}

void memoryAndIdentity(const std::string& dir, bool quick) {
    const cv::Mat src = noisySpeedInput(dir, quick ? cv::Size(240, 180) : cv::Size(640, 480));
    const double px = double(src.total());
    Table t({"call", "threads", "peak extra heap [B/px]", "kept buffers [B/px]"});
    for (int threads : {1, 2}) {
        cv::setNumThreads(threads);
        cv::Mat dst(src.size(), src.type());
        cv::epf::edgePreservingFilter(src, dst, 9, 20);  // warm up the thread pool
        // A fresh filter object allocates its work buffers in the first frame and reuses them after.
        cv::Ptr<cv::epf::EdgePreservingFilter> f = cv::epf::createEdgePreservingFilter();
        size_t before = heap_counter::current();
        heap_counter::resetPeak();
        f->apply(src, dst);
        t.add({"EdgePreservingFilter::apply, first frame", std::to_string(threads),
               fmt((heap_counter::peak() - before) / px, 1), fmt(f->bufferBytes() / px, 1)});
        before = heap_counter::current();
        heap_counter::resetPeak();
        f->apply(src, dst);
        t.add({"EdgePreservingFilter::apply, next frames", std::to_string(threads),
               fmt((heap_counter::peak() - before) / px, 1), fmt(f->bufferBytes() / px, 1)});
        if (threads == 1) {
            before = heap_counter::current();
            heap_counter::resetPeak();
            cv::ximgproc::edgePreservingFilter(src, dst, 9, 20);
            t.add({"ximgproc::edgePreservingFilter(src, dst, 9, 20)", "1", fmt((heap_counter::peak() - before) / px, 1),
                   "-"});
        }
    }
    std::cout << "### D. Memory (" << src.cols << "x" << src.rows << " 8UC3, d = 9; dst preallocated)\n\n";
    t.print(std::cout);

    cv::Mat ref, out;
    bool identical = true;
    for (int mode : {cv::epf::EPF_MODE_DEFAULT, cv::epf::EPF_MODE_THESIS}) {
        cv::epf::EdgePreservingParams p;
        p.mode = mode;
        cv::setNumThreads(1);
        cv::epf::edgePreservingFilter(src, ref, p);
        for (int threads : {2, 3}) {
            cv::setNumThreads(threads);
            cv::epf::edgePreservingFilter(src, out, p);
            identical = identical && cv::norm(ref, out, cv::NORM_INF) == 0;
        }
    }
    std::cout << "\nBit-identical output for 1, 2 and 3 threads (both modes): " << (identical ? "yes" : "NO") << "\n\n";
}

int run(int argc, char** argv) {
    const Options o(argc, argv, {"--runs", "--ximgproc-runs", "--data"}, {"--quick"});
    const bool quick = o.flag("--quick");
    const int runs = o.integer("--runs", quick ? 2 : 15), xRuns = o.integer("--ximgproc-runs", quick ? 1 : 3);
    if (runs < 1 || xRuns < 1) throw UsageError{"--runs and --ximgproc-runs must be >= 1"};
    const std::string dir = o.str("--data", EPF_BUNDLED_IMAGES);
    printPreamble(std::cout, o);
    sizesTable(dir, runs, xRuns, quick);
    windowsTable(dir, runs, quick);
    otherDataTable(runs, quick);
    memoryAndIdentity(dir, quick);
    return 0;
}

}  // namespace

int main(int argc, char** argv) { return runMain("epf_speed", argc, argv, run); }
