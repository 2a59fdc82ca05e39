// EPF_MODE_DEFAULT: our improved filter (README, "How the default mode works").
//   1. impulse removal by neighbourhood rank statistics (impulse_stage.hpp)          -> x
//   2. Gaussian pre-smoothing, thesis 2.2.2 step b                                     -> psi
//   3. per window c: mean m_c and total variance s_c of psi over the subwindow;
//      a_c = s_c / (s_c + tau^2) says how much of the window is structure rather than noise,
//      w_c = 1 - a_c = tau^2 / (s_c + tau^2) trusts flat windows most
//   4. every element q gathers the windows c that cover it:
//      out_q = sum_c w_c (a_c x_q + (1 - a_c) m_c) / sum_c w_c
// Step 3 is the thesis' edge/noise decision (delta_m against tau) made continuous; step 4 is its
// weighted average Theta / Omega over all windows covering an element.
#include "filter_stages.hpp"
#include "impulse_stage.hpp"
#include "window_filter.hpp"

namespace cv {
namespace epf {
namespace detail {

namespace {

// The per-element steps below take the channel count as a template parameter CN for the common counts
// (1, 3, 4: unrolled channel loops) and CN = 0 for any other count (read at run time).

/** Appends |psi|^2 to every element: the window sums of this block give mean and variance at once. */
template <int CN, typename WT>
Block<WT> withSquaredNorm(const Block<WT>& psi, Buffer<WT>& buf) {
    Block<WT> g = makeBlock(buf, psi.ext, psi.cn + 1);
    const int cn = CN > 0 ? CN : psi.cn;
    const size_t n = psi.elements();
    for (size_t e = 0; e < n; ++e) {
        const WT* p = psi.data + e * cn;
        WT* q = g.data + e * (cn + 1);
        WT sq = 0;
        for (int c = 0; c < cn; ++c) q[c] = p[c], sq += p[c] * p[c];
        q[cn] = sq;
    }
    return g;
}

/** Values per element of the per-window terms: [w, w a, w (1 - a) m] padded with zeros to whole vectors,
    so their window sums along the innermost axis can run as vector running sums (boxRunning). */
template <typename WT>
int termChannels(int cn) {
    const int lanes = (int)SimdOf<WT>::V::nlanes;
    return (cn + 2 + lanes - 1) / lanes * lanes;
}

/** From window sums [sum psi, sum |psi|^2] to the per-window terms [w, w a, w (1 - a) m, 0...]. */
template <int CN, typename WT>
Block<WT> windowTerms(const Block<WT>& sums, double weightSum, double tau, Buffer<WT>& buf) {
    const int cn = CN > 0 ? CN : sums.cn - 1;
    const int cnF = termChannels<WT>(cn);
    Block<WT> f = makeBlock(buf, sums.ext, cnF);
    const WT inv = (WT)(1.0 / weightSum), tau2 = (WT)(tau * tau);
    const size_t n = sums.elements();
    for (size_t e = 0; e < n; ++e) {
        const WT* s = sums.data + e * (cn + 1);
        WT* o = f.data + e * cnF;
        for (int c = cn + 2; c < cnF; ++c) o[c] = 0;
        WT mm = 0;
        for (int c = 0; c < cn; ++c) {
            const WT m = s[c] * inv;
            o[2 + c] = m;
            mm += m * m;
        }
        const WT var = std::max<WT>(0, s[cn] * inv - mm);
        const WT den = var + tau2;
        const WT a = den > 0 ? var / den : WT(1);
        const WT w = 1 - a, wm = w * (1 - a);
        o[0] = w;
        o[1] = w * a;
        for (int c = 0; c < cn; ++c) o[2 + c] *= wm;
    }
    return f;
}

/** out_q = (A x_q + B_q) / W from the gathered terms [W, A, B], written straight into dst;
    x_q itself where no window trusts its mean (W = 0, e.g. tau = 0). */
template <int CN, typename T, typename WT>
void combineInto(const Block<WT>& gathered, const Block<WT>& x, const std::vector<int>& xMargin, Mat& dst,
                 const FilterPlan& plan, const Slab& slab) {
    const int cn = CN > 0 ? CN : plan.cn, len = gathered.ext.back();
    const ptrdiff_t step = dstElementStep<T>(dst, plan);
    size_t r = 0;
    const int cnF = gathered.cn;
    forEachRow(gathered.ext, cnF, x.ext, cn, xMargin, [&](size_t o, size_t i) {
        const WT* g = gathered.data + o;
        const WT* xv = x.data + i;
        T* d = dstRow<T>(dst, plan, slab, r++);
        for (int j = 0; j < len; ++j, g += cnF, xv += cn, d += step) {
            const WT W = g[0];
            if (W > 0) {
                const WT inv = 1 / W, A = g[1] * inv;
                for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(A * xv[c] + g[2 + c] * inv);
            } else
                for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(xv[c]);
        }
    });
}

template <int CN, typename T, typename WT>
void defaultSlab(const Mat& src, Mat& dst, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab,
                 WorkBuffers<WT>& wb) {
    const std::vector<int>& wr = plan.windowRadius;
    const std::vector<int> xMargin = margins(plan.smoothRadius, 1, wr, 2);
    Block<WT> raw = makeBlock(wb.raw, slabShape(plan, slab, margins(xMargin, 1, plan.impulseRadius, 1)), plan.cn);
    loadSlab<T>(src, plan, bm, slab, raw);
    Block<WT> x = makeBlock(wb.x, slabShape(plan, slab, xMargin), plan.cn);
    removeImpulses(raw, x, plan.impulseRadius, plan.threshold);

    const Block<WT> psi = presmooth(x, plan, wb.p, wb.q);                  // margin 2 wr
    const Block<WT> g = withSquaredNorm<CN>(psi, wb.raw);                       // raw is free now
    const Block<WT> sums = windowSums(g, plan, wb.p, wb.q);                 // margin wr
    const Block<WT> terms = windowTerms<CN>(sums, windowWeightSum(plan), plan.threshold, wb.raw);
    const Block<WT> gathered = windowSums(terms, plan, wb.p, wb.q);         // margin 0
    combineInto<CN, T>(gathered, x, xMargin, dst, plan, slab);
}

template <typename T, typename WT>
void runDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool) {
    const BorderMaps bm(plan, margins(plan.smoothRadius, 1, plan.windowRadius, 2, plan.impulseRadius, 1));
    runSlabs(plan, pool, [&](const Slab& slab, Workspace& ws) {
        WorkBuffers<WT>& wb = ws.get<WT>();
        switch (plan.cn) {
        case 1: defaultSlab<1, T, WT>(src, dst, plan, bm, slab, wb); break;
        case 3: defaultSlab<3, T, WT>(src, dst, plan, bm, slab, wb); break;
        case 4: defaultSlab<4, T, WT>(src, dst, plan, bm, slab, wb); break;
        default: defaultSlab<0, T, WT>(src, dst, plan, bm, slab, wb); break;
        }
    });
}

}  // namespace

void filterDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool) {
    switch (plan.depth) {
    case CV_8U: runDefault<uchar, float>(src, dst, plan, pool); break;
    case CV_16U: runDefault<ushort, double>(src, dst, plan, pool); break;
    case CV_16S: runDefault<short, double>(src, dst, plan, pool); break;
    case CV_32F: runDefault<float, double>(src, dst, plan, pool); break;
    case CV_64F: runDefault<double, double>(src, dst, plan, pool); break;
    default: CV_Error(Error::StsUnsupportedFormat, "src depth");
    }
}

}  // namespace detail
}  // namespace epf
}  // namespace cv
