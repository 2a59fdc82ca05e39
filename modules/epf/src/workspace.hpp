// Work memory of the filter: grow-only buffers per worker, kept by the Algorithm between calls.
// Plain storage, shared by every instruction-set build of the kernels (see cpu_namespace.hpp).
#ifndef OPENCV_EPF_WORKSPACE_HPP
#define OPENCV_EPF_WORKSPACE_HPP

#include "precomp.hpp"

#include <memory>

namespace cv {
namespace epf {
namespace detail {

/** Grows-only storage for blocks (kept by the Algorithm between calls). */
template <typename WT>
struct Buffer {
    std::unique_ptr<WT[]> data;
    size_t size = 0;
    /** At least n values, uninitialised (every stage writes its whole block before reading it). The old
        contents are dead whenever a new block is placed here, so growth frees first and allocates exactly
        n (no doubling: the buffers are the filter's whole memory cost). */
    WT* reserve(size_t n) {
        if (size < n) {
            data.reset();
            data.reset(new WT[n]);
            size = n;
        }
        return data.get();
    }
    size_t bytes() const { return size * sizeof(WT); }
};

/** Work buffers of one worker, in the work type of the call. */
template <typename WT>
struct WorkBuffers {
    Buffer<WT> raw, x, p, q, f;  // f: the thesis mode's mean distances
    // The default mode's impulse results of the worker's last slab, still in p (first pass) and x (second):
    // that slab's output rows ended at carriedUpTo (-1: nothing kept) and it had carriedRows of them. The
    // next slab starting there takes over the rows the two share (see impulseSteps in default_filter.cpp).
    int carriedUpTo = -1, carriedRows = 0;
    size_t bytes() const { return raw.bytes() + x.bytes() + p.bytes() + q.bytes() + f.bytes(); }
};

struct Workspace {
    WorkBuffers<float> f32;
    WorkBuffers<double> f64;
    template <typename WT>
    WorkBuffers<WT>& get();
    size_t bytes() const { return f32.bytes() + f64.bytes(); }
};
template <>
inline WorkBuffers<float>& Workspace::get<float>() {
    return f32;
}
template <>
inline WorkBuffers<double>& Workspace::get<double>() {
    return f64;
}

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
