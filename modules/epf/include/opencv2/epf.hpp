#ifndef OPENCV_EPF_HPP
#define OPENCV_EPF_HPP

#include "opencv2/epf/edge_preserving_filter.hpp"

/**
@defgroup epf Edge-Preserving Filter

The Edge-Preserving Filter (EPF) of S. Reich, "From low level perception towards high level action"
(thesis, section 2.2.2 and appendix A.1; also Reich, Wörgötter, Dellen, VISAPP 2018) removes small-scale
Gaussian noise and large-scale outliers (salt-and-pepper) while keeping colour edges. It works on a
cv::Mat of any dimension: 1-D sensor signals, images with 1 to CV_CN_MAX channels and n-D volumes,
for the depths CV_8U, CV_16U, CV_16S, CV_32F and CV_64F.

Two modes are provided:
- cv::epf::EPF_MODE_THESIS implements thesis Eq. 2.4-2.10 literally (sliding centred subwindows, mean
  colour, pixelwise and mean distances, edge / noise / neither classification, weight \f$(\tau-\delta)^2\f$).
- cv::epf::EPF_MODE_DEFAULT is our improved filter: robust rank statistics reject outliers before any mean
  is taken, then window statistics shrink each element towards the window means with a weight that
  separates noise from edges by the same threshold \f$\tau\f$. Rectangular windows cost the same per element
  whatever their size (running sums); the filter is multi-threaded and bit-identical for any thread count.

The simplest overload has the signature of cv::ximgproc::edgePreservingFilter, so callers switch by
changing the namespace.
*/

#endif
