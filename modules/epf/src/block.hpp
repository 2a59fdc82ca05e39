// A dense n-D block of work values (axes outermost first, channels innermost, no gaps) and the one
// kernel every filter stage is built on: a weighted sum of shifted copies of a block ("taps").
// A stage reads a block that carries a halo and writes a smaller one ("valid" filtering), so borders are
// handled once, when the input is copied in (see slab_driver.hpp), and never inside a hot loop.
#ifndef OPENCV_EPF_BLOCK_HPP
#define OPENCV_EPF_BLOCK_HPP

#include "precomp.hpp"

#include "cpu_namespace.hpp"
#include "workspace.hpp"

#include <opencv2/core/hal/intrin.hpp>

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

template <typename WT>
struct Block {
    std::vector<int> ext;  //!< extent per axis
    int cn = 1;            //!< values per element
    WT* data = nullptr;

    int dims() const { return (int)ext.size(); }
    size_t elements() const {
        size_t n = 1;
        for (int e : ext) n *= (size_t)e;
        return n;
    }
    size_t values() const { return elements() * (size_t)cn; }
    /** Values between neighbours along axis a. */
    size_t stride(int a) const {
        size_t s = (size_t)cn;
        for (int k = a + 1; k < dims(); ++k) s *= (size_t)ext[k];
        return s;
    }
    /** Flat offset of a multi-index. */
    ptrdiff_t offset(const std::vector<int>& idx) const {
        ptrdiff_t o = 0;
        for (int a = 0; a < dims(); ++a) o += (ptrdiff_t)idx[a] * (ptrdiff_t)stride(a);
        return o;
    }
};

/** Makes a block of the given shape on top of a buffer. */
template <typename WT>
Block<WT> makeBlock(Buffer<WT>& buf, const std::vector<int>& ext, int cn) {
    Block<WT> b;
    b.ext = ext;
    b.cn = cn;
    b.data = buf.reserve(b.values());
    return b;
}

/** Rows [from, to) of b along its outermost axis, as a block over the same memory. */
template <typename WT>
Block<WT> outerRows(const Block<WT>& b, int from, int to) {
    Block<WT> r = b;
    r.ext[0] = to - from;
    r.data = b.data + (size_t)from * b.stride(0);
    return r;
}

/** Shape of `ext` shrunk by `r` on each side of every axis. */
inline std::vector<int> shrink(const std::vector<int>& ext, const std::vector<int>& r) {
    std::vector<int> out(ext);
    for (size_t a = 0; a < out.size(); ++a) out[a] -= 2 * r[a];
    return out;
}

/** Calls f(outRowOffset, inRowOffset) for every row (all axes but the last) of `out`, where `in` is
    `out` plus a margin `r` per axis; offsets are flat, in values. Rows are contiguous runs of
    out.ext.back() * cn values in both blocks when cn matches (inCn/outCn allow different channel counts). */
template <typename F>
void forEachRow(const std::vector<int>& outExt, int outCn, const std::vector<int>& inExt, int inCn,
                const std::vector<int>& r, F&& f) {
    const int n = (int)outExt.size();
    std::vector<size_t> outStride(n), inStride(n);
    size_t so = (size_t)outCn, si = (size_t)inCn;
    for (int a = n - 1; a >= 0; --a) {
        outStride[a] = so, inStride[a] = si;
        so *= (size_t)outExt[a], si *= (size_t)inExt[a];
    }
    std::vector<int> idx(n, 0);
    for (;;) {
        size_t o = 0, i = 0;
        for (int a = 0; a < n - 1; ++a) o += idx[a] * outStride[a], i += (idx[a] + r[a]) * inStride[a];
        i += (size_t)r[n - 1] * inStride[n - 1];
        f(o, i);
        int a = n - 2;
        while (a >= 0 && ++idx[a] == outExt[a]) idx[a] = 0, --a;
        if (a < 0) break;
    }
}

/** Flat offset of the first value of every row of `out` (see forEachRow) inside `in`. */
inline std::vector<size_t> rowOffsets(const std::vector<int>& outExt, const std::vector<int>& inExt, int inCn,
                                      const std::vector<int>& r) {
    std::vector<size_t> offs;
    forEachRow(outExt, 1, inExt, inCn, r, [&](size_t, size_t i) { offs.push_back(i); });
    return offs;
}

/** One tap: a flat offset in the input block (relative to the output element's centre) and a weight. */
template <typename WT>
struct Tap {
    ptrdiff_t offset;
    WT weight;
};

