// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_TEST_PRECOMP_HPP
#define OPENCV_OMNIVO_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/omnivo.hpp"
#include <opencv2/calib3d.hpp>

namespace opencv_test {
/** Rotation matrix of a rotation vector (Rodrigues), shared by the estimator and EKF tests. */
inline cv::Matx33d rotationFromVector(const cv::Vec3d& w) {
    cv::Matx33d R;
    cv::Rodrigues(w, R);
    return R;
}
}  // namespace opencv_test

#endif
