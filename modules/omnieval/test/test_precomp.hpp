// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_TEST_PRECOMP_HPP
#define OPENCV_OMNIEVAL_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "robovision/test/cv_error.hpp"
#include "opencv2/omnieval.hpp"
#include <opencv2/calib3d.hpp>  // Rodrigues, for test rotations

namespace opencv_test {
using rv::test::throwsCvErrorNaming;
using namespace cv::omnieval;
}  // namespace opencv_test

#endif
