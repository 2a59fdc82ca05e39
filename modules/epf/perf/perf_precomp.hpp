#ifndef OPENCV_EPF_PERF_PRECOMP_HPP
#define OPENCV_EPF_PERF_PRECOMP_HPP

#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/epf.hpp"

#endif
