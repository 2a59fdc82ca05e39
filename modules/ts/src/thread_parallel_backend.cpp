// A cv::parallel_for_ backend on std::thread, for the ThreadSanitizer build (issue #17).
// Debian's OpenCV runs parallel_for_ on TBB, whose synchronisation (atomics inside an uninstrumented library)
// ThreadSanitizer cannot see: every parallel loop would be reported as a race. With this backend the worker
// threads are started and joined in instrumented code, so TSan sees the real happens-before edges and reports
// only races between the loop bodies themselves. Plain work sharing: the tasks are handed out one at a time.
#include "opencv2/ts.hpp"

#include <opencv2/core/parallel/parallel_backend.hpp>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace cvtest {
namespace {

thread_local int workerIndex = 0;

class ThreadParallelBackend : public cv::parallel::ParallelForAPI {
public:
    explicit ThreadParallelBackend(int threads) : threads_(std::max(1, threads)) {}

    void parallel_for(int tasks, FN_parallel_for_body_cb_t body, void* data) override {
        if (tasks <= 0) return;
        std::atomic<int> next{0};
        auto work = [&](int index) {
            workerIndex = index;
            for (int t = next++; t < tasks; t = next++) body(t, t + 1, data);
        };
        std::vector<std::thread> workers;
        for (int i = 1; i < std::min(threads_, tasks); ++i) workers.emplace_back(work, i);
        work(0);
        for (std::thread& w : workers) w.join();
    }
    int getThreadNum() const override { return workerIndex; }
    int getNumThreads() const override { return threads_; }
    int setNumThreads(int threads) override {
        const int previous = threads_;
        // OpenCV's meaning: 0 runs sequentially, a negative count restores the default
        threads_ = threads == 0 ? 1 : threads > 0 ? threads : std::max(2, cv::getNumberOfCPUs());
        return previous;
    }
    const char* getName() const override { return "robovision-std-thread"; }

private:
    int threads_;
};

}  // namespace

void useInstrumentedParallelBackend() {
    cv::parallel::setParallelForBackend(std::make_shared<ThreadParallelBackend>(std::max(2, cv::getNumberOfCPUs())));
}

}  // namespace cvtest
