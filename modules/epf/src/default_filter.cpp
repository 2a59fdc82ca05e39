// EPF_MODE_DEFAULT: our improved filter (README, "The two modes").
//   1. impulse removal by neighbourhood rank statistics (impulse_stage.hpp),
//      threshold impulseFactor * tau                                                  -> x
//   2. Gaussian pre-smoothing, thesis 2.2.2 step b                                     -> psi
//   3. y = R psi: for three channels R is the orthonormal opponent-colour basis (luminance and two
//      colour-difference axes), otherwise the identity. R keeps Euclidean distances, so tau keeps its
//      meaning; in this basis the channels of natural colour images are nearly uncorrelated.
//   4. per window c: mean m_ck and variance v_ck of y per channel k, total variance s_c = sum_k v_ck;
//      w_c = tau^2 / (s_c + tau^2) trusts flat windows most (the thesis' "delta_m > tau -> edge"
//      decision made continuous); per channel the Wiener (LMMSE) gain a_ck = max(0, v_ck - tau^2/n) / v_ck
//      (n channels, tau^2/n the noise variance per channel that tau admits) keeps the share of the
//      window's spread that exceeds the noise
//   5. every element q gathers the windows c covering it (the thesis' Theta / Omega):
//      z_qk = sum_c w_c (a_ck (R x_q)_k + (1 - a_ck) m_ck) / sum_c w_c,  out_q = R^T z_q,
//      computed as out_q = x_q + R^T (B_q - C_q (R x_q)) / W_q with W = sum w_c, C_k = sum w_c (1 - a_ck),
//      B_k = sum w_c (1 - a_ck) m_ck, so out_q = x_q exactly where no window is trusted (W = 0, tau = 0).
#include "filter_stages.hpp"
#include "impulse_stage.hpp"
#include "window_filter.hpp"

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

