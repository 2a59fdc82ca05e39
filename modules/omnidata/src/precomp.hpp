// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_PRECOMP_HPP
#define OPENCV_OMNIDATA_PRECOMP_HPP

#include "opencv2/omnidata.hpp"
#include "opencv2/omnieval/detail/text_lines.hpp"
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/core/utils/filesystem.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace omnidata {
using namespace cv::omnicam;
using namespace cv::omnieval;
namespace detail = cv::omnieval::detail;  // the shared text-line reader
}  // namespace omnidata
}  // namespace cv

#endif
