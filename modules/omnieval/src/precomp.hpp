// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_PRECOMP_HPP
#define OPENCV_OMNIEVAL_PRECOMP_HPP

#include "opencv2/omnieval.hpp"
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

#endif