namespace {

// The per-element steps below take the channel count as a template parameter CN for the common counts
// (1, 3, 4: unrolled channel loops) and CN = 0 for any other count (read at run time). CN == 3 also
// selects the opponent-colour basis (step 3).

/** Step 3 for three channels: y = R p with the rows of R (1,1,1)/sqrt3, (1,0,-1)/sqrt2, (1,-2,1)/sqrt6. */
template <typename WT>
struct Opponent {
    static WT k3() { return (WT)0.57735026918962576; }  // 1 / sqrt(3)
    static WT k2() { return (WT)0.70710678118654752; }  // 1 / sqrt(2)
    static WT k6() { return (WT)0.40824829046386302; }  // 1 / sqrt(6)
    template <typename V>
    static void forward(const V& p0, const V& p1, const V& p2, V& y0, V& y1, V& y2, const V& c3, const V& c2,
                        const V& c6) {
        y0 = ((p0 + p1) + p2) * c3;
        y1 = (p0 - p2) * c2;
        y2 = ((p0 + p2) - (p1 + p1)) * c6;
    }
    /** p = R^T y. */
    template <typename V>
    static void inverse(const V& y0, const V& y1, const V& y2, V& p0, V& p1, V& p2, const V& c3, const V& c2,
                        const V& c6) {
        const V l = y0 * c3, d = y1 * c2, e = y2 * c6;
        p0 = (l + d) + e;
        p1 = l - (e + e);
        p2 = (l - d) + e;
    }
};

/** Values per element of the window moments [y_k..., y_k^2..., 0...]: padded to whole vectors for more
    than one channel, so their window sums along the innermost axis run as vector running sums. */
template <typename WT>
int momentChannels(int cn) {
    const int lanes = (int)SimdOf<WT>::V::nlanes;
    return cn == 1 ? 2 : (2 * cn + lanes - 1) / lanes * lanes;
}

/** Values per element of the per-window terms [w, w (1 - a_k)..., w (1 - a_k) m_k..., 0...], padded the
    same way (always whole vectors: the last gather pass runs on them as vector running sums). */
template <typename WT>
int termChannels(int cn) {
    const int lanes = (int)SimdOf<WT>::V::nlanes;
    return (1 + 2 * cn + lanes - 1) / lanes * lanes;
}

/** windowMoments for three float channels, four elements at a time, same operations as the scalar loop.
    Returns how many elements were done. */
inline size_t windowMomentsRgb(const float* psi, float* g, size_t n) {
    typedef Opponent<float> O;
    const v_float32x4 zero = v_setzero_f32(), c3 = v_setall_f32(O::k3()), c2 = v_setall_f32(O::k2()),
                      c6 = v_setall_f32(O::k6());
    size_t e = 0;
    for (; e + 4 <= n; e += 4) {
        v_float32x4 a, b, c, y0, y1, y2, t0, t1, t2, t3, u0, u1, u2, u3;
        v_load_deinterleave(psi + e * 3, a, b, c);
        O::forward(a, b, c, y0, y1, y2, c3, c2, c6);
        v_transpose4x4(y0, y1, y2, y0 * y0, t0, t1, t2, t3);
        v_transpose4x4(y1 * y1, y2 * y2, zero, zero, u0, u1, u2, u3);
        float* o = g + e * 8;
        v_store(o, t0), v_store(o + 4, u0), v_store(o + 8, t1), v_store(o + 12, u1);
        v_store(o + 16, t2), v_store(o + 20, u2), v_store(o + 24, t3), v_store(o + 28, u3);
    }
    return e;
}
inline size_t windowMomentsRgb(const double*, double*, size_t) { return 0; }

/** Steps 3 and 4a for n consecutive elements of psi (cn values each): y (opponent basis for CN == 3) and
    y^2 per channel, cnG values per element in g; the window sums of these give the window means and
    variances at once. */
template <int CN, typename WT>
void windowMomentsRun(const WT* psi, int cnRuntime, WT* g, int cnG, size_t n) {
    const int cn = CN > 0 ? CN : cnRuntime;
    size_t e = CN == 3 && cnG == 8 ? windowMomentsRgb(psi, g, n) : 0;
    typedef Opponent<WT> O;
    for (; e < n; ++e) {
        const WT* p = psi + e * cn;
        WT* q = g + e * cnG;
        if (CN == 3)
            O::forward(p[0], p[1], p[2], q[0], q[1], q[2], O::k3(), O::k2(), O::k6());
        else
            for (int c = 0; c < cn; ++c) q[c] = p[c];
        for (int c = 0; c < cn; ++c) q[cn + c] = q[c] * q[c];
        for (int c = 2 * cn; c < cnG; ++c) q[c] = 0;
    }
}

/** windowMomentsRun over a whole block. */
template <int CN, typename WT>
Block<WT> windowMoments(const Block<WT>& psi, Buffer<WT>& buf) {
    Block<WT> g = makeBlock(buf, psi.ext, momentChannels<WT>(psi.cn));
    windowMomentsRun<CN>(psi.data, psi.cn, g.data, g.cn, psi.elements());
    return g;
}

/** windowTermsRun for three float channels, four windows at a time (the colour-image case, noise > 0):
    the same terms as the scalar loop up to rounding, with one division instead of four. Returns how many
    elements were done. */
inline size_t windowTermsRgb(const float* sums, float* out, size_t n, float inv, float nu, float noise, int exponent) {
    const v_float32x4 vinv = v_setall_f32(inv), vnu = v_setall_f32(nu), vnoise = v_setall_f32(noise),
                      zero = v_setzero_f32(), one = v_setall_f32(1.f);
    size_t e = 0;
    for (; e + 4 <= n; e += 4) {
        const float* s = sums + e * 8;  // [y0 y1 y2 q0 | q1 q2 0 0] per element
        v_float32x4 s0, s1, s2, q0, q1, q2, pad0, pad1, t0, t1, t2, t3, u0, u1, u2, u3;
        v_transpose4x4(v_load(s), v_load(s + 8), v_load(s + 16), v_load(s + 24), s0, s1, s2, q0);
        v_transpose4x4(v_load(s + 4), v_load(s + 12), v_load(s + 20), v_load(s + 28), q1, q2, pad0, pad1);
        const v_float32x4 m0 = s0 * vinv, m1 = s1 * vinv, m2 = s2 * vinv;
        const v_float32x4 v0 = v_max(zero, q0 * vinv - m0 * m0), v1 = v_max(zero, q1 * vinv - m1 * m1),
                          v2 = v_max(zero, q2 * vinv - m2 * m2);
        // one division for the trust and the three gains: with vc_k = max(v_k, noise) (so that
        // noise / vc_k is 1 - a_k) and r = 1 / (vc0 vc1 vc2 den), w = nu vc0 vc1 vc2 r and
        // noise / vc0 = noise den vc1 vc2 r, and so on (noise > 0 here, so nothing is 0 / 0)
        const v_float32x4 den = ((v0 + v1) + v2) + vnu;
        const v_float32x4 vc0 = v_max(v0, vnoise), vc1 = v_max(v1, vnoise), vc2 = v_max(v2, vnoise);
        const v_float32x4 p01 = vc0 * vc1, p02 = vc0 * vc2, p12 = vc1 * vc2, prod = p01 * vc2;
        const v_float32x4 r = one / (prod * den), nr = vnoise * den * r;
        v_float32x4 w = vnu * prod * r;
        const v_float32x4 w1 = w;
        for (int i = 1; i < exponent; ++i) w = w * w1;
        const v_float32x4 c0 = w * v_min(one, nr * p12), c1 = w * v_min(one, nr * p02), c2 = w * v_min(one, nr * p01);
        v_transpose4x4(w, c0, c1, c2, t0, t1, t2, t3);
        v_transpose4x4(c0 * m0, c1 * m1, c2 * m2, zero, u0, u1, u2, u3);
        float* o = out + e * 8;
        v_store(o, t0), v_store(o + 4, u0), v_store(o + 8, t1), v_store(o + 12, u1);
        v_store(o + 16, t2), v_store(o + 20, u2), v_store(o + 24, t3), v_store(o + 28, u3);
    }
    return e;
}
inline size_t windowTermsRgb(const double*, double*, size_t, double, double, double, int) { return 0; }

/** Step 4b for n consecutive windows: from window sums [sum y_k, sum y_k^2] (cnG values each) to the
    per-window terms [w, w (1 - a_k), w (1 - a_k) m_k, 0...] (cnF values each), where
    w = (nu / (total variance + nu))^exponent, 1 - a_k = min(1, noise / v_k), nu = tau^2 / 4 and
    noise = nu / cn. */
template <int CN, typename WT>
void windowTermsRun(const WT* sums, int cnG, WT* out, int cnF, size_t n, int cnRuntime, double weightSum, double tau,
                    int exponent) {
    const int cn = CN > 0 ? CN : cnRuntime;
    const double nu = tau * tau / 4;  // total noise variance admitted: sigma_tau = tau / 2
    const WT inv = (WT)(1.0 / weightSum), vnu = (WT)nu, noise = (WT)(nu / cn);
    size_t e = 0;
    // the vector path multiplies three variances and a denominator: kept for tau in [0.02, 4096], where
    // that product stays far inside the float range (8-bit data span 0..255)
    const bool productSafe = nu >= 1e-4 && nu <= 4.2e6;
    if (CN == 3 && cnF == 8 && cnG == 8 && productSafe) e = windowTermsRgb(sums, out, n, inv, vnu, noise, exponent);
    for (; e < n; ++e) {
        const WT* s = sums + e * cnG;
        WT* o = out + e * cnF;
        for (int c = 1 + 2 * cn; c < cnF; ++c) o[c] = 0;
        WT total = 0;
        for (int c = 0; c < cn; ++c) {
            const WT m = s[c] * inv, v = std::max<WT>(0, s[cn + c] * inv - m * m);
            o[1 + cn + c] = m;
            o[1 + c] = v;
            total += v;
        }
        const WT den = total + vnu;
        WT w = den > 0 ? vnu / den : WT(0);
        const WT w1 = w;
        for (int i = 1; i < exponent; ++i) w *= w1;
        o[0] = w;
        for (int c = 0; c < cn; ++c) {
            const WT v = o[1 + c], keep = v > noise ? noise / v : WT(1);  // 1 - a_k
            o[1 + c] = w * keep;
            o[1 + cn + c] *= o[1 + c];
        }
    }
}

/** windowTermsRun over a whole block of window sums. */
template <int CN, typename WT>
Block<WT> windowTerms(const Block<WT>& sums, int cn, double weightSum, double tau, int exponent, Buffer<WT>& buf) {
    Block<WT> f = makeBlock(buf, sums.ext, termChannels<WT>(cn));
    windowTermsRun<CN>(sums.data, sums.cn, f.data, f.cn, sums.elements(), cn, weightSum, tau, exponent);
    return f;
}

/** Step 5 for one element from the gathered terms g = [W, C_k..., B_k...]:
    out = x + R^T (B - C (R x)) / W, x itself where W = 0. */
template <int CN, typename T, typename WT>
inline void combinePixel(const WT* g, const WT* x, T* d, int cnRuntime) {
    const int cn = CN > 0 ? CN : cnRuntime;
    const WT W = g[0];
    if (!(W > 0)) {
        for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(x[c]);
        return;
    }
    const WT inv = 1 / W;
    const WT* C = g + 1;
    const WT* B = g + 1 + cn;
    if (CN == 3) {
        typedef Opponent<WT> O;
        WT y0, y1, y2, p0, p1, p2;
        O::forward(x[0], x[1], x[2], y0, y1, y2, O::k3(), O::k2(), O::k6());
        O::inverse((B[0] - C[0] * y0) * inv, (B[1] - C[1] * y1) * inv, (B[2] - C[2] * y2) * inv, p0, p1, p2, O::k3(),
                   O::k2(), O::k6());
        d[0] = saturate_cast<T>(x[0] + p0);
        d[1] = saturate_cast<T>(x[1] + p1);
        d[2] = saturate_cast<T>(x[2] + p2);
        return;
    }
    for (int c = 0; c < cn; ++c) d[c] = saturate_cast<T>(x[c] + (B[c] - C[c] * x[c]) * inv);
}

/** Stores four elements of three channels (res: 12 interleaved values) with saturate_cast. */
template <typename T>
inline void storeRgb4(const float* res, T* d, ptrdiff_t step, bool) {
    for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c) d[k * step + c] = saturate_cast<T>(res[k * 3 + c]);
}

