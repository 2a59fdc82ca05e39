// Tests of issue #18: impulses that hit whole pixels, single values or random values; thin structures
// that must survive; the robust noise estimate behind EPF_THRESHOLD_AUTO over depths and dimensions; the
// 1-D cells of thesis Table 2.2 through the 4-argument API. PSNR expectations were measured on the fixed
// seeds below (value in the comment) and are asserted with a margin; the kernels themselves are checked
// against the plain reference (epf_reference.hpp).
#include "test_precomp.hpp"
#include "epf_reference.hpp"
#include "filter_plan.hpp"

#include <opencv2/imgproc.hpp>

#include <limits>

namespace opencv_test {
namespace {

using cv::epf::EdgePreservingParams;

double psnr8(const Mat& a, const Mat& b) {
    const double rmse = cv::norm(a, b, NORM_L2) / std::sqrt((double)a.total() * a.channels());
    return 20 * std::log10(255.0 / std::max(rmse, 1e-12));
}

/** 96 x 96 8UC3 test card: smooth background, rectangles and a disc (edges), fine stripes (texture). */
Mat testCard() {
    Mat img(96, 96, CV_8UC3);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x)
            img.at<Vec3b>(y, x) = Vec3b((uchar)(60 + x), (uchar)(90 + y / 2), (uchar)(150 - x / 2));
    rectangle(img, Rect(10, 10, 30, 20), Scalar(200, 40, 40), FILLED);
    rectangle(img, Rect(55, 15, 25, 35), Scalar(30, 160, 220), FILLED);
    circle(img, Point(30, 65), 16, Scalar(240, 230, 60), FILLED);
    for (int x = 55; x < 90; x += 4) line(img, Point(x, 60), Point(x, 90), Scalar(20, 20, 20), 2);
    return img;
}

enum class Kind { wholePixel, perElement, randomValued };

/** Gaussian noise sigma, then impulses on `fraction` of the pixels (wholePixel: every channel to 0 or every
    channel to 255) or of the values (perElement: 0 or 255; randomValued: uniform 0..255). */
Mat corrupt(const Mat& clean, double sigma, Kind kind, double fraction, uint64 seed) {
    RNG rng(seed);
    Mat f;
    clean.convertTo(f, CV_32F);
    const int cn = clean.channels();
    for (int y = 0; y < f.rows; ++y) {
        float* row = f.ptr<float>(y);
        for (int x = 0; x < f.cols; ++x) {
            for (int c = 0; c < cn; ++c) row[x * cn + c] += (float)rng.gaussian(sigma);
            if (kind == Kind::wholePixel) {
                if (rng.uniform(0.0, 1.0) < fraction) {
                    const float v = rng.uniform(0, 2) ? 255.f : 0.f;
                    for (int c = 0; c < cn; ++c) row[x * cn + c] = v;
                }
                continue;
            }
            for (int c = 0; c < cn; ++c)
                if (rng.uniform(0.0, 1.0) < fraction)
                    row[x * cn + c] = kind == Kind::randomValued ? (float)rng.uniform(0, 256)
                                      : rng.uniform(0, 2)        ? 255.f
                                                                 : 0.f;
        }
    }
    Mat out;
    f.convertTo(out, clean.type());
    return out;
}

/** Best PSNR of the 3x3 and 5x5 median. */
double bestMedian(const Mat& clean, const Mat& noisy) {
    Mat m3, m5;
    medianBlur(noisy, m3, 3);
    medianBlur(noisy, m5, 5);
    return std::max(psnr8(clean, m3), psnr8(clean, m5));
}

/** One-pixel lines (horizontal, vertical, diagonal, an L corner, a cross) and small dots (2x2, 3x3) on a
    smooth background, no noise. */
Mat linesAndDots(int type) {
    Mat img(64, 64, CV_8UC3);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) img.at<Vec3b>(y, x) = Vec3b((uchar)(70 + x / 4), (uchar)(90 + y / 4), 110);
    line(img, Point(4, 6), Point(59, 6), Scalar(230, 210, 190), 1);
    line(img, Point(12, 12), Point(12, 58), Scalar(20, 20, 30), 1);
    line(img, Point(20, 14), Point(56, 50), Scalar(240, 60, 40), 1);
    line(img, Point(24, 40), Point(24, 58), Scalar(220, 220, 60), 1);  // L corner
    line(img, Point(24, 58), Point(44, 58), Scalar(220, 220, 60), 1);
    line(img, Point(50, 20), Point(50, 34), Scalar(10, 200, 10), 1);  // cross
    line(img, Point(43, 27), Point(57, 27), Scalar(10, 200, 10), 1);
    rectangle(img, Rect(34, 10, 2, 2), Scalar(250, 250, 250), FILLED);
    rectangle(img, Rect(40, 44, 3, 3), Scalar(5, 5, 5), FILLED);
    rectangle(img, Rect(52, 54, 2, 2), Scalar(40, 40, 220), FILLED);
    if (CV_MAT_CN(type) == 1) cvtColor(img, img, COLOR_BGR2GRAY);
    return img;
}

TEST(Epf_Structures, one_pixel_lines_and_small_dots_survive) {
    for (int type : {CV_8UC3, CV_8UC1})
        for (double tau : {(double)cv::epf::EPF_THRESHOLD_AUTO, 20.0}) {
            const Mat src = linesAndDots(type);
            Mat out;
            cv::epf::edgePreservingFilter(src, out, 9, tau);
            Mat diff;
            absdiff(src, out, diff);
            double worst = 0;
            minMaxLoc(diff.reshape(1), nullptr, &worst);
            const double p = psnr8(src, out);
            std::cout << typeToString(type) << " tau " << tau << ": PSNR " << p << " dB, max change " << worst << "\n";
            if (tau == cv::epf::EPF_THRESHOLD_AUTO) {
                // noise-free data: the automatic threshold is small (0.02 of the spread) and the impulse
                // stage keeps lines, their ends, corners, crossings and 2x2 / 3x3 dots; measured: output
                // identical to the input (max change 0) in colour and grey
                EXPECT_GT(p, 48.0) << typeToString(type);
                EXPECT_LE(worst, 10) << typeToString(type);
            } else {
                // tau 20 assumes noise of sigma about 6 (colour) / 10 (grey) and smooths a one-pixel line of
                // contrast 50 a little (measured: colour 41.4 dB, max change 32; grey 36.1 dB, max change
                // 40): the lines stay, with less contrast (the Wiener gain of their windows is below 1)
                EXPECT_GT(p, CV_MAT_CN(type) == 3 ? 40.0 : 35.0) << typeToString(type);
            }
        }
}

TEST(Epf_Structures, isolated_one_pixel_speck_removed_unless_keep_specks) {
    Mat src(21, 21, CV_8UC3, Scalar(80, 90, 100));
    src.at<Vec3b>(10, 10) = Vec3b(250, 250, 250);
    EdgePreservingParams p;
    p.windowSize = {5};
    Mat out;
    cv::epf::edgePreservingFilter(src, out, p);
    EXPECT_EQ(out.at<Vec3b>(10, 10), Vec3b(80, 90, 100));
    p.keepSpecks = true;
    cv::epf::edgePreservingFilter(src, out, p);
    EXPECT_GT(out.at<Vec3b>(10, 10)[0], 200);
}

/** The filter against the plain reference on a 37 x 29 crop of the test card with the given noise, in
    colour and grey (d 5, threshold tau). */
void expectImpulsesMatchReference(double sigma, Kind kind, double fraction, uint64 seed, double tau) {
    const Mat clean = testCard()(Rect(0, 0, 37, 29)).clone();
    const Mat noisy = corrupt(clean, sigma, kind, fraction, seed);
    EdgePreservingParams p;
    p.windowSize = {5};
    p.threshold = tau;
    Mat ours, grey;
    cv::epf::edgePreservingFilter(noisy, ours, p);
    EXPECT_MAT_NEAR(ours, epf_reference::defaultMode(noisy, p), 1.0) << "kind " << (int)kind;
    cvtColor(noisy, grey, COLOR_BGR2GRAY);
    cv::epf::edgePreservingFilter(grey, ours, p);
    EXPECT_MAT_NEAR(ours, epf_reference::defaultMode(grey, p), 1.0) << "grey, kind " << (int)kind;
}

TEST(Epf_Impulses, kernels_match_reference_for_every_impulse_kind) {
    int seed = 1;
    for (Kind kind : {Kind::wholePixel, Kind::perElement, Kind::randomValued})
        expectImpulsesMatchReference(5, kind, 0.1, seed++, 20);
}

TEST(Epf_Impulses, dense_impulses_match_reference) {
    // 20 % of the values: impulses are common, so both passes need three close neighbours
    // (impulse_density.cpp); the crop is small enough (35 x 27 interior elements) for the filter to count
    // the share on every element, as the reference does
    int seed = 11;
    for (Kind kind : {Kind::perElement, Kind::randomValued}) expectImpulsesMatchReference(0, kind, 0.2, seed++, 15);
}

