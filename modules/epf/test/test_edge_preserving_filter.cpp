// Accuracy tests of cv::epf::edgePreservingFilter: the optimised kernels against the plain reference
// (epf_reference.hpp) for every depth, channel count and dimensionality; thesis Fig. 2.6 cases; thread
// reproducibility; in-place, ROI and 1-D layouts; every bad-input case.
#include "test_precomp.hpp"
#include "epf_reference.hpp"
#include "impulse_stage.hpp"

namespace opencv_test {
namespace {

using cv::epf::EdgePreservingParams;

/** Piecewise-constant regions + Gaussian noise + impulses (fraction of values): edges, noise, outliers. */
Mat structuredRandom(const std::vector<int>& size, int type, uint64 seed, double impulses = 0.03) {
    RNG rng(seed);
    const int depth = CV_MAT_DEPTH(type), cn = CV_MAT_CN(type);
    double lo = 0, hi = 255;
    if (depth == CV_16U) hi = 4000;
    if (depth == CV_16S) lo = -2000, hi = 2000;
    if (depth == CV_32F || depth == CV_64F) lo = -1, hi = 1;
    const double sigma = (hi - lo) * 0.02;
    Mat d((int)size.size(), size.data(), CV_MAKETYPE(CV_64F, cn));
    std::vector<double> levels(cn * 2);
    for (double& l : levels) l = rng.uniform(lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo));
    const int split = size.back() / 2;
    std::vector<int> idx(size.size(), 0);
    const size_t n = d.total();
    for (size_t k = 0; k < n; ++k) {
        size_t r = k;
        for (int a = (int)size.size() - 1; a >= 0; --a) idx[a] = (int)(r % size[a]), r /= size[a];
        double* e = d.ptr<double>(idx.data());
        const int region = idx.back() < split ? 0 : 1;
        for (int c = 0; c < cn; ++c) {
            e[c] = levels[region * cn + c] + rng.gaussian(sigma);
            if (rng.uniform(0.0, 1.0) < impulses) e[c] = rng.uniform(0, 2) ? hi : lo;
        }
    }
    Mat out;
    d.convertTo(out, type);
    return out;
}

double impulsesFor(int mode) { return mode == cv::epf::EPF_MODE_THESIS ? 0.01 : 0.03; }

double tolerance(int depth) {
    return depth == CV_32F || depth == CV_64F ? 1e-4 : 1.0;  // integer outputs: one rounding step
}

/** The thesis mode's data get fewer impulses (impulsesFor): with many, its mean distance exceeds tau
    in most windows and it would (correctly) leave the data alone, which tests nothing. */
EdgePreservingParams params(int mode, int d, double tau) {
    EdgePreservingParams p;
    p.mode = mode;
    p.windowSize = {d};
    p.threshold = tau;
    p.smoothingKernel = 5;
    p.smoothingSigma = 0.8;  // wider than the thesis 0.3, so the smoothing taps really matter here
    return p;
}

double tauFor(int depth) {
    if (depth == CV_16U) return 300;
    if (depth == CV_16S) return 300;
    if (depth == CV_32F || depth == CV_64F) return 0.16;
    return 20;
}

/** expectChange: the data must be altered (guards against comparing two identities). Off only for a
    few thesis-mode cases where one impulse in a short window legitimately makes every window an "edge". */
void expectMatchesReference(const Mat& src, const EdgePreservingParams& p, bool expectChange = true) {
    Mat ours;
    cv::epf::edgePreservingFilter(src, ours, p);
    ASSERT_EQ(ours.type(), src.type());
    ASSERT_EQ(ours.size, src.size);
    const Mat ref =
        p.mode == cv::epf::EPF_MODE_THESIS ? epf_reference::thesis(src, p) : epf_reference::defaultMode(src, p);
    EXPECT_MAT_NEAR(ours, ref, tolerance(src.depth())) << "type " << typeToString(src.type()) << " dims " << src.dims
                                                       << " mode " << p.mode << " shape " << p.windowShape;
    if (expectChange) EXPECT_GT(cvtest::norm(ours, src, NORM_INF), 0.0) << "filter left the data unchanged";
}

typedef testing::TestWithParam<tuple<int, int, int>> Epf_Reference;  // mode, depth, cn

TEST_P(Epf_Reference, image_2d) {
    const int mode = get<0>(GetParam()), depth = get<1>(GetParam()), cn = get<2>(GetParam());
    const Mat src = structuredRandom({23, 31}, CV_MAKETYPE(depth, cn), 1000 + depth * 10 + cn, impulsesFor(mode));
    expectMatchesReference(src, params(mode, 5, tauFor(depth)));
}

TEST_P(Epf_Reference, signal_1d) {
    const int mode = get<0>(GetParam()), depth = get<1>(GetParam()), cn = get<2>(GetParam());
    const Mat src = structuredRandom({1, 157}, CV_MAKETYPE(depth, cn), 2000 + depth * 10 + cn, impulsesFor(mode));
    const bool change = mode == cv::epf::EPF_MODE_DEFAULT;
    expectMatchesReference(src, params(mode, 7, tauFor(depth)), change);
    expectMatchesReference(src.reshape(cn, 157), params(mode, 7, tauFor(depth)), change);  // n x 1 layout
}

TEST_P(Epf_Reference, volume_3d) {
    const int mode = get<0>(GetParam()), depth = get<1>(GetParam()), cn = get<2>(GetParam());
    const Mat src = structuredRandom({7, 9, 11}, CV_MAKETYPE(depth, cn), 3000 + depth * 10 + cn, impulsesFor(mode));
    // the thesis mode never smooths window borders: a 3x3x3 window could only touch its centre
    expectMatchesReference(src, params(mode, mode == cv::epf::EPF_MODE_THESIS ? 5 : 3, tauFor(depth)));
}

INSTANTIATE_TEST_CASE_P(All, Epf_Reference,
                        Combine(Values((int)cv::epf::EPF_MODE_DEFAULT, (int)cv::epf::EPF_MODE_THESIS),
                                Values(CV_8U, CV_16U, CV_16S, CV_32F, CV_64F), Values(1, 3, 4)));

TEST(Epf_Reference, four_dims_two_channels) {
    for (int mode : {0, 1})
        expectMatchesReference(structuredRandom({5, 5, 6, 7}, CV_8UC2, 77, impulsesFor(mode)),
                               params(mode, mode ? 5 : 3, 20));
}

TEST(Epf_Reference, many_channels_up_to_cn_max) {
    for (int cn : {2, 7, CV_CN_MAX}) {
        for (int mode : {0, 1})
            expectMatchesReference(structuredRandom({6, 9}, CV_MAKETYPE(CV_32F, cn), 88 + cn, impulsesFor(mode)),
                                   params(mode, mode ? 5 : 3, 0.16 * std::sqrt((double)cn)), mode == 0);
    }
}

TEST(Epf_Reference, window_shapes_norms_borders) {
    const Mat src = structuredRandom({19, 24}, CV_8UC3, 99);
    for (int shape : {cv::epf::EPF_WINDOW_RECT, cv::epf::EPF_WINDOW_DISC, cv::epf::EPF_WINDOW_GAUSSIAN})
        for (int border : {BORDER_REFLECT_101, BORDER_REFLECT, BORDER_REPLICATE, BORDER_WRAP}) {
            EdgePreservingParams p = params(cv::epf::EPF_MODE_DEFAULT, 7, 20);
            p.windowShape = shape;
            p.borderType = border;
            expectMatchesReference(src, p);
            p.mode = cv::epf::EPF_MODE_THESIS;
            for (int norm : {NORM_L2, NORM_L1, NORM_INF}) {
                p.distanceNorm = norm;
                expectMatchesReference(src, p);
            }
        }
}

TEST(Epf_Reference, trust_exponent) {
    for (int exponent : {2, 4}) {
        EdgePreservingParams p = params(cv::epf::EPF_MODE_DEFAULT, 5, 20);
        p.trustExponent = exponent;
        expectMatchesReference(structuredRandom({19, 24}, CV_8UC3, 41), p);
        expectMatchesReference(structuredRandom({1, 157}, CV_32FC1, 42), p);
        expectMatchesReference(structuredRandom({7, 9, 11}, CV_16UC1, 43), p);
    }
}

TEST(Epf_Reference, anisotropic_window_and_thesis_smoothing) {
    const Mat src = structuredRandom({21, 26}, CV_8UC3, 5);
    for (int mode : {0, 1}) {
        EdgePreservingParams p = params(mode, 1, 20);
        p.windowSize = {3, 7};
        p.smoothingSigma = 0.3;  // thesis heuristic: outer taps are dropped by the optimised code
        expectMatchesReference(src, p);
    }
}

TEST(Epf_Reference, large_image_many_slabs) {
    // taller than several slabs, so slab seams are inside the compared area
    const Mat src = structuredRandom({150, 40}, CV_8UC3, 6);
    for (int mode : {0, 1}) expectMatchesReference(src, params(mode, 9, 20));
}

// Thesis Fig. 2.6: 100 samples with low noise, an outlier at 10 and a colour edge at 50.
Mat fig26Signal(uint64 seed) {
    RNG rng(seed);
    Mat s(1, 100, CV_32F);
    for (int i = 0; i < 100; ++i) s.at<float>(i) = (i < 50 ? 50.f : 150.f) + (float)rng.gaussian(1.0);
    s.at<float>(10) += 90.f;  // well beyond impulseFactor * tau = 60
    return s;
}

TEST(Epf_Fig26, outlier_removed_and_edge_kept) {
    const Mat s = fig26Signal(26);
    for (int mode : {0, 1}) {
        EdgePreservingParams p;
        p.mode = mode;
        p.windowSize = {9};
        p.threshold = 20;
        Mat out;
        cv::epf::edgePreservingFilter(s, out, p);
        SCOPED_TRACE(mode);
        // The thesis mode moves the outlier to the window mean, which the outlier itself pollutes by
        // 90 / 9 (the weakness the default mode fixes); the default mode removes it.
        const float outlierTolerance = mode == cv::epf::EPF_MODE_THESIS ? 90.f / 9 + 3 : 3.f;
        EXPECT_NEAR(out.at<float>(10), 50.f, outlierTolerance) << "outlier at 10 not removed";
        EXPECT_LT(out.at<float>(10), 50.f + outlierTolerance);
        // The edge stays a step: the two samples at the step keep most of their contrast, the rest of
        // the neighbourhood is as flat as the clean signal.
        const float stepTolerance = mode == cv::epf::EPF_MODE_THESIS ? 4.f : 10.f;
        for (int i = 47; i < 53; ++i)
            EXPECT_NEAR(out.at<float>(i), i < 50 ? 50.f : 150.f, stepTolerance) << "sample " << i;
        for (int i = 30; i < 70; ++i)
            if (i < 47 || i >= 53) EXPECT_NEAR(out.at<float>(i), i < 50 ? 50.f : 150.f, 3.f) << "sample " << i;
    }
}

TEST(Epf_Fig26, default_mode_reduces_noise_but_threshold_zero_keeps_signal) {
    const Mat s = fig26Signal(7);
    Mat clean(1, 100, CV_32F);
    for (int i = 0; i < 100; ++i) clean.at<float>(i) = i < 50 ? 50.f : 150.f;
    Mat out, out0;
    cv::epf::edgePreservingFilter(s, out, 9, 20);
    EXPECT_LT(cvtest::norm(out, clean, NORM_L2), 0.5 * cvtest::norm(s, clean, NORM_L2));
    cv::epf::edgePreservingFilter(s, out0, 9, 0);
    EXPECT_LE(cvtest::norm(out0, s, NORM_INF), 1e-4) << "tau = 0: every difference is an edge";
}

TEST(Epf_Impulse, colour_speck_removed_by_default_kept_with_keep_specks) {
    // flat grey image; at (5,5) all three channels +120 (a white speck: a hot pixel, or a speck of the
    // scene), at (12,12) only channel 1 (salt-and-pepper on one channel, thesis 2.3.3)
    Mat src(18, 18, CV_8UC3, Scalar::all(100));
    src.at<Vec3b>(5, 5) = Vec3b(220, 220, 220);
    src.at<Vec3b>(12, 12) = Vec3b(100, 220, 100);
    EdgePreservingParams p = params(cv::epf::EPF_MODE_DEFAULT, 3, 20);
    p.smoothingKernel = 1;
    for (bool keep : {false, true}) {
        p.keepSpecks = keep;
        Mat out;
        cv::epf::edgePreservingFilter(src, out, p);
        const Vec3b speck = out.at<Vec3b>(5, 5), impulse = out.at<Vec3b>(12, 12);
        if (keep)
            for (int c = 0; c < 3; ++c) EXPECT_GT(speck[c], 150) << "channel " << c;
        else
            EXPECT_EQ(speck, Vec3b(100, 100, 100)) << "a whole-pixel impulse is removed by default";
        EXPECT_EQ(impulse, Vec3b(100, 100, 100)) << "keepSpecks " << keep;
        expectMatchesReference(src, p);
    }
}

TEST(Epf_Impulse, one_dimensional_triple_of_impulses_removed_step_kept) {
    Mat s(1, 60, CV_32F, Scalar(10.f));
    s.colRange(30, 60).setTo(90.f);  // step edge
    // three adjacent impulses: each has two close neighbours, which keeps a value in 2-D but not in 1-D
    s.at<float>(10) = s.at<float>(11) = s.at<float>(12) = 60.f;
    s.at<float>(45) = 40.f;
    EdgePreservingParams p = params(cv::epf::EPF_MODE_DEFAULT, 3, 10);
    p.smoothingKernel = 1;
    Mat out;
    cv::epf::edgePreservingFilter(s, out, p);
    EXPECT_NEAR(out.at<float>(10), 10.f, 1e-4);
    EXPECT_NEAR(out.at<float>(11), 10.f, 1e-4);
    EXPECT_NEAR(out.at<float>(12), 10.f, 1e-4);
    EXPECT_NEAR(out.at<float>(45), 90.f, 1e-4);
    EXPECT_NEAR(out.at<float>(29), 10.f, 0.5) << "the step is not an impulse (only softened by the smoothing)";
    EXPECT_NEAR(out.at<float>(30), 90.f, 0.5) << "the step is not an impulse (only softened by the smoothing)";
    expectMatchesReference(s, p);
}

TEST(Epf_Impulse, median_of_eight_network_matches_sorting) {
    RNG rng(8);
    for (int trial = 0; trial < 20000; ++trial) {
        float v[8], sorted[8];
        for (int k = 0; k < 8; ++k) sorted[k] = v[k] = (float)rng.uniform(0, trial % 3 == 0 ? 4 : 1000);  // ties too
        std::sort(sorted, sorted + 8);
        ASSERT_EQ((sorted[3] + sorted[4]) / 2, cv::epf::detail::medianOf8(v)) << "trial " << trial;
    }
}

TEST(Epf_Threads, bit_identical_for_any_thread_count) {
    const Mat src = structuredRandom({480, 640}, CV_8UC3, 11);
    const int saved = getNumThreads();
    for (int mode : {0, 1}) {
        EdgePreservingParams p = params(mode, 9, 20);
        Mat ref;
        setNumThreads(1);
        cv::epf::edgePreservingFilter(src, ref, p);
        for (int threads : {2, 3, 8}) {
            setNumThreads(threads);
            Mat out;
            cv::epf::edgePreservingFilter(src, out, p);
            EXPECT_EQ(0.0, cvtest::norm(out, ref, NORM_INF)) << threads << " threads, mode " << mode;
        }
    }
    setNumThreads(saved);
}

TEST(Epf_Layout, in_place_roi_vector_and_algorithm) {
    const Mat big = structuredRandom({60, 80}, CV_8UC3, 12);
    const Rect roi(7, 5, 50, 40);
    Mat expected;
    cv::epf::edgePreservingFilter(big(roi).clone(), expected, 9, 20);

    Mat out;
    cv::epf::edgePreservingFilter(big(roi), out, 9, 20);  // non-continuous input
    EXPECT_EQ(0.0, cvtest::norm(out, expected, NORM_INF));

    Mat work = big.clone();
    Mat view = work(roi);
    cv::epf::edgePreservingFilter(view, view, 9, 20);  // in place on a ROI
    EXPECT_EQ(0.0, cvtest::norm(work(roi), expected, NORM_INF));
    EXPECT_EQ(0.0, cvtest::norm(work(Rect(0, 0, 80, 5)), big(Rect(0, 0, 80, 5)), NORM_INF)) << "outside ROI touched";

    Ptr<cv::epf::EdgePreservingFilter> f = cv::epf::createEdgePreservingFilter();
    for (int k = 0; k < 3; ++k) {  // reuse buffers across calls and sizes
        f->apply(big(roi), out);
        EXPECT_EQ(0.0, cvtest::norm(out, expected, NORM_INF));
        Mat other;
        f->apply(big, other);
        EXPECT_EQ(other.size(), big.size());
    }
    EXPECT_GT(f->bufferBytes(), 0u);

    std::vector<float> v(200), w;
    for (int i = 0; i < 200; ++i) v[i] = (i < 100 ? 10.f : 90.f) + (i == 37 ? 75.f : 0.f);
    cv::epf::edgePreservingFilter1D(v, w, 9, 20);
    ASSERT_EQ(w.size(), v.size());
    EXPECT_NEAR(w[37], 10.f, 1e-3);
    EXPECT_NEAR(w[150], 90.f, 1e-3);
    std::vector<double> vd(v.begin(), v.end()), wd;
    cv::epf::edgePreservingFilter1D(vd, wd, 9, 20);
    ASSERT_EQ(wd.size(), vd.size());
    EXPECT_NEAR(wd[37], 10.0, 1e-6);
}

TEST(Epf_BadInput, every_case_names_the_parameter) {
    const Mat img = structuredRandom({20, 20}, CV_8UC3, 1);
    Mat out;
    auto withParams = [&](const Mat& src, std::function<void(EdgePreservingParams&)> edit) {
        return [&src, edit, &out]() {
            EdgePreservingParams p;
            edit(p);
            cv::epf::edgePreservingFilter(src, out, p);
        };
    };
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(Mat(), out, 9, 20); }, "src is empty"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(Mat(10, 10, CV_8SC1, Scalar(1)), out, 3, 20); },
                                    "src depth"));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { cv::epf::edgePreservingFilter(Mat(10, 10, CV_32SC1, Scalar(1)), out, 3, 20); }, "src depth"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 0, 20); }, "windowSize"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, -3, 20); }, "windowSize"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 4, 20); }, "must be odd"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 21, 20); }, "exceeds the data size"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 9, -5); },
                                    "threshold"));  // -1 is EPF_THRESHOLD_AUTO
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 9, -1e-9); }, "threshold"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 9, std::nan("")); }, "threshold"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 9, INFINITY); }, "threshold"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.windowSize = {}; }),
                                    "windowSize is empty"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img,
                                               [](EdgePreservingParams& p) {
                                                   p.windowSize = {3, 3, 3, 3};
                                               }),
                                    "windowSize has 4"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.mode = 7; }), "mode=7"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.borderType = BORDER_CONSTANT; }),
                                    "borderType"));
    EXPECT_TRUE(
        throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.windowShape = 9; }), "windowShape"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.distanceNorm = NORM_HAMMING; }),
                                    "distanceNorm"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.distanceNorm = NORM_L1; }),
                                    "distanceNorm"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.smoothingKernel = 4; }),
                                    "smoothingKernel"));
    EXPECT_TRUE(
        throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.impulseFactor = -1; }), "impulseFactor"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.impulseFactor = std::nan(""); }),
                                    "impulseFactor"));
    EXPECT_TRUE(
        throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.trustExponent = 0; }), "trustExponent"));
    EXPECT_TRUE(
        throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.trustExponent = 9; }), "trustExponent"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.smoothingKernel = 0; }),
                                    "smoothingKernel"));
    EXPECT_TRUE(
        throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.smoothingSigma = 0; }), "smoothingSigma"));
    EXPECT_TRUE(throwsCvErrorNaming(withParams(img, [](EdgePreservingParams& p) { p.smoothingSigma = std::nan(""); }),
                                    "smoothingSigma"));

    for (float bad : {std::nanf(""), INFINITY, -INFINITY}) {
        Mat f(8, 8, CV_32FC1, Scalar(1));
        f.at<float>(3, 4) = bad;
        EXPECT_TRUE(
            throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(f, out, 3, 0.5); }, "src contains NaN or Inf"));
        Mat d;
        f.convertTo(d, CV_64F);
        EXPECT_TRUE(
            throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(d, out, 3, 0.5); }, "src contains NaN or Inf"));
    }
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter1D(img, out, 3, 20); }, "1-D signal"));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            EdgePreservingParams p;
            p.threshold = -2;
            cv::epf::createEdgePreservingFilter(p);
        },
        "threshold"));

    // a failed call leaves the output untouched
    Mat keep(5, 5, CV_8UC1, Scalar(42));
    EXPECT_THROW(cv::epf::edgePreservingFilter(img, keep, 4, 20), cv::Exception);
    EXPECT_EQ(0.0, cvtest::norm(keep, Mat(5, 5, CV_8UC1, Scalar(42)), NORM_INF));
}

TEST(Epf_Limits, sizes_past_their_limit_are_refused_naming_it) {
    Mat out;
    // a header over one byte: the limit is checked before the data is touched (2 GiB is no unit test)
    uchar byte = 0;
    const Mat huge(65536, 32768, CV_8UC1, &byte);  // 2^31 elements, kMaxFilterElements + 1
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(huge, out, 3, 20); }, "kMaxFilterElements"));
    EXPECT_TRUE(out.empty());
    EdgePreservingParams p;
    p.smoothingKernel = cv::epf::kMaxSmoothingKernel + 2;
    const Mat img(40, 40, CV_8UC1, Scalar(7));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, p); }, "kMaxSmoothingKernel"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::createEdgePreservingFilter(p); }, "kMaxSmoothingKernel"));
    // 103^3 = 1092727 window elements > 2^20 (each fits the 103^3 volume)
    const int sizes[] = {103, 103, 103};
    const Mat volume(3, sizes, CV_8UC1, Scalar(1));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(volume, out, 103, 20); }, "kMaxWindowElements"));
    EXPECT_NO_THROW(cv::epf::edgePreservingFilter(img, out, 39, 20));  // inside the limits: unchanged
}

}  // namespace
}  // namespace opencv_test