/** storeRgb4 for dense 8-bit rows: v_round and saturating packs give exactly saturate_cast<uchar> (the
    same rounding instruction as cvRound, and int -> short -> uchar saturation is int -> uchar
    saturation). Writes 16 bytes when `spare` (the 4 past the 12 belong to later elements of the row,
    which are written afterwards). */
inline void storeRgb4(const float* res, uchar* d, ptrdiff_t step, bool spare) {
    if (step != 3 || !spare) return storeRgb4<uchar>(res, d, step, false);
    const v_int32x4 c = v_round(v_load(res + 8));
    v_store(d, v_pack_u(v_pack(v_round(v_load(res)), v_round(v_load(res + 4))), v_pack(c, c)));
}

/** combineRow for colour data in float, four elements at a time: the same operations in the same order
    as combinePixel. Returns how many elements were done. */
template <typename T>
inline int combineRowRgb(const float* g, const float* x, T* d, ptrdiff_t step, int len, int room) {
    typedef Opponent<float> O;
    const v_float32x4 zero = v_setzero_f32(), one = v_setall_f32(1.f), c3 = v_setall_f32(O::k3()),
                      c2 = v_setall_f32(O::k2()), c6 = v_setall_f32(O::k6());
    float res[12];
    int j = 0;
    for (; j + 4 <= len; j += 4, g += 32, x += 12) {
        v_float32x4 W, C0, C1, C2, B0, B1, B2, u3;
        v_transpose4x4(v_load(g), v_load(g + 8), v_load(g + 16), v_load(g + 24), W, C0, C1, C2);
        v_transpose4x4(v_load(g + 4), v_load(g + 12), v_load(g + 20), v_load(g + 28), B0, B1, B2, u3);
        const v_float32x4 trusted = W > zero;
        const v_float32x4 inv = one / v_select(trusted, W, one);
        v_float32x4 x0, x1, x2, y0, y1, y2, p0, p1, p2;
        v_load_deinterleave(x, x0, x1, x2);
        O::forward(x0, x1, x2, y0, y1, y2, c3, c2, c6);
        O::inverse((B0 - C0 * y0) * inv, (B1 - C1 * y1) * inv, (B2 - C2 * y2) * inv, p0, p1, p2, c3, c2, c6);
        v_store_interleave(res, v_select(trusted, x0 + p0, x0), v_select(trusted, x1 + p1, x1),
                           v_select(trusted, x2 + p2, x2));
        storeRgb4(res, d + j * step, step, j + 6 <= room);
    }
    return j;
}
template <typename T>
inline int combineRowRgb(const double*, const double*, T*, ptrdiff_t, int, int) {
    return 0;
}