TEST(Epf_Impulses, uniform_noise_matches_reference) {
    // noise-like data, the impulse stage's worst case: most values are outliers, on both sides, with one,
    // two or no close neighbours, and most elements take the whole-pixel (sibling) test; the vector path
    // of images must give what the plain reference gives, for every depth it runs in (float and double),
    // and the element sides of that test by vectors (2, 3, 4 channels) and value by value (7, 12)
    int seed = 21;
    for (int type :
         {CV_8UC3, CV_8UC1, CV_16UC3, CV_32FC3, CV_64FC1, CV_32FC4, CV_8UC2, CV_64FC3, CV_16UC(7), CV_8UC(12)}) {
        const int depth = CV_MAT_DEPTH(type);
        const double range = depth == CV_8U ? 256 : depth == CV_16U ? 4000 : 1;
        Mat noise(29, 37, type);
        cv::RNG(seed++).fill(noise, cv::RNG::UNIFORM, 0, range);
        for (double tauShare : {10 / 256.0, 20 / 256.0, 60 / 256.0}) {
            EdgePreservingParams p;
            p.windowSize = {5};
            p.threshold = tauShare * range;
            Mat ours;
            cv::epf::edgePreservingFilter(noise, ours, p);
            const double tolerance = depth == CV_32F || depth == CV_64F ? 1e-4 : 1.0;
            EXPECT_LE(cvtest::norm(ours, epf_reference::defaultMode(noise, p), NORM_INF), tolerance)
                << "type " << type << ", tau " << p.threshold;
        }
    }
}

#ifdef RV_HAVE_CPU_VARIANT_AVX2
// (only in the standalone build: inside an OpenCV tree the internal counter is not exported)
TEST(Epf_Impulses, uniform_noise_stays_on_the_vector_path) {
    // bounded work on noise-like input without a timing assertion: the impulse stage settles values of
    // images by whole vectors; only row tails and the line-end test of a value with one close neighbour go
    // one value at a time. Before the vector path every value of a vector holding an outlier did, i.e.
    // nearly all of them (measured with the vector path switched off: 1.10 tests per value and pass in colour,
    // where the whole-pixel test adds some, 0.83 in grey; with it 0.002 and 0.005)
    for (int type : {CV_8UC3, CV_8UC1}) {
        Mat noise(480, 640, type), out;
        cv::RNG(7).fill(noise, cv::RNG::UNIFORM, 0, 256);
        const unsigned long long before = cv::epf::detail::scalarImpulseTests();
        cv::epf::edgePreservingFilter(noise, out, 9, 20);
        const double perValueAndPass =
            double(cv::epf::detail::scalarImpulseTests() - before) / (2.0 * (double)noise.total() * noise.channels());
        EXPECT_LT(perValueAndPass, 0.05) << "type " << type;
    }
}
#endif

TEST(Epf_Impulses, dense_impulses_removed_better_than_by_the_median) {
    // per-element salt-and-pepper on 20 % of the values: clusters of two or three impulses of one kind are
    // common, and with two close neighbours needed they survived as "structure" (on the bench photos 17.4
    // dB before the density rule, README); the best median removes them
    const Mat clean = testCard();
    const Mat noisy = corrupt(clean, 0, Kind::perElement, 0.2, 78);
    Mat out;
    cv::epf::edgePreservingFilter(noisy, out, 5, 15);
    const double ours = psnr8(clean, out), median = bestMedian(clean, noisy);
    std::cout << "per-element 20 %: epf " << ours << " median " << median << "\n";
    EXPECT_GT(ours, median);  // measured: 23.40 against 21.27
}

TEST(Epf_Impulses, one_pixel_line_survives_common_impulses) {
    // 10 % salt-and-pepper away from a one-pixel line (impulses common: both passes need three close
    // neighbours); the line's interior has two close neighbours opposite each other and is kept, its ends
    // are not (one element per end and pass)
    Mat src(41, 41, CV_8UC1, Scalar(100));
    RNG rng(5);
    for (int y = 0; y < src.rows; ++y)
        for (int x = 0; x < src.cols; ++x)
            if (std::abs(x - 20) > 2 && rng.uniform(0.0, 1.0) < 0.1) src.at<uchar>(y, x) = rng.uniform(0, 2) ? 255 : 0;
    for (int y = 8; y <= 32; ++y) src.at<uchar>(y, 20) = 200;
    Mat out;
    cv::epf::edgePreservingFilter(src, out, 5, 10);
    for (int y = 11; y <= 29; ++y) EXPECT_GT(out.at<uchar>(y, 20), 150) << "line element " << y;
    int impulsesLeft = 0;
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x)
            impulsesLeft += std::abs(x - 20) > 2 && std::abs(out.at<uchar>(y, x) - 100) > 50;
    EXPECT_LE(impulsesLeft, 3);
}

