// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "perf_precomp.hpp"

CV_PERF_TEST_MAIN(omnicam)