/** combinePixel along `len` elements: g holds their gathered terms (cnF values each); `room` elements of
    the row start at d (at least len; the vector store may write into those after the len, which are
    written later). */
template <int CN, typename T, typename WT>
inline void combineRow(const WT* g, int cnF, const WT* x, T* d, ptrdiff_t step, int len, int cn, int room) {
    int j = 0;
    if (CN == 3 && cnF == 8) j = combineRowRgb(g, x, d, step, len, room);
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
        T* d = dstRow<T>(dst, plan, slab, r++);
        combineRow<CN>(gathered.data + o, cnF, x.data + i, d, step, len, cn, len);
    });
}

/** Running box sums along a row of len elements, nv vectors per element: the sums of elements [j0, j1)
    written to out. */
template <typename V, typename WT>
inline void runningRow(V* acc, int nv, const WT* p, WT* out, int j0, int j1, int len, int r, int cnF) {
    const int lanes = (int)V::nlanes;
    for (int j = j0; j < j1; ++j, out += cnF) {
        for (int v = 0; v < nv; ++v) v_store(out + v * lanes, acc[v]);
        if (j + 1 < len)
            for (int v = 0; v < nv; ++v)
                acc[v] = (acc[v] + v_load(p + (j + 2 * r + 1) * cnF + v * lanes)) - v_load(p + j * cnF + v * lanes);
    }
}

/** runningRow for two vectors per element, in registers (a runtime vector count made the compiler turn
    the stores into a memcpy call per element). Same operations in the same order. */
template <typename V, typename WT>
inline void runningRow2(V& acc0, V& acc1, const WT* p, WT* out, int j0, int j1, int len, int r, int cnF) {
    const int lanes = (int)V::nlanes;
    V a0 = acc0, a1 = acc1;
    p += (size_t)j0 * cnF;
    const WT* enter = p + (2 * r + 1) * cnF;
    for (int j = j0; j < j1; ++j, out += cnF, p += cnF, enter += cnF) {
        v_store(out, a0);
        v_store(out + lanes, a1);
        if (j + 1 < len) {
            a0 = (a0 + v_load(enter)) - v_load(p);
            a1 = (a1 + v_load(enter + lanes)) - v_load(p + lanes);
        }
    }
    acc0 = a0, acc1 = a1;
}

/** The last pass of a window sum can be fused with the step that follows when the window is a box along
    the innermost axis and the values fill whole vectors. */
template <typename WT>
bool fusedLastAxisApplies(const FilterPlan& plan, int valuesPerElement) {
    const std::vector<double>& k = plan.windowTaps.back();
    const int lanes = (int)SimdOf<WT>::V::nlanes;
    return plan.separable && k.size() > 1 && std::all_of(k.begin(), k.end(), [](double w) { return w == 1.0; }) &&
           valuesPerElement % lanes == 0 && valuesPerElement <= 8 * lanes;
}

/** Box sums of 2r + 1 elements along one row of p (len + 2r elements of cnF values), as running sums in
    registers, made a range of elements at a time: the step that uses them follows each range while it is
    in the first-level cache, and its independent arithmetic overlaps the serial running sums. Same sums in
    the same order for every row, whatever the ranges. */
