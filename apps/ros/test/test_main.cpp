// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "opencv2/ts.hpp"

CV_TEST_MAIN("")
