// EPF_MODE_DEFAULT: our improved filter (README, "How the default mode works").
//   1. impulse removal by neighbourhood rank statistics (impulse_stage.hpp),
//      threshold impulseFactor * tau                                                  -> x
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

/** withSquaredNorm for three float channels, four elements at a time, same operation order as the
    scalar loop. Returns how many elements were done. */
inline size_t squaredNormRgb(const float* psi, float* g, size_t n) {
    const v_float32x4 zero = v_setzero_f32();
    size_t e = 0;
    for (; e + 4 <= n; e += 4) {
        v_float32x4 a, b, c;
        v_load_deinterleave(psi + e * 3, a, b, c);
        v_store_interleave(g + e * 4, a, b, c, ((zero + a * a) + b * b) + c * c);
    }
    return e;
}
inline size_t squaredNormRgb(const double*, double*, size_t) { return 0; }

/** Appends |psi|^2 to every element: the window sums of this block give mean and variance at once. */
template <int CN, typename WT>
Block<WT> withSquaredNorm(const Block<WT>& psi, Buffer<WT>& buf) {
    Block<WT> g = makeBlock(buf, psi.ext, psi.cn + 1);
    const int cn = CN > 0 ? CN : psi.cn;
    const size_t n = psi.elements();
    size_t e = CN == 3 ? squaredNormRgb(psi.data, g.data, n) : 0;
    for (; e < n; ++e) {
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

/** windowTerms for three channels and 4-lane vectors, four windows at a time (the colour-image case);
    the same operations in the same order as the scalar loop. Returns how many elements were done. */
inline size_t windowTermsRgb(const float* sums, float* out, size_t n, float inv, float tau2) {
    const v_float32x4 vinv = v_setall_f32(inv), vtau2 = v_setall_f32(tau2), zero = v_setzero_f32(),
                      one = v_setall_f32(1.f);
    size_t e = 0;
    for (; e + 4 <= n; e += 4) {
        v_float32x4 s0, s1, s2, sq;
        v_load_deinterleave(sums + e * 4, s0, s1, s2, sq);
        const v_float32x4 m0 = s0 * vinv, m1 = s1 * vinv, m2 = s2 * vinv;
        const v_float32x4 mm = ((zero + m0 * m0) + m1 * m1) + m2 * m2;
        const v_float32x4 var = v_max(zero, sq * vinv - mm);
        const v_float32x4 den = var + vtau2;
        const v_float32x4 a = v_select(den > zero, var / den, one);
        const v_float32x4 w = one - a, wm = w * (one - a);
        v_float32x4 t0, t1, t2, t3, u0, u1, u2, u3;
        v_transpose4x4(w, w * a, m0 * wm, m1 * wm, t0, t1, t2, t3);
        v_transpose4x4(m2 * wm, zero, zero, zero, u0, u1, u2, u3);
        float* o = out + e * 8;
        v_store(o, t0), v_store(o + 4, u0), v_store(o + 8, t1), v_store(o + 12, u1);
        v_store(o + 16, t2), v_store(o + 20, u2), v_store(o + 24, t3), v_store(o + 28, u3);
    }
    return e;
}
inline size_t windowTermsRgb(const double*, double*, size_t, double, double) { return 0; }

/** From window sums [sum psi, sum |psi|^2] to the per-window terms [w, w a, w (1 - a) m, 0...]. */
template <int CN, typename WT>
Block<WT> windowTerms(const Block<WT>& sums, double weightSum, double tau, Buffer<WT>& buf) {
    const int cn = CN > 0 ? CN : sums.cn - 1;
    const int cnF = termChannels<WT>(cn);
    Block<WT> f = makeBlock(buf, sums.ext, cnF);
    const WT inv = (WT)(1.0 / weightSum), tau2 = (WT)(tau * tau);
    const size_t n = sums.elements();
    size_t e = 0;
    if (CN == 3 && cnF == 8) e = windowTermsRgb(sums.data, f.data, n, inv, tau2);
    for (; e < n; ++e) {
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

/** out_q = (A x_q + B_q) / W from the gathered terms g = [W, A, B], x_q itself where no window trusts
    its mean (W = 0, e.g. tau = 0). */
template <int CN, typename T, typename WT>
inline void combinePixel(const WT* g, const WT* x, T* d, int cnRuntime) {
    const int cn = CN > 0 ? CN : cnRuntime;
    const WT W = g[0];
    if (W > 0) {
        const WT inv = 1 / W, A = g[1] * inv;
        for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(A * x[c] + g[2 + c] * inv);
    } else
        for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(x[c]);
}

/** combineRow for colour data in float, four elements at a time: the same operations in the same order
    as combinePixel. Returns how many elements were done. */
template <typename T>
inline int combineRowRgb(const float* g, const float* x, T* d, ptrdiff_t step, int len) {
    const v_float32x4 zero = v_setzero_f32(), one = v_setall_f32(1.f);
    float res[12];
    int j = 0;
    for (; j + 4 <= len; j += 4, g += 32, x += 12) {
        v_float32x4 W, A, B0, B1, B2, u1, u2, u3;
        v_transpose4x4(v_load(g), v_load(g + 8), v_load(g + 16), v_load(g + 24), W, A, B0, B1);
        v_transpose4x4(v_load(g + 4), v_load(g + 12), v_load(g + 20), v_load(g + 28), B2, u1, u2, u3);
        const v_float32x4 trusted = W > zero;
        const v_float32x4 inv = one / v_select(trusted, W, one), a = A * inv;
        v_float32x4 x0, x1, x2;
        v_load_deinterleave(x, x0, x1, x2);
        v_store_interleave(res, v_select(trusted, a * x0 + B0 * inv, x0), v_select(trusted, a * x1 + B1 * inv, x1),
                           v_select(trusted, a * x2 + B2 * inv, x2));
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c) d[(j + k) * step + c] = saturate_cast<T>(res[k * 3 + c]);
    }
    return j;
}
template <typename T>
inline int combineRowRgb(const double*, const double*, T*, ptrdiff_t, int) { return 0; }

/** combinePixel along a row: g holds the gathered terms of `len` elements (cnF values each). */
template <int CN, typename T, typename WT>
inline void combineRow(const WT* g, int cnF, const WT* x, T* d, ptrdiff_t step, int len, int cn) {
    int j = 0;
    if (CN == 3 && cnF == 8) j = combineRowRgb(g, x, d, step, len);
    for (; j < len; ++j) combinePixel<CN>(g + (size_t)j * cnF, x + (size_t)j * cn, d + j * step, cn);
}


/** combinePixel for every element of the slab, written straight into dst. */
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
        for (int j = 0; j < len; ++j, g += cnF, xv += cn, d += step) combinePixel<CN>(g, xv, d, cn);
    });
}

