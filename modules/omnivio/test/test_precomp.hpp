// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_TEST_PRECOMP_HPP
#define OPENCV_OMNIVO_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/omnivo.hpp"
#include <opencv2/calib3d.hpp>
#include <functional>
#include <string>

namespace opencv_test {
/** Rotation matrix of a rotation vector (Rodrigues), shared by the estimator and EKF tests. */
inline cv::Matx33d rotationFromVector(const cv::Vec3d& w) {
    cv::Matx33d R;
    cv::Rodrigues(w, R);
    return R;
}

/** Expects fn to throw a cv::Exception whose message contains needle (the parameter it names). */
inline void expectThrowNaming(const std::function<void()>& fn, const std::string& needle) {
    try {
        fn();
        ADD_FAILURE() << "no exception, expected one naming '" << needle << "'";
    } catch (const cv::Exception& e) {
        EXPECT_NE(e.err.find(needle), std::string::npos) << e.err;
    }
}
}  // namespace opencv_test

#endif
