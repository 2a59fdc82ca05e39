#ifndef OPENCV_SEC_PERF_PRECOMP_HPP
#define OPENCV_SEC_PERF_PRECOMP_HPP

#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/sec.hpp"

#endif