struct ImpulseCase {
    const char* name;
    double sigma;
    Kind kind;
    double fraction;
    bool grey;
    int d;
    double tau;
    double measured;  // our PSNR on the fixed seed, for the record (asserted: > measured - 0.5)
};

TEST(Epf_Impulses, beats_the_median_on_every_impulse_kind) {
    const ImpulseCase cases[] = {
        // measured with the rule for common impulses (impulse_density.cpp: three close neighbours, line ends
        // not kept); before it 30.65, 31.29, 28.84, 30.71: the card's one-pixel gaps between its stripes lose
        // their ends, which costs more here than on photos (README)
        {"whole-pixel 4 % + sigma 5", 5, Kind::wholePixel, 0.04, false, 5, 20, 29.74},  // median 23.10
        {"per-element 5 %", 0, Kind::perElement, 0.05, false, 5, 10, 30.96},            // median 23.04
        {"random-valued 10 %", 0, Kind::randomValued, 0.10, false, 5, 5, 26.94},        // median 22.59
        {"grey sigma 10 + 5 %", 10, Kind::perElement, 0.05, true, 5, 20, 30.85},        // median 23.52
    };
    Mat card = testCard();
    for (const ImpulseCase& c : cases) {
        Mat clean = card;
        if (c.grey) cvtColor(card, clean, COLOR_BGR2GRAY);
        const Mat noisy = corrupt(clean, c.sigma, c.kind, c.fraction, 77);
        Mat out, outAuto;
        cv::epf::edgePreservingFilter(noisy, out, c.d, c.tau);
        cv::epf::edgePreservingFilter(noisy, outAuto, c.d, cv::epf::EPF_THRESHOLD_AUTO);
        const double ours = psnr8(clean, out), autoP = psnr8(clean, outAuto), median = bestMedian(clean, noisy);
        std::cout << c.name << ": epf " << ours << " auto " << autoP << " median " << median << "\n";
        EXPECT_GT(ours, median) << c.name;
        EXPECT_GT(autoP, median) << c.name << " (automatic threshold)";
        EXPECT_GT(ours, c.measured - 0.5) << c.name;
        EXPECT_GT(autoP, ours - 0.5) << c.name << " (automatic threshold within 0.5 dB of the fixed one)";
    }
}

/** Smooth data (a ramp along every axis) plus Gaussian noise of the given sigma per channel. */
Mat noisyRamp(const std::vector<int>& size, int depth, const std::vector<double>& sigma, double base, double slope,
              uint64 seed, double impulses = 0, double lo = 0, double hi = 0) {
    RNG rng(seed);
    const int cn = (int)sigma.size();
    Mat d((int)size.size(), size.data(), CV_MAKETYPE(CV_64F, cn));
    std::vector<int> idx(size.size());
    for (size_t k = 0; k < d.total(); ++k) {
        size_t r = k;
        double ramp = base;  // smooth: a slow sinusoid of amplitude 100 * slope along every axis
        for (int a = (int)size.size() - 1; a >= 0; --a)
            idx[a] = (int)(r % size[a]), r /= size[a], ramp += 100 * slope * std::sin(idx[a] * 0.03);
        double* e = d.ptr<double>(idx.data());
        for (int c = 0; c < cn; ++c) {
            e[c] = ramp + rng.gaussian(sigma[c]);
            if (impulses > 0 && rng.uniform(0.0, 1.0) < impulses) e[c] = rng.uniform(0, 2) ? hi : lo;
        }
    }
    Mat out;
    d.convertTo(out, CV_MAKETYPE(depth, cn));
    return out;
}

