// The AVX2 build of the default mode's kernels (src/cpu_namespace.hpp) against the baseline build: the
// same operations in the same order, so the outputs must be identical byte for byte, for every depth,
// channel count, dimensionality and window shape. Skipped where the library has no AVX2 build or the
// CPU has no AVX2.
#include "test_precomp.hpp"
#include "filter_stages.hpp"

namespace opencv_test {
namespace {

using cv::epf::EdgePreservingParams;

#ifdef RV_HAVE_CPU_VARIANT_AVX2
// (only in the standalone build: inside an OpenCV tree the internal entry points are not exported)
Mat randomData(const std::vector<int>& size, int type, uint64 seed) {
    RNG rng(seed);
    Mat m((int)size.size(), size.data(), type);
    const int depth = CV_MAT_DEPTH(type);
    const double lo = depth == CV_16S ? -3000 : 0, hi = depth == CV_8U                       ? 256
                                                        : depth == CV_32F || depth == CV_64F ? 1
                                                                                             : 4000;
    rng.fill(m, RNG::UNIFORM, lo, hi);
    Mat smooth;  // a mix of flat and textured areas, so that every branch of the window terms runs
    if (m.dims == 2) {
        cv::GaussianBlur(m, smooth, Size(9, 9), 3);
        const Rect left(0, 0, m.cols / 2, m.rows);
        smooth(left).copyTo(m(left));
    }
    return m;
}

double thresholdFor(int depth) { return depth == CV_8U ? 20 : depth == CV_32F || depth == CV_64F ? 0.1 : 300; }

/** One build's output; with `dense`, both impulse passes need three close neighbours, as where impulses are
    common (adaptToImpulseDensity), so that the whole-row form of the whole-pixel rule runs in both builds. */
Mat runBuild(bool avx2, const Mat& src, const EdgePreservingParams& p, bool dense) {
    cv::epf::detail::FilterPlan plan = cv::epf::detail::makeFilterPlan(src, p);
    if (dense && plan.dims() >= 2) plan.firstPassNeeds = plan.secondPassNeeds = 3;
    std::vector<cv::epf::detail::Workspace> pool;
    Mat dst(src.dims, src.size.p, src.type());
    if (avx2)
        cv::epf::detail::avx2::filterDefault(src, dst, plan, pool);
    else
        cv::epf::detail::baseline::filterDefault(src, dst, plan, pool);
    return dst;
}
#endif

TEST(Epf_CpuVariant, avx2_build_bit_identical_to_baseline) {
#ifndef RV_HAVE_CPU_VARIANT_AVX2
    GTEST_SKIP() << "this build has no AVX2 variant";
#else
    if (!checkHardwareSupport(CV_CPU_AVX2)) GTEST_SKIP() << "the CPU has no AVX2";
    const std::vector<std::vector<int>> shapes = {{1, 700}, {48, 61}, {9, 10, 11}};
    int compared = 0;
    for (int depth : {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F})
        for (int cn : {1, 3, 4, 5})
            for (const std::vector<int>& shape : shapes)
                for (int shape_kind :
                     {cv::epf::EPF_WINDOW_RECT, cv::epf::EPF_WINDOW_DISC, cv::epf::EPF_WINDOW_GAUSSIAN}) {
                    const Mat src = randomData(shape, CV_MAKETYPE(depth, cn), 100 + compared);
                    EdgePreservingParams p;
                    p.windowSize = {shape_kind == cv::epf::EPF_WINDOW_RECT ? 9 : 5};
                    p.windowShape = shape_kind;
                    p.threshold = thresholdFor(depth);
                    p.trustExponent = 1 + compared % 3;
                    for (bool dense : {false, true}) {
                        const Mat base = runBuild(false, src, p, dense), fast = runBuild(true, src, p, dense);
                        const size_t bytes = base.total() * base.elemSize();
                        ASSERT_TRUE(base.isContinuous() && fast.isContinuous());
                        EXPECT_EQ(0, std::memcmp(base.data, fast.data, bytes))
                            << "depth " << depth << " cn " << cn << " dims " << shape.size() << " window " << shape_kind
                            << " dense " << dense;
                        EXPECT_GT(cvtest::norm(base, src, NORM_INF), 0) << "the filter changed nothing";
                    }
                    ++compared;
                }
    EXPECT_EQ(5 * 4 * 3 * 3, compared);
#endif
}

}  // namespace
}  // namespace opencv_test
