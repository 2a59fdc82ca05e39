// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "test_precomp.hpp"

CV_TEST_MAIN("")
