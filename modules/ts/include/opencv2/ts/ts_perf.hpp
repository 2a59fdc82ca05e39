// Standalone subset of OpenCV's perf framework (opencv2/ts/ts_perf.hpp), on GoogleTest + Google Benchmark.
//
// Perf files are written as in OpenCV contrib:
//   typedef perf::TestBaseWithParam<tuple<Size, MatType>> Size_MatType;
//   PERF_TEST_P(Size_MatType, filter, testing::Combine(testing::Values(szVGA), testing::Values(CV_8UC3))) {
//       Mat src(get<0>(GetParam()), get<1>(GetParam())), dst;
//       declare.in(src, WARMUP_RNG).out(dst);
//       TEST_CYCLE() cv::epf::edgePreservingFilter(src, dst, 9, 20);
//       SANITY_CHECK_NOTHING();
//   }
//   CV_PERF_TEST_MAIN(epf)
// The cycle is timed here with a steady clock, one sample per iteration; Google Benchmark's
// DoNotOptimize/ClobberMemory keep the declared outputs alive so the measured call is not elided.
// Each test prints samples, median, mean, min and standard deviation (ms). Options (as in OpenCV):
//   --perf_min_samples=N (default 10)   --perf_force_samples=N   --perf_time_limit=SECONDS (default 3)
//   --perf_threads=N (cv::setNumThreads before every test)
// Not provided: regression data (SANITY_CHECK with stored values); use SANITY_CHECK_NOTHING().
#ifndef OPENCV_TS_PERF_COMPAT_HPP
#define OPENCV_TS_PERF_COMPAT_HPP

// OpenCV's real ts_perf.hpp needs opencv2/ts.hpp first ("perf has not been declared" otherwise): refuse the
// other order here too, so perf_precomp.hpp files are written the way both accept.
#ifndef OPENCV_TS_COMPAT_HPP
#error "include opencv2/ts.hpp before opencv2/ts/ts_perf.hpp (OpenCV's own ts_perf.hpp needs it)"
#endif
#include <chrono>
#include <vector>

namespace perf {

using namespace cv;

/** Prints like OpenCV's MatType: CV_8UC3 etc. */
class MatType {
public:
    MatType(int val = 0) : val_(val) {}
    operator int() const { return val_; }

private:
    int val_;
};
void PrintTo(const MatType& t, std::ostream* os);

enum WarmUpType { WARMUP_READ, WARMUP_WRITE, WARMUP_RNG, WARMUP_NONE };

class TestBase;

/** declare.in(...).out(...).time(...).iterations(...) as in OpenCV. */
class Declare {
public:
    explicit Declare(TestBase* test) : test_(test) {}
    Declare& in(InputOutputArray a1, WarmUpType wtype = WARMUP_READ);
    Declare& in(InputOutputArray a1, InputOutputArray a2, WarmUpType wtype = WARMUP_READ);
    Declare& in(InputOutputArray a1, InputOutputArray a2, InputOutputArray a3, WarmUpType wtype = WARMUP_READ);
    Declare& out(InputOutputArray a1, WarmUpType wtype = WARMUP_WRITE);
    Declare& out(InputOutputArray a1, InputOutputArray a2, WarmUpType wtype = WARMUP_WRITE);
    Declare& time(double timeLimitSec);
    Declare& iterations(unsigned int n);

private:
    void warmup(InputOutputArray a, WarmUpType wtype);
    TestBase* test_;
};

class TestBase : public ::testing::Test {
public:
    TestBase();
    void SetUp() override;
    void TearDown() override;

    /** Cycle control used by TEST_CYCLE(): startTimer() once, then next() before every iteration; next()
        records the time of the iteration that just ended and restarts the clock when it returns true. */
    void startTimer();
    bool next();

    static void Init(int argc, char** argv);
    Declare declare;

protected:
    friend class Declare;
    std::vector<Mat> outputs_;
    std::vector<double> samples_;
    double timeLimit_ = 3.0;
    unsigned minSamples_ = 10;
    unsigned forcedSamples_ = 0;
    std::chrono::steady_clock::time_point start_, testStart_;
    bool first_ = true;
    unsigned forcedIterations_ = 0;
    void report();
};

template <typename T>
class TestBaseWithParam : public TestBase, public ::testing::WithParamInterface<T> {};

typedef std::tuple<Size, MatType> Size_MatType_t;
typedef TestBaseWithParam<Size_MatType_t> Size_MatType;

}  // namespace perf

namespace opencv_test {
using namespace perf;
}

#define szQVGA cv::Size(320, 240)
#define szVGA cv::Size(640, 480)
#define szSVGA cv::Size(800, 600)
#define szXGA cv::Size(1024, 768)
#define sz720p cv::Size(1280, 720)
#define sz1080p cv::Size(1920, 1080)

#define PERF_TEST(fixture, name) TEST_F(fixture, name)
#define PERF_TEST_P(fixture, name, params)                       \
    class fixture##_##name : public fixture {                    \
    public:                                                      \
        fixture##_##name() {}                                    \
                                                                 \
    protected:                                                   \
        virtual void PerfTestBody();                             \
    };                                                           \
    TEST_P(fixture##_##name, name) { PerfTestBody(); }           \
    INSTANTIATE_TEST_CASE_P(/*none*/, fixture##_##name, params); \
    void fixture##_##name::PerfTestBody()

#define TEST_CYCLE_N(n) for (declare.iterations(n), startTimer(); next();)
#define TEST_CYCLE() for (startTimer(); next();)
#define TEST_CYCLE_MULTIRUN(runsNum) \
    for (startTimer(); next();)      \
        for (int r_ = 0; r_ < (int)(runsNum); ++r_)
#define SANITY_CHECK_NOTHING() (void)0

#define CV_PERF_TEST_MAIN(modulename, ...)        \
    int main(int argc, char** argv) {             \
        ::testing::InitGoogleTest(&argc, argv);   \
        ::perf::TestBase::Init(argc, argv);       \
        ::cvtest::parseCustomOptions(argc, argv); \
        __VA_ARGS__;                              \
        ::cvtest::testSetUp();                    \
        return RUN_ALL_TESTS();                   \
    }

#endif