TEST(Epf_NoiseEstimate, known_sigma_over_depths_and_dimensions) {
    struct DepthCase {
        int depth;
        double base, slope, unit;  // unit: sigma scale of this depth
    };
    const DepthCase depths[] = {{CV_8U, 100, 0.2, 1},
                                {CV_16U, 20000, 5, 20},
                                {CV_16S, -3000, 5, 20},
                                {CV_32F, 0.2, 0.001, 0.01},
                                {CV_64F, -5, 0.001, 0.01}};
    const std::vector<std::vector<int>> shapes = {{1, 20000}, {20000, 1}, {160, 170}, {26, 27, 28}};
    uint64 seed = 5;
    for (const DepthCase& dc : depths)
        for (const std::vector<int>& shape : shapes) {
            const std::vector<double> sigma = {2 * dc.unit, 5 * dc.unit, 10 * dc.unit};
            const Mat src = noisyRamp(shape, dc.depth, sigma, dc.base, dc.slope, seed++);
            const std::vector<double> est = cv::epf::estimateNoiseSigma(src);
            ASSERT_EQ(est.size(), sigma.size());
            for (size_t c = 0; c < sigma.size(); ++c)
                EXPECT_NEAR(est[c], sigma[c], 0.08 * sigma[c] + (dc.depth == CV_8U ? 0.15 : 0.0))
                    << "depth " << dc.depth << " dims " << src.dims << " rows " << src.size[0] << " channel " << c;
            // the threshold follows from the estimate: tau = 2.3 sqrt(sum sigma^2) for colour data
            const double norm = std::sqrt(est[0] * est[0] + est[1] * est[1] + est[2] * est[2]);
            EXPECT_NEAR(cv::epf::estimateThreshold(src), 2.3 * norm, 1e-9 * norm + 1e-12);
        }
}

TEST(Epf_NoiseEstimate, ignores_impulses_and_edges) {
    // salt-and-pepper on every channel: the estimate stays close to the Gaussian part (measured at 5 %:
    // 4.20, 7.66; 20 % and other depths and dimensions in the test above)
    const Mat withImpulses = noisyRamp({150, 150}, CV_8U, {4, 8}, 60, 0.3, 9, 0.05, 0, 255);
    const std::vector<double> est = cv::epf::estimateNoiseSigma(withImpulses);
    std::cout << "sigma 4 / 8 with 5 % impulses: " << est[0] << " " << est[1] << "\n";
    EXPECT_NEAR(est[0], 4.0, 0.6);
    EXPECT_NEAR(est[1], 8.0, 1.2);
    // a step edge of 100 through the middle changes little
    Mat edge = noisyRamp({120, 120}, CV_32F, {1.0}, 0, 0, 10);
    edge.colRange(60, 120) += 100;
    EXPECT_NEAR(cv::epf::estimateNoiseSigma(edge)[0], 1.0, 0.1);
    // one channel: tau = 2 sigma
    const double s = cv::epf::estimateNoiseSigma(edge)[0];
    // floor: 0.04 of the 10-90 % spread of the positions that stand out least (100 + noise)
    EXPECT_NEAR(cv::epf::estimateThreshold(edge), std::max(2.0 * s, 0.04 * 101.6), 0.1);
}

TEST(Epf_NoiseEstimate, known_sigma_with_impulses_over_depths_and_dimensions) {
    // salt-and-pepper to the ends of each depth's range on 5 % and 20 % of the values; the pairs and
    // clusters of dense impulses must not count as noise (before issue #18's fix: 36-51 % high at 20 %,
    // and 4-10x the true sigma on textured photos); volumes take the second difference over their two
    // innermost axes
    struct DepthCase {
        int depth;
        double base, slope, unit, lo, hi;
    };
    const DepthCase depths[] = {{CV_8U, 100, 0.2, 1, 0, 255},
                                {CV_16U, 20000, 5, 20, 0, 65535},
                                {CV_16S, -3000, 5, 20, -32768, 32767},
                                {CV_32F, 0.2, 0.001, 0.01, -1, 1},
                                {CV_64F, -5, 0.001, 0.01, -6, -4}};
    const std::vector<std::vector<int>> shapes = {{1, 20000}, {20000, 1}, {160, 170}, {26, 27, 28}};
    uint64 seed = 40;
    for (double fraction : {0.05, 0.20})
        for (const DepthCase& dc : depths)
            for (const std::vector<int>& shape : shapes) {
                const std::vector<double> sigma = {4 * dc.unit, 8 * dc.unit};
                const Mat src = noisyRamp(shape, dc.depth, sigma, dc.base, dc.slope, seed++, fraction, dc.lo, dc.hi);
                const std::vector<double> est = cv::epf::estimateNoiseSigma(src);
                ASSERT_EQ(est.size(), sigma.size());
                for (size_t c = 0; c < sigma.size(); ++c)  // measured: 0.88-1.11 of the true sigma
                    EXPECT_NEAR(est[c], sigma[c], 0.15 * sigma[c])
                        << "impulses " << fraction << " depth " << dc.depth << " dims " << src.dims << " rows "
                        << src.size[0] << " channel " << c;
            }
}

