// cv::epf::edgePreservingFilter on shapes, depths, channel counts, dimensions (1-4) and parameters decoded from
// the input. Two kinds of case, picked by the first byte:
// - valid parameters on a small input (at most 1024 values, windows up to 7, both shrunk until the reference's
//   work is small, boundReferenceWork): the result has the input's type
//   and size and matches the plain reference implementation of the tests (modules/epf/test/epf_reference.hpp)
//   within the tests' tolerance (1e-4 for floating point data, one rounding step for integers);
// - raw parameters (any integers, any double bit patterns, NaN and infinities included): the filter either
//   runs or raises cv::Exception, never crashes or runs out of memory.
#include "fuzz_util.hpp"

#include "epf_reference.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>

#include <climits>

namespace {

using cv::epf::EdgePreservingParams;

const int kDepths[] = {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F};
const int kBorders[] = {cv::BORDER_REFLECT_101, cv::BORDER_REFLECT, cv::BORDER_REPLICATE, cv::BORDER_WRAP};

/** Data scale per depth: the threshold and the values are drawn in these units. */
double unitOf(int depth) { return depth == CV_32F || depth == CV_64F ? 1.0 / 255 : depth == CV_8U ? 1.0 : 100.0; }

/** A shape of 1-4 dimensions with at most @p maxElements elements. */
std::vector<int> decodeShape(rvfuzz::ByteReader& in, int maxElements) {
    const int dims = in.range(1, 4);
    std::vector<int> size;
    int total = 1;
    for (int a = 0; a < dims; ++a) {
        const int n = std::max(1, std::min(in.range(1, dims == 1 ? 200 : 16), maxElements / total));
        size.push_back(n);
        total *= n;
    }
    if (dims == 1) size.insert(size.begin(), 1);  // a 1 x N signal, as the 1-D CSV tool passes it
    return size;
}

cv::Mat decodeData(rvfuzz::ByteReader& in, const std::vector<int>& size, int type) {
    cv::Mat m((int)size.size(), size.data(), type);
    const int depth = CV_MAT_DEPTH(type);
    cv::Mat values((int)size.size(), size.data(), CV_MAKETYPE(CV_64F, CV_MAT_CN(type)));
    double* v = values.ptr<double>();
    for (size_t i = 0; i < values.total() * values.channels(); ++i)
        v[i] = (depth == CV_16S ? (double)in.byte() - 128 : (double)in.byte()) * unitOf(depth);
    values.convertTo(m, type);
    return m;
}

EdgePreservingParams decodeValidParams(rvfuzz::ByteReader& in, int depth, int cn) {
    EdgePreservingParams p;
    p.mode = in.range(0, 1);
    p.windowSize = {1 + 2 * in.range(0, 3)};
    p.threshold = in.range(0, 255) * unitOf(depth) * std::sqrt((double)cn) / 4;
    p.smoothingKernel = 1 + 2 * in.range(0, 2);
    p.smoothingSigma = 0.3 + 0.1 * in.range(0, 12);
    p.borderType = kBorders[in.range(0, 3)];
    p.windowShape = in.range(0, 2);
    p.impulseFactor = 0.5 * in.range(0, 8);
    p.trustExponent = in.range(1, 8);
    static const int norms[] = {cv::NORM_L2, cv::NORM_L1, cv::NORM_INF};  // the default mode takes L2 only
    p.distanceNorm = p.mode == cv::epf::EPF_MODE_THESIS ? norms[in.range(0, 2)] : cv::NORM_L2;
    p.keepSpecks = in.range(0, 1) == 1;
    return p;
}

EdgePreservingParams decodeRawParams(rvfuzz::ByteReader& in) {
    EdgePreservingParams p;
    p.mode = in.range(-2, 3);
    p.windowSize.resize(in.range(0, 5));
    for (int& w : p.windowSize) w = (int)(in.anyDouble() > 0 ? in.range(-3, 1 << 20) : in.range(-3, 11));
    p.threshold = in.byte() < 128 ? in.anyDouble() : in.range(-2, 1000);
    p.smoothingKernel = in.range(-3, 1 << 16);
    p.smoothingSigma = in.anyDouble();
    p.borderType = in.range(-1, 17);
    p.windowShape = in.range(-1, 3);
    p.impulseFactor = in.anyDouble();
    p.trustExponent = in.range(-1, 10);
    p.distanceNorm = in.range(0, 8);
    p.keepSpecks = in.range(0, 1) == 1;
    return p;
}

/** The reference's work for a case: for every value, every window covering it and each window's elements
(window volume squared), the smoothing taps, and in the default mode with impulses the 3^n neighbours of each
neighbour. */
size_t referenceWork(const std::vector<int>& shape, int cn, const EdgePreservingParams& p) {
    size_t total = (size_t)cn, window = 1, kernel = 1, neighbours = 1;
    for (int n : shape)
        if (n > 1)
            total *= (size_t)n, window *= (size_t)p.windowSize[0], kernel *= (size_t)p.smoothingKernel, neighbours *= 3;
    const bool impulses = p.mode == cv::epf::EPF_MODE_DEFAULT && p.impulseFactor > 0;
    return total * (window * window + kernel + (impulses ? neighbours * neighbours : 0));
}

/** Shrinks the window, the smoothing kernel and then the largest axis until the reference's work is at most
60000 (about 0.2 s per case under the sanitizers: the plain reference does about 0.3 million a second there). */
void boundReferenceWork(std::vector<int>& shape, int cn, EdgePreservingParams& p) {
    while (referenceWork(shape, cn, p) > 60000) {
        if (p.smoothingKernel > 1 && p.smoothingKernel >= p.windowSize[0])
            p.smoothingKernel -= 2;
        else if (p.windowSize[0] > 3)
            p.windowSize[0] -= 2;
        else {
            int& largest = *std::max_element(shape.begin(), shape.end());
            if (largest <= 1) break;
            largest = (largest + 1) / 2;
        }
    }
    // a window longer than the data along an axis is refused (StsBadArg), not valid input; one element is
    // data of size 1 along one axis
    const int shortest = std::max(1, *std::min_element(shape.begin(), shape.end(), [](int a, int b) {
                                      return (a > 1 ? a : INT_MAX) < (b > 1 ? b : INT_MAX);
                                  }));
    while (p.windowSize[0] > shortest) p.windowSize[0] -= 2;
}

/** |filter - reference| (max norm) with the threshold scaled by @p tauScale. */
double differenceFromReference(const cv::Mat& src, EdgePreservingParams p, double tauScale) {
    p.threshold *= tauScale;
    cv::Mat ours;
    cv::epf::edgePreservingFilter(src, ours, p);
    if (ours.type() != src.type() || ours.size != src.size)
        rvfuzz::fail("epf output type or size differs from the input", cv::typeToString(src.type()));
    const int64 start = cv::getTickCount();
    const cv::Mat ref = p.mode == cv::epf::EPF_MODE_THESIS ? opencv_test::epf_reference::thesis(src, p)
                                                           : opencv_test::epf_reference::defaultMode(src, p);
    if (std::getenv("RVFUZZ_VERBOSE"))
        std::fprintf(stderr, "epf case: reference %.3f s\n",
                     (double)(cv::getTickCount() - start) / cv::getTickFrequency());
    return cv::norm(ours, ref, cv::NORM_INF);
}

/** The filter agrees with the reference within the tests' tolerance. A case on a decision edge of the
filter (its float arithmetic and the reference's double arithmetic put a hard threshold, e.g. an impulse
test, a hair apart) passes if the two agree with the threshold moved by 1e-6 either way; the fuzz README
says how often that happened. */
void compareWithReference(const cv::Mat& src, const EdgePreservingParams& p) {
    const double tolerance = src.depth() == CV_32F || src.depth() == CV_64F ? 1e-4 : 1.0;
    const double diff = differenceFromReference(src, p, 1.0);
    if (diff <= tolerance) return;
    const double below = differenceFromReference(src, p, 1 - 1e-6), above = differenceFromReference(src, p, 1 + 1e-6);
    if (std::getenv("RVFUZZ_VERBOSE"))
        std::fprintf(stderr, "epf case off the reference by %g; with tau x (1 -+ 1e-6): %g, %g\n", diff, below, above);
    if (below <= tolerance || above <= tolerance) return;
    rvfuzz::fail("epf differs from the reference implementation",
                 cv::format("type %s dims %d mode %d d %d tau %g kernel %d sigma %g border %d shape %d impulse %g "
                            "trust %d norm %d specks %d: |ours - reference| = %g (%g, %g with tau x (1 -+ 1e-6))",
                            cv::typeToString(src.type()).c_str(), src.dims, p.mode, p.windowSize[0], p.threshold,
                            p.smoothingKernel, p.smoothingSigma, p.borderType, p.windowShape, p.impulseFactor,
                            p.trustExponent, p.distanceNorm, (int)p.keepSpecks, diff, below, above));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    rvfuzz::ByteReader in(data, size);
    const bool raw = in.byte() >= 224;  // one case in eight: parameters as they come
    const int depth = kDepths[in.range(0, 4)];
    const int cn = in.range(0, 7) == 7 ? in.range(5, CV_CN_MAX) : in.range(1, 4);
    std::vector<int> shape = decodeShape(in, std::max(2, 1024 / cn));  // at most 1024 values
    if (raw) {
        const EdgePreservingParams p = decodeRawParams(in);
        const cv::Mat src = decodeData(in, shape, CV_MAKETYPE(depth, cn));
        if (std::getenv("RVFUZZ_VERBOSE"))
            std::fprintf(stderr,
                         "epf raw case: type %s dims %d total %d mode %d windows %d (first %d) tau %g kernel %d "
                         "sigma %g border %d shape %d impulse %g trust %d norm %d\n",
                         cv::typeToString(src.type()).c_str(), src.dims, (int)src.total(), p.mode,
                         (int)p.windowSize.size(), p.windowSize.empty() ? 0 : p.windowSize[0], p.threshold,
                         p.smoothingKernel, p.smoothingSigma, p.borderType, p.windowShape, p.impulseFactor,
                         p.trustExponent, p.distanceNorm);
        return rvfuzz::expectOnlyCvErrors([&] {
            cv::Mat dst;
            cv::epf::edgePreservingFilter(src, dst, p);
        });
    }
    EdgePreservingParams p = decodeValidParams(in, depth, cn);
    boundReferenceWork(shape, cn, p);
    if (std::getenv("RVFUZZ_VERBOSE"))
        std::fprintf(stderr, "epf case: depth %d cn %d dims %d mode %d d %d kernel %d shape %d work %d\n", depth, cn,
                     (int)shape.size(), p.mode, p.windowSize[0], p.smoothingKernel, p.windowShape,
                     (int)referenceWork(shape, cn, p));
    try {
        compareWithReference(decodeData(in, shape, CV_MAKETYPE(depth, cn)), p);
    } catch (const cv::Exception& e) {
        rvfuzz::fail("epf refused valid parameters", e.what());
    }
    return 0;
}
