#ifndef OPENCV_EPF_PRECOMP_HPP
#define OPENCV_EPF_PRECOMP_HPP

#include "opencv2/epf.hpp"
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#endif