/** 8UC3, 200 x 200: a fine texture common to the three channels (luminance, amplitude `amp`) on a mid-grey
    plus independent Gaussian noise of standard deviation sigma on every value. */
Mat sharedTexture(double amp, double sigma, uint64 seed) {
    RNG rng(seed);
    Mat img(200, 200, CV_8UC3);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const double t = 120 + amp * std::sin(x * 2.1) * std::sin(y * 1.7);
            for (int c = 0; c < 3; ++c) img.at<Vec3b>(y, x)[c] = saturate_cast<uchar>(t + 10 * c + rng.gaussian(sigma));
        }
    return img;
}

TEST(Epf_NoiseEstimate, texture_shared_by_the_channels_is_not_noise) {
    const Mat img = sharedTexture(8, 5, 71);
    Mat channel0;
    extractChannel(img, channel0, 0);
    const double alone = cv::epf::estimateNoiseSigma(channel0)[0];
    EXPECT_GT(alone, 6.5) << "one channel alone cannot tell the texture from noise";  // measured 6.92
    for (double s : cv::epf::estimateNoiseSigma(img)) EXPECT_NEAR(s, 5.0, 0.5);       // measured 5.19 (channel 0)
    std::cout << "alone " << alone << " est " << cv::epf::estimateNoiseSigma(img)[0] << "\n";
    // a grey image stored as colour (equal channels, equal noise): the colour differences are zero, the
    // estimate is the grey one
    Mat grey, asColour;
    cvtColor(img, grey, COLOR_BGR2GRAY);
    cvtColor(grey, asColour, COLOR_GRAY2BGR);
    const double g = cv::epf::estimateNoiseSigma(grey)[0];
    for (double s : cv::epf::estimateNoiseSigma(asColour)) EXPECT_DOUBLE_EQ(s, g);
}

TEST(Epf_AutoThreshold, picks_the_tau_of_the_known_noise_and_filters_with_it) {
    const Mat clean = testCard();
    const Mat noisy = corrupt(clean, 8, Kind::perElement, 0.0, 77);
    const double tau = cv::epf::estimateThreshold(noisy);
    EXPECT_NEAR(tau, 2.3 * std::sqrt(3.0) * 8, 0.1 * 2.3 * std::sqrt(3.0) * 8);  // colour: 2.3 sqrt(3 sigma^2)
    Mat autoOut, fixedOut;
    cv::epf::edgePreservingFilter(noisy, autoOut, 5, cv::epf::EPF_THRESHOLD_AUTO);
    cv::epf::edgePreservingFilter(noisy, fixedOut, 5, tau);
    EXPECT_EQ(0.0, cv::norm(autoOut, fixedOut, NORM_INF)) << "EPF_THRESHOLD_AUTO is the filter at estimateThreshold";
    double best = 0;
    for (double t : {10, 15, 20, 30, 40, 60, 80}) {
        cv::epf::edgePreservingFilter(noisy, fixedOut, 5, t);
        best = std::max(best, psnr8(clean, fixedOut));
    }
    std::cout << "tau " << tau << " auto " << psnr8(clean, autoOut) << " best " << best << "\n";
    EXPECT_GT(psnr8(clean, autoOut), best - 0.3) << "within 0.3 dB of the best tau of the grid";  // 39.88 / 39.86
}

TEST(Epf_NoiseEstimate, constant_and_tiny_data) {
    EXPECT_EQ(cv::epf::estimateNoiseSigma(Mat(30, 30, CV_8UC3, Scalar::all(7))), std::vector<double>(3, 0.0));
    EXPECT_EQ(cv::epf::estimateThreshold(Mat(30, 30, CV_8UC1, Scalar(7))), 0.0);
    EXPECT_EQ(cv::epf::estimateNoiseSigma(Mat(4, 4, CV_32FC1, Scalar(1))), std::vector<double>(1, 0.0)) << "too small";
    // constant data: the automatic threshold is 0 and the filter returns the input
    const Mat flat(30, 30, CV_8UC3, Scalar(1, 2, 3));
    Mat out;
    cv::epf::edgePreservingFilter(flat, out, 5, cv::epf::EPF_THRESHOLD_AUTO);
    EXPECT_EQ(0.0, cv::norm(flat, out, NORM_INF));
}

