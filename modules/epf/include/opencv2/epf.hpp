#ifndef OPENCV_EPF_HPP
#define OPENCV_EPF_HPP

#include "opencv2/epf/edge_preserving_filter.hpp"
#include "opencv2/epf/noise_estimate.hpp"

/**
@defgroup epf Edge-Preserving Filter

The Edge-Preserving Filter (EPF) of S. Reich, "From low level perception towards high level action"
(thesis, section 2.2.2 and appendix A.1; also Reich, Wörgötter, Dellen, VISAPP 2018) removes small-scale
Gaussian noise and large-scale outliers (salt-and-pepper) while keeping colour edges. It works on a
cv::Mat of any dimension: 1-D sensor signals, images with 1 to CV_CN_MAX channels and n-D volumes,
for the depths CV_8U, CV_16U, CV_16S, CV_32F and CV_64F. The threshold can be estimated from the data
(cv::epf::EPF_THRESHOLD_AUTO, cv::epf::estimateNoiseSigma, cv::epf::estimateThreshold).

Two modes are provided:
- cv::epf::EPF_MODE_THESIS implements thesis Eq. 2.4-2.10 literally (sliding centred subwindows, mean
  colour, pixelwise and mean distances, edge / noise / neither classification, weight \f$(\tau-\delta)^2\f$).
- cv::epf::EPF_MODE_DEFAULT is our improved filter. With \f$\nu=\tau^2/4\f$ the noise variance that
  \f$\tau\f$ admits over the n channels:
  1. impulses, two passes: a value with fewer than two neighbours (of its 3^n - 1) within
     impulseFactor \f$\cdot\tau\f$ on one side is replaced by the neighbours' median (the end of a
     one-pixel line is kept; an element whose channels all stand out together is removed unless
     keepSpecks; the other channels of an element with a strong impulse are tested at half the
     threshold); the second pass needs one close neighbour (three of six for 1-D signals);
  2. pre-smoothing \f$\psi\f$ (thesis 2.2.2 step b);
  3. for three channels \f$y=R\psi\f$ with the orthonormal opponent-colour matrix R (luminance, two colour
     differences), R = I otherwise;
  4. per window c: means \f$m_{ck}\f$, variances \f$v_{ck}\f$ of y, total \f$s_c=\sum_k v_{ck}\f$, Wiener gain
     \f$a_{ck}=\max(0, v_{ck}-\nu/n)/v_{ck}\f$, trust \f$w_c=(\nu/(s_c+\nu))^p\f$ (p = trustExponent);
  5. \f$z_{qk}=\sum_c w_c\,(a_{ck}(Rx_q)_k+(1-a_{ck})m_{ck})/\sum_c w_c\f$ over the windows covering q,
     output \f$R^T z_q\f$ (\f$x_q\f$ where no window is trusted, e.g. \f$\tau=0\f$).
  Rectangular windows cost the same per element whatever their size (running sums); the filter is
  multi-threaded and bit-identical for any thread count.

The simplest overload has the signature of cv::ximgproc::edgePreservingFilter, so callers switch by
changing the namespace.
*/

#endif