/** Running box sums along a row of terms, nv vectors per element, written to out (len elements). */
template <typename V, typename WT>
inline void runningRow(V* acc, int nv, const WT* p, WT* out, int len, int r, int cnF) {
    const int lanes = (int)V::nlanes;
    for (int j = 0; j < len; ++j, out += cnF) {
        for (int v = 0; v < nv; ++v) v_store(out + v * lanes, acc[v]);
        if (j + 1 < len)
            for (int v = 0; v < nv; ++v)
                acc[v] = (acc[v] + v_load(p + (j + 2 * r + 1) * cnF + v * lanes)) - v_load(p + j * cnF + v * lanes);
    }
}

/** runningRow for two vectors per element, in registers (a runtime vector count made the compiler turn
    the stores into a memcpy call per element). Same operations in the same order. */
template <typename V, typename WT>
inline void runningRow2(V a0, V a1, const WT* p, WT* out, int len, int r, int cnF) {
    const int lanes = (int)V::nlanes;
    const WT* enter = p + (2 * r + 1) * cnF;
    for (int j = 0; j < len; ++j, out += cnF, p += cnF, enter += cnF) {
        v_store(out, a0);
        v_store(out + lanes, a1);
        if (j + 1 < len) {
            a0 = (a0 + v_load(enter)) - v_load(p);
            a1 = (a1 + v_load(enter + lanes)) - v_load(p + lanes);
        }
    }
}

/** The last window pass can be fused with the combination when the window is a box along the innermost
    axis and the terms fill whole vectors. */
