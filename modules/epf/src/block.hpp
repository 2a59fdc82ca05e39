// A dense n-D block of work values (axes outermost first, channels innermost, no gaps) and the one
// kernel every filter stage is built on: a weighted sum of shifted copies of a block ("taps").
// A stage reads a block that carries a halo and writes a smaller one ("valid" filtering), so borders are
// handled once, when the input is copied in (see slab_driver.hpp), and never inside a hot loop.
#ifndef OPENCV_EPF_BLOCK_HPP
#define OPENCV_EPF_BLOCK_HPP

#include "precomp.hpp"

namespace cv {
namespace epf {
namespace detail {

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

/** Grows-only storage for blocks (kept between calls by the Algorithm). */
template <typename WT>
struct Buffer {
    std::vector<WT> v;
    WT* reserve(size_t n) {
        if (v.size() < n) v.resize(n);
        return v.data();
    }
    size_t bytes() const { return v.capacity() * sizeof(WT); }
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

/** out[q] = sum_t w_t * in[q + o_t] for every value of out; in = out plus margin r per axis, same cn.
    The sum runs in tap order for every value, so results do not depend on how the data was cut into
    slabs or threads. Rows are processed in chunks that stay in L1 and the inner loop vectorises. */
template <typename WT>
void applyTaps(const Block<WT>& in, Block<WT>& out, const std::vector<int>& r, const std::vector<Tap<WT>>& taps) {
    CV_DbgAssert(in.cn == out.cn && !taps.empty());
    const size_t run = (size_t)out.ext.back() * (size_t)out.cn;
    enum { CHUNK = 1024 };
    forEachRow(out.ext, out.cn, in.ext, in.cn, r, [&](size_t o, size_t i) {
        WT* dst = out.data + o;
        const WT* src = in.data + i;
        for (size_t j0 = 0; j0 < run; j0 += CHUNK) {
            const size_t len = std::min<size_t>(CHUNK, run - j0);
            WT* d = dst + j0;
            const WT* s0 = src + j0 + taps[0].offset;
            const WT w0 = taps[0].weight;
            for (size_t j = 0; j < len; ++j) d[j] = w0 * s0[j];
            for (size_t t = 1; t < taps.size(); ++t) {
                const WT* s = src + j0 + taps[t].offset;
                const WT w = taps[t].weight;
                for (size_t j = 0; j < len; ++j) d[j] += w * s[j];
            }
        }
    });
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

/** Separable filter: one applyTaps pass per axis (kernels[axis]), ping-ponging between two buffers.
    The result always lives in `a` or `b` (a copy when no axis needs a pass); `in` must not. */
template <typename WT>
Block<WT> separableFilter(const Block<WT>& in, const std::vector<std::vector<double>>& kernels,
                          Buffer<WT>& a, Buffer<WT>& b) {
    Block<WT> cur = in;
    Buffer<WT>* target = &a;
    for (int ax = 0; ax < in.dims(); ++ax) {
        const int r = (int)kernels[ax].size() / 2;
        if (r == 0 && kernels[ax][0] == 1.0) continue;  // identity along this axis
        std::vector<int> margin(in.dims(), 0);
        margin[ax] = r;
        Block<WT> next = makeBlock(*target, shrink(cur.ext, margin), cur.cn);
        CV_Assert(next.data != cur.data);
        applyTaps(cur, next, margin, axisTaps(cur, ax, kernels[ax]));
        cur = next;
        target = (target == &a) ? &b : &a;
    }
    if (cur.data == in.data) {
        Block<WT> copy = makeBlock(a, in.ext, in.cn);
        std::copy(in.data, in.data + in.values(), copy.data);
        return copy;
    }
    return cur;
}

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
