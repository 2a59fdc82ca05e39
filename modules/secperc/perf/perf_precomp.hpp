#ifndef OPENCV_SECPERC_PERF_PRECOMP_HPP
#define OPENCV_SECPERC_PERF_PRECOMP_HPP

#include "opencv2/ts.hpp"  // before ts_perf.hpp, which OpenCV's real one needs
#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/secperc.hpp"

#endif
