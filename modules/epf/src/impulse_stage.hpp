// Default mode, stage 1: impulse (salt-and-pepper) removal by rank statistics of the immediate
// neighbourhood. A value is an outlier when it lies more than tau above the second-largest (or below
// the second-smallest) value of the same channel among its neighbours: a lone spike has no
// neighbour near it, whereas an edge or a one-element-wide line always has at least two. Outliers
// are replaced by the median of the neighbours; everything else is copied unchanged.
#ifndef OPENCV_EPF_IMPULSE_STAGE_HPP
#define OPENCV_EPF_IMPULSE_STAGE_HPP

#include "block.hpp"

namespace cv {
namespace epf {
namespace detail {

/** Flat offsets of all neighbours of an element in `in` within `radius` (the element itself excluded). */
template <typename WT>
std::vector<ptrdiff_t> neighbourOffsets(const Block<WT>& in, const std::vector<int>& radius) {
    const int n = in.dims();
    std::vector<ptrdiff_t> offs;
    std::vector<int> o(n);
    for (int a = 0; a < n; ++a) o[a] = -radius[a];
    for (;;) {
        bool centre = true;
        for (int a = 0; a < n; ++a) centre = centre && o[a] == 0;
        if (!centre) offs.push_back(in.offset(o));
        int a = n - 1;
        while (a >= 0 && ++o[a] > radius[a]) o[a] = -radius[a], --a;
        if (a < 0) break;
    }
    return offs;
}

template <typename WT>
WT medianOf(WT* v, int n) {
    std::nth_element(v, v + n / 2, v + n);
    const WT hi = v[n / 2];
    if (n % 2) return hi;
    const WT lo = *std::max_element(v, v + n / 2);
    return (WT)((lo + hi) / 2);
}

/** Second largest (hi2) and second smallest (lo2) neighbour of `lanes` consecutive values at s. */
template <typename WT>
inline void secondExtremes(const WT* s, const std::vector<ptrdiff_t>& offs, typename SimdOf<WT>::V& hi2,
                           typename SimdOf<WT>::V& lo2) {
    typedef SimdOf<WT> S;
    typename S::V hi1 = S::all(-std::numeric_limits<WT>::max()), lo1 = S::all(std::numeric_limits<WT>::max());
    hi2 = hi1, lo2 = lo1;
    for (ptrdiff_t off : offs) {
        const typename S::V x = v_load(s + off);
        hi2 = v_max(hi2, v_min(hi1, x));
        hi1 = v_max(hi1, x);
        lo2 = v_min(lo2, v_max(lo1, x));
        lo1 = v_min(lo1, x);
    }
}

/** The same for one value (row tails). */
template <typename WT>
inline void secondExtremes(const WT* s, const std::vector<ptrdiff_t>& offs, WT& hi2, WT& lo2) {
    WT hi1 = -std::numeric_limits<WT>::max(), lo1 = std::numeric_limits<WT>::max();
    hi2 = hi1, lo2 = lo1;
    for (ptrdiff_t off : offs) {
        const WT x = s[off];
        hi2 = std::max(hi2, std::min(hi1, x));
        hi1 = std::max(hi1, x);
        lo2 = std::min(lo2, std::max(lo1, x));
        lo1 = std::min(lo1, x);
    }
}

/** out = in with outliers replaced; in = out plus `radius` per axis. tau <= 0 disables the stage
    (every difference is then an edge). */
template <typename WT>
void removeImpulses(const Block<WT>& in, Block<WT>& out, const std::vector<int>& radius, double tau) {
    typedef SimdOf<WT> S;
    const int lanes = (int)S::V::nlanes;
    const std::vector<ptrdiff_t> offs = neighbourOffsets(in, radius);
    const size_t run = (size_t)out.ext.back() * (size_t)out.cn;
    const WT t = (WT)tau;
    const typename S::V vt = S::all(t);
    const bool enabled = tau > 0 && !offs.empty();
    std::vector<WT> scratch(offs.size());
    auto replace = [&](const WT* s, WT* d) {  // rare: the median of the neighbours
        for (size_t k = 0; k < offs.size(); ++k) scratch[k] = s[offs[k]];
        *d = medianOf(scratch.data(), (int)offs.size());
    };
    forEachRow(out.ext, out.cn, in.ext, in.cn, radius, [&](size_t o, size_t i) {
        WT* dst = out.data + o;
        const WT* src = in.data + i;
        std::copy(src, src + run, dst);
        if (!enabled) return;
        size_t j = 0;
        for (; j + lanes <= run; j += lanes) {
            typename S::V hi2, lo2;
            secondExtremes(src + j, offs, hi2, lo2);
            const typename S::V x = v_load(src + j);
            if (!v_check_any((x - hi2 > vt) | (lo2 - x > vt))) continue;
            for (int l = 0; l < lanes; ++l) {
                WT h, lo;
                secondExtremes(src + j + l, offs, h, lo);
                if (src[j + l] - h > t || lo - src[j + l] > t) replace(src + j + l, dst + j + l);
            }
        }
        for (; j < run; ++j) {
            WT h, lo;
            secondExtremes(src + j, offs, h, lo);
            if (src[j] - h > t || lo - src[j] > t) replace(src + j, dst + j);
        }
    });
}

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
