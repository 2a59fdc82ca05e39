// Perf tests of cv::epf::edgePreservingFilter, written as in OpenCV contrib. Run e.g.
//   opencv_perf_epf --perf_threads=1      (tables: modules/epf/bench/epf_speed, README)
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

using namespace perf;

typedef TestBaseWithParam<tuple<Size, MatType, int>> Epf_Size_Type_Window;

PERF_TEST_P(Epf_Size_Type_Window, default_mode,
            testing::Combine(testing::Values(Size(320, 240), szVGA, Size(1024, 768)),
                             testing::Values(CV_8UC1, CV_8UC3, CV_32FC3), testing::Values(5, 9))) {
    const Size sz = get<0>(GetParam());
    const int type = get<1>(GetParam()), d = get<2>(GetParam());
    Mat src(sz, type), dst(sz, type);
    declare.in(src, WARMUP_RNG).out(dst);
    const double tau = CV_MAT_DEPTH(type) == CV_8U ? 20 : 0.1;
    TEST_CYCLE() cv::epf::edgePreservingFilter(src, dst, d, tau);
    SANITY_CHECK_NOTHING();
}

typedef TestBaseWithParam<tuple<Size, int>> Epf_Size_Window;

PERF_TEST_P(Epf_Size_Window, thesis_mode,
            testing::Combine(testing::Values(Size(320, 240), szVGA), testing::Values(9))) {
    const Size sz = get<0>(GetParam());
    Mat src(sz, CV_8UC3), dst(sz, CV_8UC3);
    declare.in(src, WARMUP_RNG).out(dst);
    cv::epf::EdgePreservingParams p;
    p.mode = cv::epf::EPF_MODE_THESIS;
    p.windowSize = {get<1>(GetParam())};
    TEST_CYCLE() cv::epf::edgePreservingFilter(src, dst, p);
    SANITY_CHECK_NOTHING();
}

PERF_TEST_P(Epf_Size_Window, algorithm_reuse_video, testing::Combine(testing::Values(szVGA), testing::Values(9))) {
    Mat src(get<0>(GetParam()), CV_8UC3), dst(get<0>(GetParam()), CV_8UC3);  // OpenCV's ts rejects empty outputs
    declare.in(src, WARMUP_RNG).out(dst);
    cv::epf::EdgePreservingParams p;
    p.windowSize = {get<1>(GetParam())};
    Ptr<cv::epf::EdgePreservingFilter> f = cv::epf::createEdgePreservingFilter(p);
    f->apply(src, dst);
    TEST_CYCLE() f->apply(src, dst);
    SANITY_CHECK_NOTHING();
}

typedef TestBaseWithParam<int> Epf_Length;

PERF_TEST_P(Epf_Length, signal_1d, testing::Values(1000, 1000000)) {
    Mat src(1, GetParam(), CV_32FC1), dst(1, GetParam(), CV_32FC1);
    declare.in(src, WARMUP_RNG).out(dst);
    TEST_CYCLE() cv::epf::edgePreservingFilter(src, dst, 9, 0.1);
    SANITY_CHECK_NOTHING();
}

typedef TestBaseWithParam<int> Epf_Volume;

PERF_TEST_P(Epf_Volume, volume_3d, testing::Values(64, 128)) {
    const int n = GetParam();
    const int sz[] = {n, n, n};
    Mat src(3, sz, CV_32FC1), dst(3, sz, CV_32FC1);
    declare.in(src, WARMUP_RNG).out(dst);
    TEST_CYCLE() cv::epf::edgePreservingFilter(src, dst, 5, 0.1);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
