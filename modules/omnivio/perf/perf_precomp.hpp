// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_PERF_PRECOMP_HPP
#define OPENCV_OMNIVO_PERF_PRECOMP_HPP

#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/omnivo.hpp"

#endif