template <typename WT>
struct BoxRow {
    typedef typename SimdOf<WT>::V V;
    /** Elements per range: a multiple of 4, so the four-at-a-time steps split a row as they would whole. */
    static constexpr int chunk = 16;  // constexpr: inline in C++17, so std::min(chunk, ...) needs no definition
    const WT* p;
    int len, r, cnF, nv;
    V acc[8];
    BoxRow(const WT* p_, int len_, int r_, int cnF_) : p(p_), len(len_), r(r_), cnF(cnF_), nv(cnF_ / (int)V::nlanes) {
        const int lanes = (int)V::nlanes;
        for (int v = 0; v < nv; ++v) {
            acc[v] = v_load(p + v * lanes);
            for (int k = 1; k <= 2 * r; ++k) acc[v] += v_load(p + k * cnF + v * lanes);
        }
    }
    /** The sums of elements [j0, j1) into out; ranges follow each other from element 0. */
    void run(int j0, int j1, WT* out) {
        if (nv == 2)
            runningRow2(acc[0], acc[1], p, out, j0, j1, len, r, cnF);  // colour data
        else
            runningRow(acc, nv, p, out, j0, j1, len, r, cnF);
    }
};

/** The rows (all axes but the innermost) of a block of partial window sums, stored: the outer window
    passes ran on the whole block. */
template <typename WT>
struct StoredRows {
    Block<WT> sums;
    const std::vector<int>& ext() const { return sums.ext; }
    int cn() const { return sums.cn; }
    /** f(row, values of the row) for every row in order. */
    template <typename F>
    void forEach(F&& f) const {
        const size_t run = (size_t)sums.ext.back() * sums.cn, rows = sums.elements() / (size_t)sums.ext.back();
        for (size_t row = 0; row < rows; ++row) f(row, (const WT*)(sums.data + row * run));
    }
};

/** Step 4 for one row of window sums over the outer axes (len + 2r elements of cnG values): the box
    sums along the row in registers (into `sums`, BoxRow::chunk elements at a time), then the terms of
    those windows. */
template <int CN, typename WT>
inline void windowTermsRow(const WT* partial, int cnG, WT* sums, WT* out, int cnF, int len, int r, int cn,
                           double weightSum, double tau, int exponent) {
    BoxRow<WT> box(partial, len, r, cnG);
    for (int j = 0; j < len; j += BoxRow<WT>::chunk) {
        const int m = std::min(BoxRow<WT>::chunk, len - j);
        box.run(j, j + m, sums);
        windowTermsRun<CN>(sums, cnG, out + (size_t)j * cnF, cnF, (size_t)m, cn, weightSum, tau, exponent);
    }
}

/** Images (2-D blocks) run steps 3-5 as a pipeline of row sources, one row at a time, so that neither the
    moments, nor their sums, nor the terms, nor their sums are stored as blocks: every row is made when the
    next stage needs it and kept only while a running sum still has to subtract it. Each source gives
    rows() rows of width() elements of cn() values, in order, by produce(out). */

/** Rows of the pre-smoothed data psi (presmooth) of a 2-D block x: per row the same two tap passes as
    separableFilter (applyTaps works row by row), through one scratch row. */
template <typename WT>
struct SmoothedRows {
    const Block<WT>& x;
    TapKernel<WT> down, along;  //!< taps along axis 0 in x, along axis 1 in the scratch row
    int r0, r1;
    WT* scratch;  //!< scratchValues(): one row of x
    int next;
    SmoothedRows(const Block<WT>& x_, const std::vector<double>& taps, int r0_, int r1_)
        : x(x_),
          down(axisTaps(x_, 0, taps)),
          along(axisTaps(x_, 1, taps)),
          r0(r0_),
          r1(r1_),
          scratch(nullptr),
          next(0) {}
    size_t scratchValues() const { return (size_t)x.ext[1] * x.cn; }
    int rows() const { return x.ext[0] - 2 * r0; }
    int width() const { return x.ext[1] - 2 * r1; }
    int cn() const { return x.cn; }
    void produce(WT* out) {
        down.row(x.data + (size_t)(next++ + r0) * x.stride(0), scratch, scratchValues());
        along.row(scratch + (size_t)r1 * x.cn, out, (size_t)width() * x.cn);
    }
};

/** Rows of the window moments (windowMomentsRun) of the rows of psi. */
template <int CN, typename WT, typename Psi>
struct MomentRows {
    Psi psi;
    WT* scratch;  //!< scratchValues(): one row of psi
    size_t scratchValues() const { return (size_t)psi.width() * psi.cn(); }
    int rows() const { return psi.rows(); }
    int width() const { return psi.width(); }
    int cn() const { return momentChannels<WT>(psi.cn()); }
    void produce(WT* out) {
        psi.produce(scratch);
        windowMomentsRun<CN>(scratch, psi.cn(), out, cn(), (size_t)width());
    }
};

/** Box sums of 2r + 1 consecutive rows of a source, by the running sums of boxRunning (the same
    operations in the same order, so the same values): the rows entering the window go to a ring of 2r + 2
    rows, so the one leaving it is still there. Rows come out one at a time in one accumulator row. */