TEST(Epf_NoiseEstimate, bad_input_names_the_problem) {
    EXPECT_TRUE(throwsCvErrorNaming([] { cv::epf::estimateNoiseSigma(Mat()); }, "src is empty"));
    EXPECT_TRUE(throwsCvErrorNaming([] { cv::epf::estimateThreshold(Mat(10, 10, CV_32SC1, Scalar(1))); }, "src depth"));
    Mat f(10, 10, CV_32FC1, Scalar(1));
    f.at<float>(2, 3) = std::nanf("");
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::estimateNoiseSigma(f); }, "NaN"));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            Mat out;
            cv::epf::edgePreservingFilter(f, out, 3, cv::epf::EPF_THRESHOLD_AUTO);
        },
        "NaN"));
    Mat img(10, 10, CV_8UC1, Scalar(3)), out;
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 3, std::nan("")); }, "threshold"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cv::epf::edgePreservingFilter(img, out, 3, -2); }, "EPF_THRESHOLD_AUTO"));
}

// ---- thesis Table 2.2 cells through the 4-argument API ----

enum Shape { kAlternating, kSawtooth, kSinusoid };

Mat thesisSignal(Shape shape) {
    Mat s(1, 1000, CV_32F);
    for (int x = 0; x < 1000; ++x)
        s.at<float>(x) = shape == kAlternating ? ((x / 100) % 2 ? 100.f : 0.f)
                         : shape == kSawtooth  ? (float)(x - 100 * (x / 100))
                                               : (float)(50 + 50 * std::sin(2 * CV_PI * x / 250));
    return s;
}

/** Thesis 2.3.4 noise: Gaussian (mean 1, sigma 10) and/or 5 % salt-and-pepper to the signal's min / max. */
Mat thesisNoise(const Mat& clean, bool gauss, bool sp, uint64 seed) {
    RNG rng(seed);
    double lo, hi;
    minMaxLoc(clean, &lo, &hi);
    Mat n = clean.clone();
    for (int x = 0; x < n.cols; ++x) {
        float& v = n.at<float>(x);
        if (gauss) v += (float)(1 + rng.gaussian(10));
        if (sp && rng.uniform(0.0, 1.0) < 0.05) v = (float)(rng.uniform(0, 2) ? hi : lo);
    }
    return n;
}

double rmse(const Mat& a, const Mat& b) { return cv::norm(a, b, NORM_L2) / std::sqrt((double)a.total()); }

void median1D(const Mat& in, Mat& out, int k) {
    out.create(in.size(), in.type());
    std::vector<float> w(k);
    for (int i = 0; i < in.cols; ++i) {
        for (int j = 0; j < k; ++j) w[j] = in.at<float>(borderInterpolate(i + j - k / 2, in.cols, BORDER_REFLECT_101));
        std::nth_element(w.begin(), w.begin() + k / 2, w.end());
        out.at<float>(i) = w[k / 2];
    }
}

TEST(Epf_Table22, four_argument_api_beats_the_median_in_its_cells) {
    // (d, tau) chosen by bench/epf_quality_1d on its tuning trials (other seeds than these)
    struct Cell {
        Shape shape;
        bool gauss;
        int d;
        double tau;
    };
    const Cell cells[] = {{kAlternating, false, 81, 2}, {kSawtooth, false, 81, 3}, {kSinusoid, false, 3, 2},
                          {kAlternating, true, 31, 30}, {kSawtooth, true, 11, 30}, {kSinusoid, true, 21, 40}};
    for (const Cell& c : cells) {
        const Mat clean = thesisSignal(c.shape);
        double ours = 0, median[8] = {0};
        const int ks[8] = {3, 5, 7, 9, 11, 15, 21, 31};
        for (int trial = 0; trial < 10; ++trial) {
            const Mat noisy = thesisNoise(clean, c.gauss, true, 900 + trial);
            Mat out;
            cv::epf::edgePreservingFilter(noisy, out, c.d, c.tau);
            ours += rmse(out, clean) / 10;
            for (int k = 0; k < 8; ++k) {
                median1D(noisy, out, ks[k]);
                median[k] += rmse(out, clean) / 10;
            }
        }
        const double bestMedian = *std::min_element(median, median + 8);
        std::cout << "signal " << c.shape << " gauss " << c.gauss << ": epf " << ours << " median " << bestMedian
                  << "\n";
        EXPECT_LT(ours, bestMedian) << "signal " << c.shape << " gauss " << c.gauss << " d " << c.d << " tau " << c.tau;
    }
}

