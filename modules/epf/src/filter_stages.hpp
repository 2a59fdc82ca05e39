// Entry points of the two modes (default_filter.cpp, thesis_filter.cpp), called by the public API.
// Included after the kernel headers, which open the instruction-set namespace (inline) first.
#ifndef OPENCV_EPF_FILTER_STAGES_HPP
#define OPENCV_EPF_FILTER_STAGES_HPP

#include "slab_driver.hpp"

namespace cv {
namespace epf {
namespace detail {

/** src and dst must not overlap; dst has the size and type of src; plan from makeFilterPlan(src).
    The baseline build of each mode; default_filter.cpp also has an AVX2 build (cpu_namespace.hpp). */
namespace baseline {
void filterDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool);
void filterThesis(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool);
}  // namespace baseline
namespace avx2 {
void filterDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool);
}  // namespace avx2

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
