// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_MULTIFOV_INTRINSICS_HPP
#define OPENCV_OMNIDATA_MULTIFOV_INTRINSICS_HPP

#include "opencv2/omnicam/polynomial_camera.hpp"
#include <string>

namespace cv {
namespace omnidata {

//! @addtogroup omnidata
//! @{

/** @brief Reads the omni `info/intrinsics.txt` of the Multi-FoV data set (Zhang et al., ICRA 2016), the layout
public readers such as mdso's MultiFovReader use: plain numbers, `width height`, then the five coefficients
a0..a4 of the direct polynomial (OCamCalib's "ss", a1 = 0 in practice), then the centre `cx cy` (column, row).
There is no affine part (c, d, e) = (1, 0, 0) and no inverse polynomial in the file: it is fitted to 0.04 px
(omnicam::PolynomialCamera::fitInversePolynomialAuto). `#` comments and blank lines are skipped.
Throws StsBadArg for a missing file and StsParseError naming the file, line and entry for a wrong count of
numbers, a non-number, a non-positive or fractional size, a0 = 0 or a centre outside the image. */
CV_EXPORTS omnicam::PolynomialCamera readMultiFovIntrinsics(const std::string& path);

/** @brief Tells the two layouts of an `intrinsics.txt` apart: true for the Multi-FoV layout above (its first
line of numbers is `width height`), false for an OCamCalib `calib_results.txt` layout (its first line is the
count of coefficients followed by them), which omni_sim wrote before issue #16. Throws like
readMultiFovIntrinsics() for a missing or empty file. */
CV_EXPORTS bool isMultiFovIntrinsics(const std::string& path);

/** @brief Writes `camera` in that layout. Throws StsBadArg naming the entry if the model does not fit it: more
than five polynomial coefficients (fewer are padded with zeros) or an affine part other than (1, 0, 0). */
CV_EXPORTS void writeMultiFovIntrinsics(const std::string& path, const omnicam::PolynomialCamera& camera);

//! @}

}  // namespace omnidata
}  // namespace cv

#endif
