// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_TEST_PRECOMP_HPP
#define OPENCV_OMNICAM_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "robovision/test/cv_error.hpp"
#include "opencv2/omnicam.hpp"
#include <opencv2/calib3d.hpp>

namespace opencv_test {
using rv::test::throwsCvErrorNaming;
using namespace cv::omnicam;
}  // namespace opencv_test

#endif
