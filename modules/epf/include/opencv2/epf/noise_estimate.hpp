#ifndef OPENCV_EPF_NOISE_ESTIMATE_HPP
#define OPENCV_EPF_NOISE_ESTIMATE_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace epf {

//! @addtogroup epf
//! @{

/** Pass as the threshold (EdgePreservingParams::threshold or the 4-argument edgePreservingFilter) to let
    the filter pick \f$\tau\f$ from the data: \f$\tau\f$ = estimateThreshold(src), computed on every call. */
enum EpfThreshold { EPF_THRESHOLD_AUTO = -1 };

/** @brief Robust estimate of the standard deviation of additive white noise, per channel.

For every channel, at up to 4096 positions spread evenly over the data: the separable second difference
\f$h = (1,-2,1)^{\otimes n}\f$ over the 3^n neighbourhood (Immerkaer's mask for images; n the number of axes
with at least 5 elements, at most the two innermost ones, so volumes are sampled slice by slice), whose
response to white noise of standard deviation \f$\sigma\f$ has standard deviation \f$6^{n/2}\sigma\f$ and to a
locally linear signal is 0. Impulses and edges are excluded: a position counts only if no element of its
neighbourhood lies more than \f$4\hat\sigma\f$ above the third-largest (or below the third-smallest; second
for 1-D signals) of its own 3^n - 1 neighbours, with \f$\hat\sigma\f$ the estimate of the previous round (the
10 % of the positions that stand out least in the first round; at most 30 rounds, until the estimate
settles). The estimate is \f$\mathrm{median}|h| / (0.6745 \cdot 6^{n/2})\f$ over the counted positions (median
absolute deviation, robust to the remaining edges). For three channels the estimates are then scaled by
\f$k = \sqrt{1.5 (c_1 + c_2) / \sum_k \hat\sigma_k^2}\f$, \f$0.5 \le k \le 1\f$, with \f$c_1, c_2\f$ the same estimate
(squared) of the two colour-difference channels (rows (1,0,-1)/sqrt 2 and (1,-2,1)/sqrt 6): for noise
independent across channels they give the total noise exactly, without the texture the channels share
(k = 1 for channels equal everywhere, e.g. a grey image stored as colour).

@param src data of any dimension and depth the filter accepts (CV_8U, CV_16U, CV_16S, CV_32F, CV_64F), any
number of channels; finite values.
@return one standard deviation per channel, in data units; 0 for constant data or data too small to
estimate (no axis of at least 5 elements).
*/
CV_EXPORTS std::vector<double> estimateNoiseSigma(InputArray src);

/** @brief The threshold \f$\tau\f$ the default mode uses for EPF_THRESHOLD_AUTO.

\f$\tau = \max(\alpha \sqrt{\textstyle\sum_k \hat\sigma_k^2},\ \epsilon\, s)\f$ with \f$\hat\sigma_k\f$ from
estimateNoiseSigma, \f$\alpha\f$ = 2 for one channel, 2.3 for more (tuned on the bundled photos, see the README: the filter admits noise
of total variance \f$\tau^2/4\f$) and the floor \f$\epsilon s\f$, \f$\epsilon = 0.04\f$ of the data's spread
s (Euclidean norm over channels of the 10-90 % quantile range of the values at the half of the sampled
positions that stand out least, so that impulses do not widen it), so that impulses on otherwise
noise-free data are still removed (tuned on the bundled photos with impulse noise only).
*/
CV_EXPORTS double estimateThreshold(InputArray src);

//! @}

}  // namespace epf
}  // namespace cv

#endif
