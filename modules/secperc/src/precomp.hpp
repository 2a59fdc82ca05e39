#ifndef OPENCV_SECPERC_PRECOMP_HPP
#define OPENCV_SECPERC_PRECOMP_HPP

#include "opencv2/secperc.hpp"
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#endif
