// EPF_MODE_THESIS: thesis Eq. 2.4-2.10, computed in gather form. For every window centre c:
//   psi_m(c) = window mean of the pre-smoothed data (2.5), delta_m(c) = mean of |psi_q - psi_m(c)| over
//   the window (2.6, 2.7). For every element q and every window c = q - o covering it (o = position of q
//   inside the window, border positions excluded): if delta_m(c) <= tau and delta = |psi_q - psi_m(c)| > tau
//   (noise, 2.8) then Theta_q += (tau - delta)^2 psi_m(c) and Omega_q += (tau - delta)^2 (2.9, 2.10).
//   Theta starts at the input, Omega at one; the result is Theta / Omega.
// Summing over windows per element (gather) instead of scattering from each window gives the same sums
// and lets slabs and threads write disjoint outputs.
#include "filter_stages.hpp"
#include "window_filter.hpp"

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

namespace {

template <typename WT>
inline WT distance(const WT* a, const WT* b, int cn, int norm) {
    WT d = 0;
    if (norm == NORM_L2) {
        for (int c = 0; c < cn; ++c) d += (a[c] - b[c]) * (a[c] - b[c]);
        return std::sqrt(d);
    }
    if (norm == NORM_L1) {
        for (int c = 0; c < cn; ++c) d += std::abs(a[c] - b[c]);
        return d;
    }
    for (int c = 0; c < cn; ++c) d = std::max(d, (WT)std::abs(a[c] - b[c]));
    return d;
}

/** delta_m for every window centre of `mean` (Eq. 2.7, weighted by the window shape). */
template <typename WT>
void meanDistances(const Block<WT>& psi, const Block<WT>& mean, const FilterPlan& plan, Block<WT>& dm) {
    const int cn = plan.cn, len = mean.ext.back();
    const std::vector<Tap<WT>> taps = maskTaps(psi, plan);
    const WT inv = (WT)(1.0 / windowWeightSum(plan));
    forEachRow(mean.ext, cn, psi.ext, cn, plan.windowRadius, [&](size_t o, size_t i) {
        const WT* m = mean.data + o;
        const WT* centre = psi.data + i;
        WT* d = dm.data + o / cn;
        for (int j = 0; j < len; ++j, m += cn, centre += cn) {
            WT s = 0;
            for (const Tap<WT>& t : taps) s += t.weight * distance(centre + t.offset, m, cn, plan.distanceNorm);
            d[j] = s * inv;
        }
    });
}

template <typename T, typename WT>
void thesisSlab(const Mat& src, Mat& dst, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab,
                WorkBuffers<WT>& wb) {
    const int cn = plan.cn;
    const std::vector<int>& wr = plan.windowRadius;
    const std::vector<int> rawMargin = margins(plan.smoothRadius, 1, wr, 2);
    Block<WT> raw = makeBlock(wb.raw, slabShape(plan, slab, rawMargin), cn);
    loadSlab<T>(src, plan, bm, slab, raw);

    const Block<WT> smoothed = presmooth(raw, plan, wb.p, wb.q);  // margin 2 wr
    Block<WT> psi = makeBlock(wb.x, smoothed.ext, cn);
    std::copy(smoothed.data, smoothed.data + smoothed.values(), psi.data);
    Block<WT> mean = windowSums(psi, plan, wb.p, wb.q);  // margin wr
    const WT inv = (WT)(1.0 / windowWeightSum(plan));
    for (size_t k = 0; k < mean.values(); ++k) mean.data[k] *= inv;
    Block<WT> dm = makeBlock(wb.f, mean.ext, 1);
    meanDistances(psi, mean, plan, dm);

    // Window c = q - o for tap o: offsets of c relative to q in the mean and delta_m blocks.
    struct Covering {
        ptrdiff_t mean, dm;
        WT weight;
    };
    std::vector<Covering> covering;
    for (const MaskTap& t : plan.mask)
        if (!t.onBorder) covering.push_back({-mean.offset(t.offset), -dm.offset(t.offset), (WT)t.weight});

    const std::vector<int> outExt = slabShape(plan, slab, std::vector<int>(plan.dims(), 0));
    const std::vector<size_t> psiRows = rowOffsets(outExt, psi.ext, cn, margins(wr, 2, wr, 0));
    const std::vector<size_t> meanRows = rowOffsets(outExt, mean.ext, cn, wr);
    const std::vector<size_t> dmRows = rowOffsets(outExt, dm.ext, 1, wr);
    const std::vector<size_t> rawRows = rowOffsets(outExt, raw.ext, cn, rawMargin);
    const int len = outExt.back();
    const WT tau = (WT)plan.threshold;
    const ptrdiff_t step = dstElementStep<T>(dst, plan);
    std::vector<WT> theta(cn);
    for (size_t r = 0; r < psiRows.size(); ++r) {
        T* out = dstRow<T>(dst, plan, slab, r);
        for (int j = 0; j < len; ++j) {
            const WT* psiQ = psi.data + psiRows[r] + (size_t)j * cn;
            const WT* meanQ = mean.data + meanRows[r] + (size_t)j * cn;
            const WT* dmQ = dm.data + dmRows[r] + j;
            const WT* phi = raw.data + rawRows[r] + (size_t)j * cn;
            for (int c = 0; c < cn; ++c) theta[c] = phi[c];
            WT omega = 1;
            for (const Covering& w : covering) {
                if (dmQ[w.dm] > tau) continue;  // colour edge in window c: nothing smoothed
                const WT* m = meanQ + w.mean;
                const WT delta = distance(psiQ, m, cn, plan.distanceNorm);
                if (!(delta > tau)) continue;  // neither: left alone
                const WT weight = w.weight * (tau - delta) * (tau - delta);
                for (int c = 0; c < cn; ++c) theta[c] += weight * m[c];
                omega += weight;
            }
            for (int c = 0; c < cn; ++c) out[j * step + c] = saturate_cast<T>(theta[c] / omega);
        }
    }
}

template <typename T, typename WT>
void runThesis(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool) {
    const BorderMaps bm(plan, margins(plan.smoothRadius, 1, plan.windowRadius, 2));
    runSlabs(plan, pool,
             [&](const Slab& slab, Workspace& ws) { thesisSlab<T, WT>(src, dst, plan, bm, slab, ws.get<WT>()); });
}

}  // namespace

void filterThesis(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool) {
    dispatchDepth(plan.depth, [&](auto types) {
        typedef decltype(types) D;
        runThesis<typename D::T, typename D::WT>(src, dst, plan, pool);
    });
}

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv
