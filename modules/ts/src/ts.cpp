#include "opencv2/ts.hpp"

#include <cstdlib>
#include <fstream>

namespace cvtest {

namespace {
std::string g_dataPath;  // set by parseCustomOptions / testSetUp

std::string withSlash(std::string p) {
    if (!p.empty() && p.back() != '/') p += '/';
    return p;
}
}  // namespace

TS* TS::ptr() {
    static TS ts;
    return &ts;
}

std::string TS::get_data_path() const {
    if (!g_dataPath.empty()) return g_dataPath;
    const char* env = std::getenv("OPENCV_TEST_DATA_PATH");
    return withSlash(env && *env ? std::string(env) : std::string(RV_TEST_DATA_DIR));
}

std::string findDataFile(const std::string& relative_path, bool required) {
    const std::string full = TS::ptr()->get_data_path() + relative_path;
    if (std::ifstream(full).good()) return full;
    if (required) CV_Error(cv::Error::StsObjectNotFound, "test data file not found: " + full);
    return std::string();
}

namespace {
/** All values of any array (n-D, multi-channel, ROI) as one continuous 1 x N row of doubles. */
cv::Mat asDoubleRow(const cv::Mat& m) {
    cv::Mat d;
    m.convertTo(d, CV_64F);  // convertTo output is continuous
    return cv::Mat(1, (int)(d.total() * d.channels()), CV_64F, d.data).clone();
}
}  // namespace

double norm(cv::InputArray src1, cv::InputArray src2, int normType) {
    cv::Mat a = src1.getMat(), b = src2.getMat();
    CV_Assert(a.dims == b.dims && a.channels() == b.channels() && a.total() == b.total());
    for (int i = 0; i < a.dims; ++i) CV_Assert(a.size[i] == b.size[i]);
    return cv::norm(asDoubleRow(a), asDoubleRow(b), normType);
}

double norm(cv::InputArray src, int normType) { return cv::norm(asDoubleRow(src.getMat()), normType); }

void parseCustomOptions(int argc, char** argv) {
    const std::string key = "--test_data_path=";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.compare(0, key.size(), key) == 0) g_dataPath = withSlash(a.substr(key.size()));
    }
}

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RV_THREAD_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define RV_THREAD_SANITIZER 1
#endif

void testSetUp() {
    cv::theRNG().state = 0x12345678;
#ifdef RV_THREAD_SANITIZER
    useInstrumentedParallelBackend();
#endif
}

}  // namespace cvtest
