// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_TEST_PRECOMP_HPP
#define OPENCV_OMNIVIO_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/omnieval.hpp"  // trajectory errors of the end-to-end runs
#include "opencv2/omnivio.hpp"
#include "opencv2/omnisim.hpp"  // the tests render and fly what the estimator sees
#include <opencv2/calib3d.hpp>
#include "robovision/test/cv_error.hpp"
#include <functional>
#include <string>

namespace opencv_test {
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnivio;
using namespace cv::omnisim;
/** Rotation matrix of a rotation vector (Rodrigues), shared by the estimator and EKF tests. */
inline cv::Matx33d rotationFromVector(const cv::Vec3d& w) {
    cv::Matx33d R;
    cv::Rodrigues(w, R);
    return R;
}

using rv::test::cvErrorMessage;
using rv::test::throwsCvErrorNaming;
}  // namespace opencv_test

#endif