template <typename WT>
bool fusedGatherApplies(const FilterPlan& plan, const Block<WT>& terms) {
    const std::vector<double>& k = plan.windowTaps.back();
    return plan.separable && k.size() > 1 && std::all_of(k.begin(), k.end(), [](double w) { return w == 1.0; }) &&
           terms.cn % SimdOf<WT>::V::nlanes == 0 && terms.cn <= 8 * SimdOf<WT>::V::nlanes;
}

/** Box sum of the terms along the innermost axis as a running sum in registers, combined on the fly:
    saves writing and re-reading the gathered block. Same sums in the same order for every row. */
template <int CN, typename T, typename WT>
void gatherLastAxisAndCombine(const Block<WT>& partial, int r, const Block<WT>& x, const std::vector<int>& xMargin,
                              Mat& dst, const FilterPlan& plan, const Slab& slab) {
    typedef typename SimdOf<WT>::V V;
    const int lanes = (int)V::nlanes, cn = CN > 0 ? CN : plan.cn, cnF = partial.cn, nv = cnF / lanes;
    const int len = partial.ext.back() - 2 * r;
    const ptrdiff_t step = dstElementStep<T>(dst, plan);
    std::vector<int> outExt(partial.ext), pMargin(partial.dims(), 0);
    outExt.back() = len;
    const std::vector<size_t> xRows = rowOffsets(outExt, x.ext, cn, xMargin);
    const std::vector<size_t> pRows = rowOffsets(outExt, partial.ext, cnF, pMargin);
    std::vector<WT> rowSums((size_t)len * cnF);  // the gathered terms of one row
    for (size_t row = 0; row < pRows.size(); ++row) {
        const WT* p = partial.data + pRows[row];
        const WT* xv = x.data + xRows[row];
        T* d = dstRow<T>(dst, plan, slab, row);
        V acc[8];
        for (int v = 0; v < nv; ++v) {
            acc[v] = v_load(p + v * lanes);
            for (int k = 1; k <= 2 * r; ++k) acc[v] += v_load(p + k * cnF + v * lanes);
        }
        if (nv == 2) runningRow2(acc[0], acc[1], p, rowSums.data(), len, r, cnF);  // colour data
        else runningRow(acc, nv, p, rowSums.data(), len, r, cnF);
        combineRow<CN>(rowSums.data(), cnF, xv, d, step, len, cn);
    }
}

template <int CN, typename T, typename WT>
void defaultSlab(const Mat& src, Mat& dst, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab,
                 WorkBuffers<WT>& wb) {
    const std::vector<int>& wr = plan.windowRadius;
    const std::vector<int> xMargin = margins(plan.smoothRadius, 1, wr, 2);
    Block<WT> raw = makeBlock(wb.raw, slabShape(plan, slab, margins(xMargin, 1, plan.impulseRadius, 1)), plan.cn);
    loadSlab<T>(src, plan, bm, slab, raw);
    Block<WT> x = makeBlock(wb.x, slabShape(plan, slab, xMargin), plan.cn);
    removeImpulses(raw, x, plan.impulseRadius, plan.impulseThreshold);

    const Block<WT> psi = presmooth(x, plan, wb.p, wb.q);                  // margin 2 wr
    const Block<WT> g = withSquaredNorm<CN>(psi, wb.raw);                       // raw is free now
    const Block<WT> sums = windowSums(g, plan, wb.p, wb.q);                 // margin wr
    const Block<WT> terms = windowTerms<CN>(sums, windowWeightSum(plan), plan.threshold, wb.raw);
    if (fusedGatherApplies(plan, terms)) {
        std::vector<std::vector<double>> outer = plan.windowTaps;
        outer.back().assign(1, 1.0);
        const Block<WT> partial = separableFilter(terms, outer, wb.p, wb.q, true);  // margin wr on the last axis
        gatherLastAxisAndCombine<CN, T>(partial, plan.windowRadius.back(), x, xMargin, dst, plan, slab);
        return;
    }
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
    dispatchDepth(plan.depth, [&](auto types) {
        typedef decltype(types) D;
        runDefault<typename D::T, typename D::WT>(src, dst, plan, pool);
    });
}

}  // namespace detail
}  // namespace epf
}  // namespace cv
