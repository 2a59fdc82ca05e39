// Entry points of the two modes (default_filter.cpp, thesis_filter.cpp), called by the public API.
#ifndef OPENCV_EPF_FILTER_STAGES_HPP
#define OPENCV_EPF_FILTER_STAGES_HPP

#include "slab_driver.hpp"

namespace cv {
namespace epf {
namespace detail {

/** src and dst must not overlap; dst has the size and type of src; plan from makeFilterPlan(src). */
void filterDefault(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool);
void filterThesis(const Mat& src, Mat& dst, const FilterPlan& plan, std::vector<Workspace>& pool);

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