/** Universal-intrinsic register of the work type. */
template <typename WT>
struct SimdOf;
template <>
struct SimdOf<float> {
    typedef v_float32x4 V;
    static V all(float x) { return v_setall_f32(x); }
};
template <>
struct SimdOf<double> {
    typedef v_float64x2 V;
    static V all(double x) { return v_setall_f64(x); }
};

/** One row of applyTaps: NT > 0 fixes the tap count at compile time (unrolled), NT = 0 reads it. */
template <int NT, bool UNIT, typename WT>
inline void tapRow(const WT* src, WT* dst, size_t run, const Tap<WT>* taps, int ntaps,
                   const typename SimdOf<WT>::V* w) {
    typedef typename SimdOf<WT>::V V;
    const int lanes = (int)V::nlanes, n = NT > 0 ? NT : ntaps;
    size_t j = 0;
    for (; j + 2 * lanes <= run; j += 2 * lanes) {
        const WT* s = src + j;
        V a0 = v_load(s + taps[0].offset), a1 = v_load(s + taps[0].offset + lanes);
        if (!UNIT) a0 *= w[0], a1 *= w[0];
        for (int t = 1; t < n; ++t) {
            const V b0 = v_load(s + taps[t].offset), b1 = v_load(s + taps[t].offset + lanes);
            if (UNIT)
                a0 += b0, a1 += b1;
            else
                a0 += w[t] * b0, a1 += w[t] * b1;
        }
        v_store(dst + j, a0);
        v_store(dst + j + lanes, a1);
    }
    for (; j < run; ++j) {
        const WT* s = src + j;
        WT a = UNIT ? s[taps[0].offset] : taps[0].weight * s[taps[0].offset];
        for (int t = 1; t < n; ++t) a += UNIT ? s[taps[t].offset] : taps[t].weight * s[taps[t].offset];
        dst[j] = a;
    }
}

/** The taps of applyTaps with their weights in registers, applied one row at a time. */
template <typename WT>
struct TapKernel {
    typedef SimdOf<WT> S;
    std::vector<Tap<WT>> taps;
    std::vector<typename S::V> w;
    bool unit;
    explicit TapKernel(const std::vector<Tap<WT>>& t) : taps(t) {
        unit = std::all_of(taps.begin(), taps.end(), [](const Tap<WT>& x) { return x.weight == WT(1); });
        for (const Tap<WT>& x : taps) w.push_back(S::all(x.weight));
    }
    /** dst[j] = sum_t w_t src[j + o_t] for j < run. */
    void row(const WT* src, WT* dst, size_t run) const {
        const int n = (int)taps.size();
        if (unit)
            tapRow<0, true>(src, dst, run, taps.data(), n, w.data());
        else if (n == 3)
            tapRow<3, false>(src, dst, run, taps.data(), n, w.data());
        else
            tapRow<0, false>(src, dst, run, taps.data(), n, w.data());
    }
};

/** out[q] = sum_t w_t * in[q + o_t] for every value of out; in = out plus margin r per axis, same cn.
    The sum runs in tap order for every value, so results do not depend on how the data was cut into
    slabs or threads. Accumulates in registers, two vectors at a time; unit weights (box windows)
    skip the multiplication; three taps (the thesis pre-smoothing) are unrolled. */
template <typename WT>
void applyTaps(const Block<WT>& in, Block<WT>& out, const std::vector<int>& r, const std::vector<Tap<WT>>& taps) {
    CV_DbgAssert(in.cn == out.cn && !taps.empty());
    const size_t run = (size_t)out.ext.back() * (size_t)out.cn;
    const TapKernel<WT> kernel(taps);
    forEachRow(out.ext, out.cn, in.ext, in.cn, r,
               [&](size_t o, size_t i) { kernel.row(in.data + i, out.data + o, run); });
}

/** First box sum of a running sum along an axis: dst = the sum of the 2r + 1 slices of `inner` values
    at src, added in order. */
template <typename WT>
inline void boxFirstSlice(const WT* src, size_t inner, int r, WT* dst) {
    std::copy(src, src + inner, dst);
    for (int k = 1; k <= 2 * r; ++k) {
        const WT* s = src + k * inner;
        for (size_t j = 0; j < inner; ++j) dst[j] += s[j];
    }
}

/** Next box sum of a running sum: d = (prev + enter) - leave, value by value (d may be prev). */
template <typename WT>
inline void boxNextSlice(const WT* prev, const WT* enter, const WT* leave, WT* d, size_t n) {
    for (size_t j = 0; j < n; ++j) d[j] = (prev[j] + enter[j]) - leave[j];  // vectorised
}