template <typename WT, typename Src>
struct RunningBoxRows {
    Src src;
    int r;
    WT* ring;  //!< scratchValues(): 2r + 2 source rows, then the accumulator
    int done = 0;
    static size_t scratchValues(const Src& s, int r) { return (size_t)(2 * r + 3) * s.width() * s.cn(); }
    int rows() const { return src.rows() - 2 * r; }
    int width() const { return src.width(); }
    int cn() const { return src.cn(); }
    std::vector<int> ext() const { return {rows(), width()}; }
    size_t inner() const { return (size_t)width() * cn(); }
    WT* slot(int row) { return ring + (size_t)(row % (2 * r + 2)) * inner(); }
    /** The next row of box sums. */
    const WT* next() {
        WT* acc = ring + (size_t)(2 * r + 2) * inner();
        if (done == 0) {
            for (int k = 0; k <= 2 * r; ++k) src.produce(slot(k));
            boxFirstSlice(slot(0), inner(), r, acc);  // slots 0..2r are consecutive
        } else {
            const int enter = done + 2 * r;
            src.produce(slot(enter));
            boxNextSlice(acc, slot(enter), slot(done - 1), acc, inner());
        }
        ++done;
        return acc;
    }
    /** f(row, row values) for every row in order. */
    template <typename F>
    void forEach(F&& f) {
        for (int row = 0; row < rows(); ++row) f((size_t)row, (const WT*)next());
    }
};

/** Rows of the per-window terms (step 4b) from the rows of moment sums over the outer axis. */
template <int CN, typename WT, typename Sums>
struct TermRows {
    Sums sums;
    int r, cnData, exponent;
    double weightSum, tau;
    WT* scratch;  //!< scratchValues(): one row of sums
    static size_t scratchValues(const Sums& s) { return (size_t)s.width() * s.cn(); }
    int rows() const { return sums.rows(); }
    int width() const { return sums.width() - 2 * r; }
    int cn() const { return termChannels<WT>(cnData); }
    void produce(WT* out) {
        windowTermsRow<CN>(sums.next(), sums.cn(), scratch, out, cn(), width(), r, cnData, weightSum, tau, exponent);
    }
};

/** Whether the outer window pass of a 2-D block of this extent, with cn values per element, runs as
    boxRunning in separableFilter (so that RunningBoxRows gives the same values). */
template <typename WT>
bool outerRunsAsRows(const FilterPlan& plan, const std::vector<int>& ext, int cn) {
    return plan.dims() == 2 && plan.separable && runsAsRunningBox<WT>(plan.windowTaps[0], (size_t)ext[1] * (size_t)cn);
}

/** Step 4 with the innermost axis of the window sums fused: `partial` gives the rows of the moments
    summed over all other axes; each row is box-summed in registers and turned into terms, never stored as
    sums. */
template <int CN, typename WT, typename Rows>
Block<WT> windowTermsLastAxis(const Rows& partial, int r, int cn, double weightSum, double tau, int exponent,
                              Buffer<WT>& buf) {
    std::vector<int> ext(partial.ext());
    ext.back() -= 2 * r;
    Block<WT> f = makeBlock(buf, ext, termChannels<WT>(cn));
    const int len = ext.back(), cnG = partial.cn();
    const size_t run = (size_t)len * f.cn;
    std::vector<WT> sums((size_t)len * cnG);
    partial.forEach([&](size_t row, const WT* p) {
        windowTermsRow<CN>(p, cnG, sums.data(), f.data + row * run, f.cn, len, r, cn, weightSum, tau, exponent);
    });
    return f;
}

/** Box sum of the terms along the innermost axis as a running sum in registers, combined on the fly:
    saves writing and re-reading the gathered block. `partial` gives the rows of the terms summed over all
    other axes. */
template <int CN, typename T, typename WT, typename Rows>
void gatherLastAxisAndCombine(Rows&& partial, int r, const Block<WT>& x, const std::vector<int>& xMargin, Mat& dst,
                              const FilterPlan& plan, const Slab& slab) {
    const int cn = CN > 0 ? CN : plan.cn, cnF = partial.cn();
    const ptrdiff_t step = dstElementStep<T>(dst, plan);
    std::vector<int> outExt(partial.ext());
    outExt.back() -= 2 * r;
    const int len = outExt.back();
    const std::vector<size_t> xRows = rowOffsets(outExt, x.ext, cn, xMargin);
    std::vector<WT> gathered((size_t)BoxRow<WT>::chunk * cnF);
    partial.forEach([&](size_t row, const WT* p) {
        BoxRow<WT> box(p, len, r, cnF);
        const WT* xr = x.data + xRows[row];
        T* d = dstRow<T>(dst, plan, slab, row);
        for (int j = 0; j < len; j += BoxRow<WT>::chunk) {
            const int m = std::min(BoxRow<WT>::chunk, len - j);
            box.run(j, j + m, gathered.data());
            combineRow<CN>(gathered.data(), cnF, xr + (size_t)j * cn, d + j * step, step, m, cn, len - j);
        }
    });
}

