// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_PRECOMP_HPP
#define OPENCV_OMNICAM_PRECOMP_HPP

#include "opencv2/omnicam.hpp"
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utils/filesystem.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace omnicam {
namespace detail {

/** Jacobian of v / |v| with respect to v. */
inline Matx33d normalizationJacobian(const Vec3d& v) {
    const double n = norm(v);
    const Vec3d b = v / n;
    return (Matx33d::eye() - b * b.t()) * (1.0 / n);
}

/** Horner evaluation of c0 + c1 x + ... and its derivative. */
inline double polyval(const std::vector<double>& c, double x, double* derivative = nullptr) {
    double value = 0, slope = 0;
    for (size_t i = c.size(); i-- > 0;) {
        slope = slope * x + value;
        value = value * x + c[i];
    }
    if (derivative) *derivative = slope;
    return value;
}

}  // namespace detail
}  // namespace omnicam
}  // namespace cv

#endif
