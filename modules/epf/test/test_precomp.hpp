#ifndef OPENCV_EPF_TEST_PRECOMP_HPP
#define OPENCV_EPF_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/epf.hpp"

#endif
