// Default mode: how densely impulses cover the data, and how many close neighbours the impulse stage
// therefore asks for (filter_plan.hpp, adaptToImpulseDensity). Two close neighbours keep one-element lines
// and their ends; but where impulses are common, clusters of two or three impulses of one kind and
// impulses next to texture pass that test, and three close neighbours in both passes remove them (on the
// tuning photos: +2 to +5 dB on every impulse model, +10 dB at 20 % salt-and-pepper; README). Data with
// few or no impulses (Gaussian noise, the thesis protocol, noise-free line drawings) keep two.
#include "filter_plan.hpp"

#include <atomic>

namespace cv {
namespace epf {
namespace detail {

namespace {

const int kMaxSamples = 1 << 12;  // positions sampled: the share to about 0.2 % (absolute) at 2 %
// Impulses are "common" above this share of the values. Chosen on the tuning photos between the thesis
// protocol (impulses on 1.3 % of the values; measured share 1.1-1.7 % at its tau) and the sparsest
// impulse model (whole-pixel impulses on 4 % of the pixels: 2.4-4.3 %).
const double kDenseShare = 0.02;
const int kAhead = 8;  // samples fetched ahead (outlierShare)

inline void prefetch(const uchar* p) {
#if defined(__GNUC__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

/** Byte offsets of the impulse neighbourhood of an element and the interior the samples are taken from. */
struct Neighbourhood {
    std::vector<ptrdiff_t> offsets;
    std::vector<int> lo, extent;  // per effective axis: first sampled index and count
    size_t positions = 1;

    Neighbourhood(const Mat& m, const FilterPlan& p) {
        const int n = p.dims();
        for (int a = 0; a < n; ++a) {
            const int r = p.impulseRadius[a];
            lo.push_back(r);
            extent.push_back(std::max(0, p.size[a] - 2 * r));
            positions *= (size_t)extent.back();
        }
        std::vector<int> o(n);
        for (int a = 0; a < n; ++a) o[a] = -p.impulseRadius[a];
        for (;;) {
            ptrdiff_t off = 0;
            bool centre = true;
            for (int a = 0; a < n; ++a) {
                off += (ptrdiff_t)o[a] * (ptrdiff_t)m.step[p.matAxis[a]];
                centre = centre && o[a] == 0;
            }
            if (!centre) offsets.push_back(off);
            int a = n - 1;
            while (a >= 0 && ++o[a] > p.impulseRadius[a]) o[a] = -p.impulseRadius[a], --a;
            if (a < 0) break;
        }
    }
    /** The element at sample position i (row-major over the interior). */
    const uchar* element(const Mat& m, const FilterPlan& p, size_t i) const {
        const uchar* e = m.data;
        for (int a = p.dims() - 1; a >= 0; --a) {
            e += (size_t)(lo[a] + (int)(i % (size_t)extent[a])) * m.step[p.matAxis[a]];
            i /= (size_t)extent[a];
        }
        return e;
    }
};

/** Share of the sampled values (all channels) that the first pass takes for impulses: fewer than two
    neighbours within t = impulseThreshold of them on one side (outlierSide without the line-end
    exception). */
template <typename T>
double outlierShare(const Mat& m, const FilterPlan& p, const Neighbourhood& nb) {
    const int cn = p.cn;
    const double t = p.impulseThreshold;
    const size_t count = std::min(nb.positions, (size_t)kMaxSamples);
    const double phi = 0.6180339887498949;  // golden-ratio sequence, as in the noise estimate
    auto sample = [&](size_t i) {
        // a - floor(a) is fmod(a, 1) exactly for a >= 0 (both are exact), without the library call
        const double a = 0.5 + i * phi;
        const size_t idx = count == nb.positions ? i : (size_t)((a - std::floor(a)) * (double)nb.positions);
        return nb.element(m, p, std::min(idx, nb.positions - 1));
    };
    // The samples jump across the data, so nearly every one waits for memory: the neighbourhoods of the
    // samples kAhead places on are fetched while this one is counted (the count does not change).
    const uchar* next[kAhead];
    for (size_t i = 0; i < (size_t)kAhead && i < count; ++i) next[i] = sample(i);
    size_t outliers = 0;
    for (size_t i = 0; i < count; ++i) {
        const uchar* e = next[i % kAhead];
        if (i + kAhead < count) {
            const uchar* ahead = next[i % kAhead] = sample(i + kAhead);
            for (ptrdiff_t off : nb.offsets) prefetch(ahead + off);
        }
        for (int c = 0; c < cn; ++c) {
            const double x = (double)reinterpret_cast<const T*>(e)[c];
            int above = 0, below = 0;
            for (ptrdiff_t off : nb.offsets) {
                const double v = (double)reinterpret_cast<const T*>(e + off)[c];
                above += v >= x - t;
                below += v <= x + t;
            }
            outliers += above < 2 || below < 2;
        }
    }
    return (double)outliers / (double)(count * (size_t)cn);
}

std::atomic<unsigned long long> scalarTests{0};

}  // namespace

unsigned long long scalarImpulseTests() { return scalarTests.load(); }

void countScalarImpulseTests(size_t n) { scalarTests += n; }

double impulseShare(const Mat& src, const FilterPlan& plan) {
    const Neighbourhood nb(src, plan);
    if (plan.impulseThreshold <= 0 || nb.offsets.size() < 4 || nb.positions == 0) return 0.0;
    switch (plan.depth) {
        case CV_8U:
            return outlierShare<uchar>(src, plan, nb);
        case CV_16U:
            return outlierShare<ushort>(src, plan, nb);
        case CV_16S:
            return outlierShare<short>(src, plan, nb);
        case CV_32F:
            return outlierShare<float>(src, plan, nb);
        default:
            return outlierShare<double>(src, plan, nb);
    }
}

void adaptToImpulseDensity(FilterPlan& plan, const Mat& src) {
    // 1-D signals keep their rule (two, then three close neighbours): a first pass needing three takes the
    // steep flanks of a sawtooth for impulses (Table 2.2 cells, README)
    if (plan.mode != EPF_MODE_DEFAULT || plan.dims() < 2) return;
    if (impulseShare(src, plan) <= kDenseShare) return;
    plan.firstPassNeeds = 3;
    plan.secondPassNeeds = 3;
}

}  // namespace detail
}  // namespace epf
}  // namespace cv
