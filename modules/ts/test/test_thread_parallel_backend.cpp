// The std::thread parallel_for_ backend of the ThreadSanitizer build gives the same results as a serial loop,
// uses more than one thread, and reports thread numbers inside the pool.
#include "opencv2/ts.hpp"

#include <opencv2/core/parallel/parallel_backend.hpp>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

namespace opencv_test {
namespace {

TEST(Ts_ThreadParallelBackend, every_range_runs_once_on_several_threads) {
    cvtest::useInstrumentedParallelBackend();
    cv::setNumThreads(3);  // the backend takes the count OpenCV passes on
    EXPECT_EQ(cv::getNumThreads(), 3);
    std::vector<int> hits(1000, 0);
    std::mutex mutex;
    std::set<std::thread::id> threads;
    std::atomic<int> maxIndex{0};
    cv::parallel_for_(
        cv::Range(0, (int)hits.size()),
        [&](const cv::Range& r) {
            for (int i = r.start; i < r.end; ++i) hits[i] += 1;  // ranges are disjoint: no two bodies touch one slot
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            const int index = cv::getThreadNum();
            for (int m = maxIndex; index > m && !maxIndex.compare_exchange_weak(m, index);) {}
            std::lock_guard<std::mutex> lock(mutex);
            threads.insert(std::this_thread::get_id());
        },
        64);
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), (long)hits.size());
    EXPECT_GE(threads.size(), 2u);
    EXPECT_LE(threads.size(), 3u);
    EXPECT_LT(maxIndex.load(), 3);
    cv::setNumThreads(-1);
}

TEST(Ts_ThreadParallelBackend, zero_threads_run_on_the_calling_thread) {
    cvtest::useInstrumentedParallelBackend();
    cv::setNumThreads(0);  // OpenCV's meaning: sequential
    std::set<std::thread::id> threads;
    std::mutex mutex;
    cv::parallel_for_(
        cv::Range(0, 64),
        [&](const cv::Range&) {
            std::lock_guard<std::mutex> lock(mutex);
            threads.insert(std::this_thread::get_id());
        },
        64);
    EXPECT_EQ(threads, std::set<std::thread::id>{std::this_thread::get_id()});
    cv::setNumThreads(-1);
}

}  // namespace
}  // namespace opencv_test

CV_TEST_MAIN("")
