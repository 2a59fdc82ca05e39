// Window sums shared by both modes: sum over the subwindow (rect, Gaussian-weighted or disc) centred
// at every element, as separable passes where the shape allows and as one masked pass (disc) otherwise.
#ifndef OPENCV_EPF_WINDOW_FILTER_HPP
#define OPENCV_EPF_WINDOW_FILTER_HPP

#include "slab_driver.hpp"

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

/** Taps of the whole window mask in block `in` (flat offsets), optionally without the border taps. */
template <typename WT>
std::vector<Tap<WT>> maskTaps(const Block<WT>& in, const FilterPlan& plan, bool skipBorder = false) {
    std::vector<Tap<WT>> taps;
    for (const MaskTap& m : plan.mask)
        if (!(skipBorder && m.onBorder)) taps.push_back({in.offset(m.offset), (WT)m.weight});
    return taps;
}

/** Sum of the window weights (the normaliser of a window mean). */
inline double windowWeightSum(const FilterPlan& plan) {
    double s = 0;
    for (const MaskTap& m : plan.mask) s += m.weight;
    return s;
}

/** out = window sums of in (margin plan.windowRadius); `in` must not live in a or b. */
template <typename WT>
Block<WT> windowSums(const Block<WT>& in, const FilterPlan& plan, Buffer<WT>& a, Buffer<WT>& b) {
    if (plan.separable) return separableFilter(in, plan.windowTaps, a, b);
    Block<WT> out = makeBlock(a, shrink(in.ext, plan.windowRadius), in.cn);
    applyTaps(in, out, plan.windowRadius, maskTaps(in, plan));
    return out;
}

/** Pre-smoothed copy (thesis 2.2.2 step b), margin plan.smoothRadius; lives in a or b. */
template <typename WT>
Block<WT> presmooth(const Block<WT>& in, const FilterPlan& plan, Buffer<WT>& a, Buffer<WT>& b) {
    return separableFilter(in, std::vector<std::vector<double>>(plan.dims(), plan.smoothTaps), a, b);
}

/** Copies a block (work type, the slab's output region) into dst with saturation. */
template <typename T, typename WT>
void storeSlab(const Block<WT>& res, Mat& dst, const FilterPlan& plan, const Slab& slab) {
    const int cn = res.cn, len = res.ext.back();
    const size_t run = (size_t)len * cn, rows = res.elements() / (size_t)len;
    const ptrdiff_t step = dstElementStep<T>(dst, plan);
    for (size_t r = 0; r < rows; ++r) {
        T* row = dstRow<T>(dst, plan, slab, r);
        const WT* s = res.data + r * run;
        for (int j = 0; j < len; ++j)
            for (int c = 0; c < cn; ++c) row[j * step + c] = saturate_cast<T>(s[(size_t)j * cn + c]);
    }
}

/** Margin list: v per axis. */
inline std::vector<int> margins(const std::vector<int>& a, int ka, const std::vector<int>& b, int kb,
                                const std::vector<int>& c = {}, int kc = 0) {
    std::vector<int> m(a.size());
    for (size_t i = 0; i < a.size(); ++i) m[i] = ka * a[i] + kb * b[i] + (c.empty() ? 0 : kc * c[i]);
    return m;
}

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