/** The window passes over all axes but the innermost one (box along the innermost axis). */
inline std::vector<std::vector<double>> outerWindowTaps(const FilterPlan& plan) {
    std::vector<std::vector<double>> outer = plan.windowTaps;
    outer.back().assign(1, 1.0);
    return outer;
}

/** Whether the pre-smoothing of a 2-D block runs as applyTaps along both axes in separableFilter (so that
    SmoothedRows gives the same values). */
template <typename WT>
bool smoothingRunsAsRows(const FilterPlan& plan, const std::vector<int>& xExt) {
    const std::vector<double>& k = plan.smoothTaps;
    const bool identity = k.size() == 1 && k[0] == 1.0;
    return plan.dims() == 2 && !identity && !runsAsRunningBox<WT>(k, (size_t)xExt[1] * plan.cn) &&
           !runsAsRunningBox<WT>(k, (size_t)plan.cn);
}

/** Steps 2-5 of a 2-D slab as one pipeline of rows (see SmoothedRows): the work memory is a few rows in
    `buf` instead of six blocks. */
template <int CN, typename T, typename WT>
void streamedSteps(const Block<WT>& x, const std::vector<int>& xMargin, Mat& dst, const FilterPlan& plan,
                   const Slab& slab, Buffer<WT>& buf) {
    typedef MomentRows<CN, WT, SmoothedRows<WT>> Moments;
    typedef RunningBoxRows<WT, Moments> MomentSums;
    typedef TermRows<CN, WT, MomentSums> Terms;
    typedef RunningBoxRows<WT, Terms> TermSums;
    const int r0 = plan.windowRadius[0], r1 = plan.windowRadius[1];
    const SmoothedRows<WT> psi(x, plan.smoothTaps, plan.smoothRadius[0], plan.smoothRadius[1]);
    const Moments moments{psi, nullptr};
    const MomentSums momentSums{moments, r0, nullptr, 0};
    const Terms terms{momentSums, r1, plan.cn, plan.trustExponent, windowWeightSum(plan), plan.threshold, nullptr};
    TermSums s{terms, r0, nullptr, 0};
    const size_t a = psi.scratchValues(), b = moments.scratchValues(), c = MomentSums::scratchValues(moments, r0),
                 d = Terms::scratchValues(momentSums), e = TermSums::scratchValues(terms, r0);
    WT* scratch = buf.reserve(a + b + c + d + e);
    s.src.sums.src.psi.scratch = scratch;
    s.src.sums.src.scratch = scratch + a;
    s.src.sums.ring = scratch + a + b;
    s.src.scratch = scratch + a + b + c;
    s.ring = scratch + a + b + c + d;
    gatherLastAxisAndCombine<CN, T>(s, r1, x, xMargin, dst, plan, slab);
}

/** Step 1 of a slab: both impulse passes, the second into x (margin xMargin), the first into wb.p. When the
    worker's previous slab ended where this one starts and left its results (`carry`), the rows the two
    slabs share (the halo: 2 margins of each block) are copied from there instead of computed again; every
    value of the impulse stage depends only on the data within twice its radius per pass, so they are the same
    bits, and the stage works on about the slab's own rows (28 of 50 and 46 rows of a 640 x 480 image). */
template <typename T, typename WT>
Block<WT> impulseSteps(const Mat& src, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab,
                       WorkBuffers<WT>& wb, const std::vector<int>& xMargin, bool keep) {
    const std::vector<int>& ir = plan.impulseRadius;
    Block<WT> raw = makeBlock(wb.raw, slabShape(plan, slab, margins(xMargin, 1, ir, 2 * plan.impulsePasses)), plan.cn);
    const size_t onceKept = wb.p.size, xKept = wb.x.size;  // a buffer that grows loses its contents
    Block<WT> x = makeBlock(wb.x, slabShape(plan, slab, xMargin), plan.cn);
    if (plan.impulsePasses != 2) {
        loadSlab<T>(src, plan, bm, slab, raw);
        removeImpulses(raw, x, ir, plan.impulseThreshold, plan.firstPassNeeds, plan.keepSpecks);
        wb.carriedUpTo = -1;
        return x;
    }
    // the first pass (two close neighbours needed) removes single impulses and pairs; the second sees
    // their neighbours cleaned: it removes impulses that the first pass left without any close
    // neighbour (dense impulses) and, in 1-D where it needs three, clusters of three next to clean edges
    Block<WT> once = makeBlock(wb.p, slabShape(plan, slab, margins(xMargin, 1, ir, 2)), plan.cn);
    const bool carried = wb.carriedUpTo == slab.r0 && wb.p.size == onceKept && wb.x.size == xKept;
    const int shareOnce = carried ? 2 * (xMargin[0] + 2 * ir[0]) : 0, shareX = carried ? 2 * xMargin[0] : 0;
    if (carried) {  // the previous blocks' last rows are this slab's first ones
        const size_t onceRow = once.stride(0), xRow = x.stride(0);
        std::memmove(once.data, once.data + (size_t)wb.carriedRows * onceRow, (size_t)shareOnce * onceRow * sizeof(WT));
        std::memmove(x.data, x.data + (size_t)wb.carriedRows * xRow, (size_t)shareX * xRow * sizeof(WT));
    }
    // raw rows [shareOnce, end) feed the first pass's new rows (in = out plus 2 radii per side)
    Block<WT> rawNeeded = outerRows(raw, shareOnce, raw.ext[0]);
    loadSlab<T>(src, plan, bm, Slab{slab.r0 + shareOnce, slab.r1}, rawNeeded);
    Block<WT> onceNew = outerRows(once, shareOnce, once.ext[0]), xNew = outerRows(x, shareX, x.ext[0]);
    removeImpulses(rawNeeded, onceNew, ir, plan.impulseThreshold, plan.firstPassNeeds, plan.keepSpecks);
    removeImpulses(outerRows(once, shareX, once.ext[0]), xNew, ir, plan.impulseThreshold, plan.secondPassNeeds,
                   plan.keepSpecks);
    wb.carriedUpTo = keep ? slab.r1 : -1;
    wb.carriedRows = slab.r1 - slab.r0;
    return x;
}