/** Box sum of 2r+1 along axis a by a running sum (add the entering slice, subtract the leaving one):
    two operations per value whatever the window size. Used where the values along a are far apart
    (outer axes), so every step is a long contiguous vector operation. Each running sum restarts at the
    start of the block, and blocks are laid out by shape only, so results stay thread-independent. */
template <typename WT>
void boxRunning(const Block<WT>& in, Block<WT>& out, int a, int r) {
    size_t outer = 1;
    for (int k = 0; k < a; ++k) outer *= (size_t)in.ext[k];
    const size_t inner = in.stride(a);
    const int len = out.ext[a], inLen = in.ext[a];
    for (size_t o = 0; o < outer; ++o) {
        const WT* src = in.data + o * inLen * inner;
        WT* dst = out.data + o * len * inner;
        boxFirstSlice(src, inner, r, dst);
        if (inner >= 64) {
            for (int i = 1; i < len; ++i)
                boxNextSlice(dst + (i - 1) * inner, src + (i + 2 * r) * inner, src + (i - 1) * inner, dst + i * inner,
                             inner);
        } else {
            // Innermost axis: the running sum of each channel is a recurrence at distance `inner` along
            // the row; inner is a multiple of the vector width here, so whole vectors step at once.
            // Each vector-wide group of channels is its own chain, kept in a register (reloading the value
            // just stored would add a store-to-load forwarding delay to every step).
            typedef typename SimdOf<WT>::V V;
            const size_t enter = (size_t)(2 * r + 1) * inner;
            for (size_t c = 0; c < inner; c += V::nlanes) {
                V acc = v_load(dst + c);
                for (int i = 1; i < len; ++i) {
                    const size_t j = (size_t)i * inner + c;
                    acc = (acc + v_load(src + j - inner + enter)) - v_load(src + j - inner);
                    v_store(dst + j, acc);
                }
            }
        }
    }
}

/** Taps of a 1-D kernel along axis a of block `in`. */
template <typename WT>
std::vector<Tap<WT>> axisTaps(const Block<WT>& in, int a, const std::vector<double>& kernel) {
    std::vector<Tap<WT>> taps;
    const int r = (int)kernel.size() / 2;
    const ptrdiff_t s = (ptrdiff_t)in.stride(a);
    for (int k = 0; k < (int)kernel.size(); ++k) taps.push_back({(k - r) * s, (WT)kernel[k]});
    return taps;
}

/** Whether separableFilter runs the kernel along an axis of this stride as boxRunning (a box of at least
    5 taps whose slices fill whole vectors or are long) rather than as applyTaps. */
template <typename WT>
bool runsAsRunningBox(const std::vector<double>& kernel, size_t stride) {
    const bool box = std::all_of(kernel.begin(), kernel.end(), [](double w) { return w == 1.0; });
    return box && kernel.size() / 2 > 1 && (stride >= 64 || stride % SimdOf<WT>::V::nlanes == 0);
}

/** Separable filter: one applyTaps pass per axis (kernels[axis]), ping-ponging between two buffers.
    The result always lives in `a` or `b` (a copy when no axis needs a pass, unless mayReturnInput);
    `in` must not. */
template <typename WT>
Block<WT> separableFilter(const Block<WT>& in, const std::vector<std::vector<double>>& kernels, Buffer<WT>& a,
                          Buffer<WT>& b, bool mayReturnInput = false) {
    Block<WT> cur = in;
    Buffer<WT>* target = &a;
    for (int ax = 0; ax < in.dims(); ++ax) {
        const int r = (int)kernels[ax].size() / 2;
        if (r == 0 && kernels[ax][0] == 1.0) continue;  // identity along this axis
        std::vector<int> margin(in.dims(), 0);
        margin[ax] = r;
        Block<WT> next = makeBlock(*target, shrink(cur.ext, margin), cur.cn);
        CV_Assert(next.data != cur.data);
        if (runsAsRunningBox<WT>(kernels[ax], cur.stride(ax)))
            boxRunning(cur, next, ax, r);
        else
            applyTaps(cur, next, margin, axisTaps(cur, ax, kernels[ax]));
        cur = next;
        target = (target == &a) ? &b : &a;
    }
    if (cur.data == in.data && !mayReturnInput) {
        Block<WT> copy = makeBlock(a, in.ext, in.cn);
        std::copy(in.data, in.data + in.values(), copy.data);
        return copy;
    }
    return cur;
}

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