/** Mean RMSE over 10 noisy trials (seeds 900..909) of filter against the clean signal. */
template <typename Filter>
double meanRmse(const Mat& clean, bool gauss, Filter filter) {
    double sum = 0;
    for (int trial = 0; trial < 10; ++trial) {
        const Mat noisy = thesisNoise(clean, gauss, true, 900 + trial);
        Mat out;
        filter(noisy, out);
        sum += rmse(out, clean);
    }
    return sum / 10;
}

TEST(Epf_Table22, signal_defaults_beat_the_median_where_the_image_defaults_lose) {
    // Sawtooth, Gaussian sigma 10 + 5 % s&p, at the (d, tau) bench/epf_quality_1d chose for the plain API
    // on its tuning trials. With the image defaults (impulseFactor 3, trustExponent 1) the impulse threshold
    // 3 tau = 90 lets most impulses through and the median wins (bench: 6.83 against 6.46).
    const Mat clean = thesisSignal(kSawtooth);
    const int d = 11;
    const double tau = 30;
    const double ours =
        meanRmse(clean, true, [&](const Mat& in, Mat& out) { cv::epf::edgePreservingFilter(in, out, d, tau); });
    EdgePreservingParams imageDefaults;
    imageDefaults.windowSize = {d};
    imageDefaults.threshold = tau;
    const double before =
        meanRmse(clean, true, [&](const Mat& in, Mat& out) { cv::epf::edgePreservingFilter(in, out, imageDefaults); });
    double median = std::numeric_limits<double>::max();
    for (int k : {3, 5, 7, 9, 11, 15, 21})
        median = std::min(median, meanRmse(clean, true, [&](const Mat& in, Mat& out) { median1D(in, out, k); }));
    std::cout << "sawtooth gauss+s&p: signal defaults " << ours << " image defaults " << before << " median " << median
              << "\n";
    EXPECT_LT(ours, 0.85 * median);  // bench: 4.66 against 6.46
    EXPECT_GT(before, median);       // the image defaults lose this cell: the test tells the two apart
}

TEST(Epf_Table22, signal_defaults_apply_to_1d_input_only) {
    RNG rng(5);
    Mat signal(1, 300, CV_32F), image(40, 50, CV_8UC3), grey(40, 50, CV_8U);
    rng.fill(signal, RNG::UNIFORM, 0, 100);
    rng.fill(image, RNG::UNIFORM, 0, 256);
    rng.fill(grey, RNG::UNIFORM, 0, 256);
    EdgePreservingParams p;
    p.windowSize = {9};
    p.threshold = 20;
    Mat plain, full;
    for (const Mat& img : {image, grey}) {  // images: the EdgePreservingParams defaults
        cv::epf::edgePreservingFilter(img, plain, 9, 20);
        cv::epf::edgePreservingFilter(img, full, p);
        EXPECT_EQ(0, cv::norm(plain, full, NORM_INF));
    }
    p.impulseFactor = cv::epf::kSignalImpulseFactor;
    p.trustExponent = cv::epf::kSignalTrustExponent;
    cv::epf::edgePreservingFilter(signal, full, p);
    for (const Mat& s : {signal, Mat(signal.t())}) {  // both layouts, and the 1-D entry point
        cv::epf::edgePreservingFilter(s, plain, 9, 20);
        EXPECT_EQ(0, cv::norm(plain.reshape(1, 1), full, NORM_INF));
        cv::epf::edgePreservingFilter1D(s, plain, 9, 20);
        EXPECT_EQ(0, cv::norm(plain.reshape(1, 1), full, NORM_INF));
    }
    std::vector<float> v(signal.begin<float>(), signal.end<float>()), out;
    cv::epf::edgePreservingFilter1D(v, out, 9, 20);
    EXPECT_EQ(0, cv::norm(Mat(out).reshape(1, 1), full, NORM_INF));
    EdgePreservingParams imageDefaults = p;
    imageDefaults.impulseFactor = EdgePreservingParams().impulseFactor;
    imageDefaults.trustExponent = EdgePreservingParams().trustExponent;
    cv::epf::edgePreservingFilter(signal, plain, imageDefaults);
    EXPECT_GT(cv::norm(plain, full, NORM_INF), 0);  // the signal defaults do change the result
}

}  // namespace
}  // namespace opencv_test
