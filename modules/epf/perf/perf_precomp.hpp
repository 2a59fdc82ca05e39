#ifndef OPENCV_EPF_PERF_PRECOMP_HPP
#define OPENCV_EPF_PERF_PRECOMP_HPP

// opencv2/ts.hpp first: OpenCV's real ts_perf.hpp cannot be included before it ("perf has not been declared")
#include "opencv2/ts.hpp"
#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/epf.hpp"

#endif
