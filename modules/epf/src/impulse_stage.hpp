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

/** out = in with outliers replaced; in = out plus `radius` per axis. tau <= 0 disables the stage
    (every difference is then an edge). */
template <typename WT>
void removeImpulses(const Block<WT>& in, Block<WT>& out, const std::vector<int>& radius, double tau) {
    const std::vector<ptrdiff_t> offs = neighbourOffsets(in, radius);
    const size_t run = (size_t)out.ext.back() * (size_t)out.cn;
    const WT t = (WT)tau;
    const bool enabled = tau > 0 && !offs.empty();
    enum { CHUNK = 512 };
    forEachRow(out.ext, out.cn, in.ext, in.cn, radius, [&](size_t o, size_t i) {
        WT* dst = out.data + o;
        const WT* src = in.data + i;
        if (!enabled) {
            std::copy(src, src + run, dst);
            return;
        }
        WT hi1[CHUNK], hi2[CHUNK], lo1[CHUNK], lo2[CHUNK];
        WT nb[64];
        std::vector<WT> nbBig;
        WT* scratch = offs.size() <= 64 ? nb : (nbBig.resize(offs.size()), nbBig.data());
        for (size_t j0 = 0; j0 < run; j0 += CHUNK) {
            const size_t len = std::min<size_t>(CHUNK, run - j0);
            const WT* s = src + j0;
            for (size_t j = 0; j < len; ++j) hi1[j] = hi2[j] = -std::numeric_limits<WT>::max();
            for (size_t j = 0; j < len; ++j) lo1[j] = lo2[j] = std::numeric_limits<WT>::max();
            for (ptrdiff_t off : offs) {
                const WT* v = s + off;
                for (size_t j = 0; j < len; ++j) {
                    const WT x = v[j];
                    const WT h = hi1[j] < x ? hi1[j] : x;   // min(hi1, x)
                    hi2[j] = hi2[j] < h ? h : hi2[j];
                    hi1[j] = hi1[j] < x ? x : hi1[j];
                    const WT l = lo1[j] > x ? lo1[j] : x;   // max(lo1, x)
                    lo2[j] = lo2[j] > l ? l : lo2[j];
                    lo1[j] = lo1[j] > x ? x : lo1[j];
                }
            }
            int anyOutlier = 0;
            for (size_t j = 0; j < len; ++j) {
                const WT x = s[j];
                dst[j0 + j] = x;
                anyOutlier |= (int)(x - hi2[j] > t) | (int)(lo2[j] - x > t);
            }
            if (!anyOutlier) continue;
            for (size_t j = 0; j < len; ++j) {
                const WT x = s[j];
                if (!(x - hi2[j] > t) && !(lo2[j] - x > t)) continue;
                for (size_t k = 0; k < offs.size(); ++k) scratch[k] = s[j + offs[k]];
                dst[j0 + j] = medianOf(scratch, (int)offs.size());
            }
        }
    });
}

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
