// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_TEST_PRECOMP_HPP
#define OPENCV_OMNIVO_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/omnivo.hpp"
#include <opencv2/calib3d.hpp>

#endif
