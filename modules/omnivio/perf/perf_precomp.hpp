// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_PERF_PRECOMP_HPP
#define OPENCV_OMNIVIO_PERF_PRECOMP_HPP

#include "opencv2/ts.hpp"  // before ts_perf.hpp, which OpenCV's real one needs
#include "opencv2/ts/ts_perf.hpp"
#include "opencv2/omnivio.hpp"
#include "opencv2/omnisim.hpp"  // rendered clips

namespace opencv_test {
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnivio;
using namespace cv::omnisim;
}  // namespace opencv_test

#endif