template <int CN, typename T, typename WT>
void defaultSlab(const Mat& src, Mat& dst, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab,
                 WorkBuffers<WT>& wb) {
    const std::vector<int>& wr = plan.windowRadius;
    const std::vector<int> xMargin = margins(plan.smoothRadius, 1, wr, 2);
    const double wsum = windowWeightSum(plan);
    const int rLast = plan.windowRadius.back();
    const bool fused = fusedLastAxisApplies<WT>(plan, momentChannels<WT>(plan.cn)) &&
                       fusedLastAxisApplies<WT>(plan, termChannels<WT>(plan.cn));
    const std::vector<int> xExt = slabShape(plan, slab, xMargin), psiExt = shrink(xExt, plan.smoothRadius);
    // the same for every slab of a call (row lengths only); only that path leaves the impulse results intact
    const bool streamed = fused && smoothingRunsAsRows<WT>(plan, xExt) &&
                          outerRunsAsRows<WT>(plan, psiExt, momentChannels<WT>(plan.cn)) &&
                          outerRunsAsRows<WT>(plan, shrink(psiExt, wr), termChannels<WT>(plan.cn));
    const Block<WT> x = impulseSteps<T>(src, plan, bm, slab, wb, xMargin, streamed);
    if (streamed) {
        streamedSteps<CN, T>(x, xMargin, dst, plan, slab, wb.raw);  // raw is free now
        return;
    }
    const Block<WT> psi = presmooth(x, plan, wb.p, wb.q);  // margin 2 wr
    if (!fused) {
        const Block<WT> g = windowMoments<CN>(psi, wb.raw);      // raw is free now
        const Block<WT> sums = windowSums(g, plan, wb.p, wb.q);  // margin wr
        const Block<WT> terms = windowTerms<CN>(sums, plan.cn, wsum, plan.threshold, plan.trustExponent, wb.raw);
        const Block<WT> gathered = windowSums(terms, plan, wb.p, wb.q);  // margin 0
        combineInto<CN, T>(gathered, x, xMargin, dst, plan, slab);
        return;
    }
    const Block<WT> g = windowMoments<CN>(psi, wb.raw);  // raw is free now
    const std::vector<std::vector<double>> outer = outerWindowTaps(plan);
    const Block<WT> partialSums = separableFilter(g, outer, wb.p, wb.q, true);
    // the terms go to raw unless the partial sums are g itself (no outer axis), which lives there
    Buffer<WT>& termBuf = partialSums.data == g.data ? wb.p : wb.raw;
    const Block<WT> terms = windowTermsLastAxis<CN>(StoredRows<WT>{partialSums}, rLast, plan.cn, wsum, plan.threshold,
                                                    plan.trustExponent, termBuf);
    const Block<WT> partial = separableFilter(terms, outer, wb.p, wb.q, true);  // margin wr on the last axis
    gatherLastAxisAndCombine<CN, T>(StoredRows<WT>{partial}, rLast, x, xMargin, dst, plan, slab);
}

template <typename T, typename WT>
void runDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool) {
    const BorderMaps bm(
        plan, margins(plan.smoothRadius, 1, plan.windowRadius, 2, plan.impulseRadius, 2 * plan.impulsePasses));
    for (Workspace& ws : pool) ws.get<WT>().carriedUpTo = -1;  // what earlier calls left is of other data
    runSlabs(plan, pool, [&](const Slab& slab, Workspace& ws) {
        WorkBuffers<WT>& wb = ws.get<WT>();
        switch (plan.cn) {
            case 1:
                defaultSlab<1, T, WT>(src, dst, plan, bm, slab, wb);
                break;
            case 3:
                defaultSlab<3, T, WT>(src, dst, plan, bm, slab, wb);
                break;
            case 4:
                defaultSlab<4, T, WT>(src, dst, plan, bm, slab, wb);
                break;
            default:
                defaultSlab<0, T, WT>(src, dst, plan, bm, slab, wb);
                break;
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

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv
