// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_PERF_PRECOMP_HPP
#define OPENCV_OMNICAM_PERF_PRECOMP_HPP

#include "opencv2/ts.hpp"  // before ts_perf.hpp, which OpenCV's real one needs
#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/omnicam.hpp"

namespace opencv_test {
using namespace cv::omnicam;
}  // namespace opencv_test

#endif
