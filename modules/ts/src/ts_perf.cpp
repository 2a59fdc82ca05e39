#include "opencv2/ts.hpp"
#include "opencv2/ts/ts_perf.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>

namespace perf {

namespace {
struct Options {
    unsigned minSamples = 10;
    unsigned forceSamples = 0;
    double timeLimit = 3.0;
    int threads = -1;
} g_opt;

bool readOption(const char* arg, const char* name, std::string& value) {
    const size_t n = std::strlen(name);
    if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
    value = arg + n + 1;
    return true;
}
}  // namespace

void PrintTo(const MatType& t, std::ostream* os) { *os << cv::typeToString((int)t); }

void TestBase::Init(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string v;
        if (readOption(argv[i], "--perf_min_samples", v))
            g_opt.minSamples = (unsigned)std::max(1, std::stoi(v));
        else if (readOption(argv[i], "--perf_force_samples", v))
            g_opt.forceSamples = (unsigned)std::max(1, std::stoi(v));
        else if (readOption(argv[i], "--perf_time_limit", v))
            g_opt.timeLimit = std::stod(v);
        else if (readOption(argv[i], "--perf_threads", v))
            g_opt.threads = std::stoi(v);
    }
}

TestBase::TestBase() : declare(this) {}

void TestBase::SetUp() {
    if (g_opt.threads >= 0) cv::setNumThreads(g_opt.threads);
    cv::theRNG().state = 0x12345678;
    minSamples_ = g_opt.minSamples;
    forcedSamples_ = g_opt.forceSamples;
    timeLimit_ = g_opt.timeLimit;
}

void TestBase::TearDown() {
    if (!HasFailure() && !samples_.empty()) report();
}

void TestBase::startTimer() {
    first_ = true;
    samples_.clear();
    testStart_ = std::chrono::steady_clock::now();
}

bool TestBase::next() {
    const auto now = std::chrono::steady_clock::now();
    if (!first_) {
        for (Mat& m : outputs_) benchmark::DoNotOptimize(m.data);
        benchmark::ClobberMemory();
        samples_.push_back(std::chrono::duration<double, std::milli>(now - start_).count());
    }
    first_ = false;
    const unsigned n = (unsigned)samples_.size();
    const unsigned wanted = forcedSamples_ ? forcedSamples_ : (forcedIterations_ ? forcedIterations_ : minSamples_);
    const double elapsed = std::chrono::duration<double>(now - testStart_).count();
    bool more = n < wanted;
    if (!forcedSamples_ && !forcedIterations_ && n >= 1 && elapsed > timeLimit_) more = false;
    if (more) start_ = std::chrono::steady_clock::now();
    return more;
}

void TestBase::report() {
    std::vector<double> s = samples_;
    std::sort(s.begin(), s.end());
    const double n = (double)s.size();
    const double mean = std::accumulate(s.begin(), s.end(), 0.0) / n;
    double var = 0;
    for (double x : s) var += (x - mean) * (x - mean);
    const double median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
    const double stddev = std::sqrt(var / n);
    char buf[256];
    std::snprintf(buf, sizeof(buf), "samples=%d median=%.3f ms mean=%.3f ms min=%.3f ms stddev=%.3f ms threads=%d",
                  (int)s.size(), median, mean, s.front(), stddev, cv::getNumThreads());
    std::printf("[ PERFSTAT ] %s\n", buf);
    RecordProperty("median_ms", std::to_string(median));
    RecordProperty("min_ms", std::to_string(s.front()));
    RecordProperty("samples", (int)s.size());
}

Declare& Declare::in(InputOutputArray a1, WarmUpType wtype) {
    warmup(a1, wtype);
    return *this;
}
Declare& Declare::in(InputOutputArray a1, InputOutputArray a2, WarmUpType wtype) {
    warmup(a1, wtype);
    warmup(a2, wtype);
    return *this;
}
Declare& Declare::in(InputOutputArray a1, InputOutputArray a2, InputOutputArray a3, WarmUpType wtype) {
    warmup(a1, wtype);
    warmup(a2, wtype);
    warmup(a3, wtype);
    return *this;
}
Declare& Declare::out(InputOutputArray a1, WarmUpType wtype) {
    warmup(a1, wtype);
    if (a1.isMat()) test_->outputs_.push_back(a1.getMat());
    return *this;
}
Declare& Declare::out(InputOutputArray a1, InputOutputArray a2, WarmUpType wtype) {
    out(a1, wtype);
    return out(a2, wtype);
}
Declare& Declare::time(double timeLimitSec) {
    test_->timeLimit_ = timeLimitSec;
    return *this;
}
Declare& Declare::iterations(unsigned int n) {
    test_->forcedIterations_ = n;
    return *this;
}

void Declare::warmup(InputOutputArray a, WarmUpType wtype) {
    // as OpenCV's TestBase::declareArray: an empty declared array is a mistake of the perf test (no size to report)
    if (a.empty() && a.kind() != _InputArray::NONE)
        ADD_FAILURE() << "  Uninitialized input/output parameters are not allowed for performance tests";
    if (a.empty() || !a.isMat()) return;
    Mat m = a.getMat();
    if (wtype == WARMUP_RNG) {
        cv::RNG& rng = cv::theRNG();
        const int depth = m.depth();
        const double lo = depth == CV_8U ? 0 : depth == CV_16U ? 0 : depth == CV_16S ? -32768 : -1;
        const double hi = depth == CV_8U ? 256 : depth == CV_16U ? 65536 : depth == CV_16S ? 32768 : 1;
        rng.fill(m, cv::RNG::UNIFORM, lo, hi);
    } else if (wtype == WARMUP_WRITE) {
        m.setTo(cv::Scalar::all(0));
    }
}

}  // namespace perf
