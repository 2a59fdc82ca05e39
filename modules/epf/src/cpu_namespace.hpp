// The instruction-set namespace of the filter kernels.
// The standalone build compiles default_filter.cpp twice: as itself for the baseline CPU of the target
// (x86-64: SSE2) and once more with AVX2 enabled (rv_add_cpu_variant in cmake/RvModule.cmake, which
// defines RV_CPU_VARIANT=avx2). The public entry picks the AVX2 build at run time when the CPU has it
// (edge_preserving_filter.cpp). Every function template and inline function the kernels use lives in
// cv::epf::detail::EPF_CPU_NS, an inline namespace, so the two builds never share a symbol: otherwise the
// linker would keep one copy of each (baseline code in the AVX2 path, or AVX2 code on a CPU without it).
// The types that cross from the dispatcher into a kernel (FilterPlan, Workspace) stay outside it.
// Contraction into FMA is off in the AVX2 build, so both builds make the same operations in the same
// order and give bit-identical results.
#ifndef OPENCV_EPF_CPU_NAMESPACE_HPP
#define OPENCV_EPF_CPU_NAMESPACE_HPP

#ifdef RV_CPU_VARIANT
#define EPF_CPU_NS RV_CPU_VARIANT
#else
#define EPF_CPU_NS baseline
#endif

#endif
