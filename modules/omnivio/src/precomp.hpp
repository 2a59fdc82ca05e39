// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_PRECOMP_HPP
#define OPENCV_OMNIVIO_PRECOMP_HPP

#include "opencv2/omnivio.hpp"
#include "opencv2/omnieval/detail/text_lines.hpp"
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
namespace omnivio {
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
namespace detail {

/** True if every component of v is finite. */
inline bool isFinite(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
