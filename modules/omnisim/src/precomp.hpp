// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_PRECOMP_HPP
#define OPENCV_OMNISIM_PRECOMP_HPP

#include "opencv2/omnisim.hpp"
#include "opencv2/omnieval/rotation.hpp"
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
namespace omnisim {
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
}  // namespace omnisim
}  // namespace cv

#endif
