// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_TEST_PRECOMP_HPP
#define OPENCV_OMNIDATA_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "robovision/test/cv_error.hpp"
#include "opencv2/omnidata.hpp"
#include "opencv2/omnisim.hpp"

namespace opencv_test {
using rv::test::throwsCvErrorNaming;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;
}  // namespace opencv_test

#endif
