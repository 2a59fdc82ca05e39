// Cuts the data into slabs along its outermost axis and runs one slab function per slab on a fixed
// set of workers (cv::parallel_for_), each with its own grow-only work buffers.
// Slab boundaries depend only on the data shape, and every stage computes each output value with the
// same fixed-order sum, so the result is bit-identical for any number of threads.
#ifndef OPENCV_EPF_SLAB_DRIVER_HPP
#define OPENCV_EPF_SLAB_DRIVER_HPP

#include "block.hpp"
#include "filter_plan.hpp"

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

/** Where one slab sits: output rows [r0, r1) of effective axis 0, all of the other axes. */
struct Slab {
    int r0, r1;
};

/** Source of the border rule: maps[a][i + halo[a]] is the data index read for index i of axis a. */
struct BorderMaps {
    std::vector<std::vector<int>> maps;
    std::vector<int> halo;
    BorderMaps(const FilterPlan& plan, const std::vector<int>& haloPerAxis) : halo(haloPerAxis) {
        for (int a = 0; a < plan.dims(); ++a) {
            std::vector<int> m;
            for (int i = -halo[a]; i < plan.size[a] + halo[a]; ++i)
                m.push_back(plan.size[a] == 1 ? 0 : borderInterpolate(i, plan.size[a], plan.borderType));
            maps.push_back(m);
        }
    }
};

/** out[v] = (WT)in[v]; 8-bit data to float with universal intrinsics, everything else by the compiler. */
template <typename T, typename WT>
inline void convertRun(const T* in, WT* out, int n) {
    for (int v = 0; v < n; ++v) out[v] = (WT)in[v];
}
template <>
inline void convertRun<uchar, float>(const uchar* in, float* out, int n) {
    int v = 0;
    for (; v + 16 <= n; v += 16) {
        v_uint16x8 lo, hi;
        v_expand(v_load(in + v), lo, hi);
        v_uint32x4 a, b, c, d;
        v_expand(lo, a, b);
        v_expand(hi, c, d);
        v_store(out + v, v_cvt_f32(v_reinterpret_as_s32(a)));
        v_store(out + v + 4, v_cvt_f32(v_reinterpret_as_s32(b)));
        v_store(out + v + 8, v_cvt_f32(v_reinterpret_as_s32(c)));
        v_store(out + v + 12, v_cvt_f32(v_reinterpret_as_s32(d)));
    }
    for (; v < n; ++v) out[v] = (float)in[v];
}

/** Copies the slab plus its halo from src into `raw` (work type, border rule applied). */
template <typename T, typename WT>
void loadSlab(const Mat& src, const FilterPlan& plan, const BorderMaps& bm, const Slab& slab, Block<WT>& raw) {
    const int n = plan.dims(), cn = plan.cn;
    std::vector<int> idx(n, 0);
    const int last = n - 1;
    const size_t lastStep = src.step[plan.matAxis[last]];
    const std::vector<int>& lastMap = bm.maps[last];
    const int lastExt = raw.ext[last];
    const bool dense = lastStep == (size_t)cn * sizeof(T);  // elements of a row are adjacent in memory
    // Runs of consecutive source elements along the last axis (the interior of a row, and the mirrored
    // border elements one by one); the same for every row of the slab.
    const int shift0 = last == 0 ? slab.r0 : 0;
    struct Run {
        int first, length;
    };
    std::vector<Run> runs;
    for (int j = 0; j < lastExt;) {
        const int first = lastMap[j + shift0];
        int k = j + 1;
        if (dense)
            while (k < lastExt && lastMap[k + shift0] == first + (k - j)) ++k;
        runs.push_back({first, k - j});
        j = k;
    }
    WT* out = raw.data;
    for (;;) {
        const uchar* row = src.data;
        for (int a = 0; a < last; ++a) {
            const int i = idx[a] + (a == 0 ? slab.r0 : 0);
            row += (size_t)bm.maps[a][i] * src.step[plan.matAxis[a]];
        }
        for (const Run& r : runs) {
            const T* e = reinterpret_cast<const T*>(row + (size_t)r.first * lastStep);
            convertRun(e, out, r.length * cn);
            out += r.length * cn;
        }
        int a = last - 1;
        while (a >= 0 && ++idx[a] == raw.ext[a]) idx[a] = 0, --a;
        if (a < 0) break;
    }
}

/** First element of row r (all axes but the last, row-major) of the slab's output region in dst. */
template <typename T>
T* dstRow(Mat& dst, const FilterPlan& plan, const Slab& slab, size_t r) {
    const int last = plan.dims() - 1;
    uchar* p = dst.data;
    if (last == 0) return reinterpret_cast<T*>(p + (size_t)slab.r0 * dst.step[plan.matAxis[0]]);
    for (int a = last - 1; a >= 0; --a) {
        const int ext = a == 0 ? slab.r1 - slab.r0 : plan.size[a];
        const int i = (int)(r % (size_t)ext);
        r /= (size_t)ext;
        p += (size_t)(i + (a == 0 ? slab.r0 : 0)) * dst.step[plan.matAxis[a]];
    }
    return reinterpret_cast<T*>(p);
}

/** Distance in T between consecutive elements of a dst row. */
template <typename T>
ptrdiff_t dstElementStep(const Mat& dst, const FilterPlan& plan) {
    return (ptrdiff_t)(dst.step[plan.matAxis[plan.dims() - 1]] / sizeof(T));
}

/** Rows per slab: enough elements per slab that the halo recomputation stays small, few enough that
    the work buffers stay small (they are what the memory budget is spent on). Shape-only. */
inline int slabRows(const FilterPlan& plan) {
    size_t slice = 1;
    for (int a = 1; a < plan.dims(); ++a) slice *= (size_t)plan.size[a];
    const size_t target = 17500;
    const int rows = (int)std::max<size_t>(24, (target + slice - 1) / slice);
    return std::min(rows, plan.size[0]);
}

/** Runs slabFn(slab, workspace) over all slabs with the workers' own workspaces. */
template <typename SlabFn>
void runSlabs(const FilterPlan& plan, std::vector<Workspace>& pool, SlabFn&& slabFn) {
    const int rows = slabRows(plan);
    const int nSlabs = (plan.size[0] + rows - 1) / rows;
    const int nWorkers = std::max(1, std::min(getNumThreads(), nSlabs));
    if ((int)pool.size() < nWorkers) pool.resize(nWorkers);
    auto work = [&](const Range& range) {
        for (int w = range.start; w < range.end; ++w) {
            const int s0 = (int)((int64)nSlabs * w / nWorkers), s1 = (int)((int64)nSlabs * (w + 1) / nWorkers);
            for (int s = s0; s < s1; ++s) slabFn(Slab{s * rows, std::min(plan.size[0], (s + 1) * rows)}, pool[w]);
        }
    };
    if (nWorkers == 1)
        work(Range(0, 1));
    else
        parallel_for_(Range(0, nWorkers), work, nWorkers);
}

/** Data type T and work type WT of one depth (work in float for 8-bit data, in double otherwise). */
template <typename T_, typename WT_>
struct DepthTypes {
    typedef T_ T;
    typedef WT_ WT;
};

/** Calls fn(DepthTypes<T, WT>()) for the data depth. */
template <typename Fn>
void dispatchDepth(int depth, Fn&& fn) {
    switch (depth) {
        case CV_8U:
            fn(DepthTypes<uchar, float>());
            break;
        case CV_16U:
            fn(DepthTypes<ushort, double>());
            break;
        case CV_16S:
            fn(DepthTypes<short, double>());
            break;
        case CV_32F:
            fn(DepthTypes<float, double>());
            break;
        case CV_64F:
            fn(DepthTypes<double, double>());
            break;
        default:
            CV_Error_(Error::StsUnsupportedFormat, ("src depth %d is not supported", depth));
    }
}

/** Block shape of the slab's output region grown by `margin` per axis. */
inline std::vector<int> slabShape(const FilterPlan& plan, const Slab& slab, const std::vector<int>& margin) {
    std::vector<int> ext(plan.size);
    ext[0] = slab.r1 - slab.r0;
    for (int a = 0; a < plan.dims(); ++a) ext[a] += 2 * margin[a];
    return ext;
}

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
