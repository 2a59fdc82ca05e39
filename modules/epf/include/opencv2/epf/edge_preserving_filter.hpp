#ifndef OPENCV_EPF_EDGE_PRESERVING_FILTER_HPP
#define OPENCV_EPF_EDGE_PRESERVING_FILTER_HPP

#include <opencv2/core.hpp>
#include <climits>
#include <vector>

namespace cv {
namespace epf {

//! @addtogroup epf
//! @{

/** Which equations the filter implements. */
enum EpfMode {
    /** Our improved filter (see @ref epf and README): outliers found by rank statistics of the immediate
        neighbourhood (EdgePreservingParams::impulseFactor) and replaced by its median, then each element
        is moved towards the means of the windows covering it by a Wiener (LMMSE) gain per channel, in an
        opponent-colour basis for three channels, each window weighted by how far its spread stays below
        the noise \f$\tau\f$ admits (\f$\sigma_\tau=\tau/2\f$). Equations: README, "The two modes". */
    EPF_MODE_DEFAULT = 0,
    /** Thesis Eq. 2.4-2.10 exactly: for every element a centred subwindow \f$\Psi\f$ of the pre-smoothed
        data, its mean \f$\psi_m\f$ (2.5), distances \f$\delta_{r,s}=|\psi_{r,s}-\psi_m|\f$ (2.6) and mean
        distance \f$\delta_m\f$ (2.7). If \f$\delta_m>\tau\f$ the window holds an edge and changes nothing;
        otherwise every element with \f$\delta_{r,s}>\tau\f$ that is not on the window border is noise and
        receives \f$\Theta\mathrel{+}=(\tau-\delta_{r,s})^2\psi_m\f$, \f$\Omega\mathrel{+}=(\tau-\delta_{r,s})^2\f$
        (2.9, 2.10); "neither" elements receive nothing. \f$\Omega\f$ starts at one and \f$\Theta\f$ at the
        input, so the result \f$\Theta/\Omega\f$ keeps every element that no window judged noise. */
    EPF_MODE_THESIS = 1
};

/** Shape of the subwindow (thesis 2.2.2: rectangular, disc-shaped and Gaussian-shaped were tried). */
enum EpfWindowShape {
    EPF_WINDOW_RECT = 0,     //!< all elements of the k x l (x ...) box, equal weight
    EPF_WINDOW_DISC = 1,     //!< elements inside the ellipsoid inscribed in the box, equal weight
    EPF_WINDOW_GAUSSIAN = 2  //!< the box, weighted by a Gaussian with sigma = size / 4 per axis
};

/** All parameters of the filter. Defaults follow the thesis where it gives one. */
struct CV_EXPORTS_W_SIMPLE EdgePreservingParams {
    /** The defaults below (members in declaration order). Written as a constructor, not as member
        initialisers, because OpenCV 4.6's Python binding parser cannot read the latter. */
    CV_WRAP EdgePreservingParams()
        : mode(EPF_MODE_DEFAULT),
          windowSize(1, 9),
          threshold(20.0),
          smoothingKernel(5),
          smoothingSigma(0.3),
          borderType(BORDER_REFLECT_101),
          windowShape(EPF_WINDOW_RECT),
          impulseFactor(3.0),
          trustExponent(1),
          distanceNorm(NORM_L2),
          keepSpecks(false) {}
    /** EPF_MODE_DEFAULT or EPF_MODE_THESIS. */
    CV_PROP_RW int mode;
    /** Subwindow size per dimension of the data (outermost first, e.g. {rows, cols} for an image, {n} for
        a 1-D signal of n samples stored as 1 x n or n x 1), or one value used for every dimension.
        Sizes must be odd (centred windows), at least 1, and not larger than the data along that axis;
        their product at most kMaxWindowElements. */
    CV_PROP_RW std::vector<int> windowSize;
    /** Threshold \f$\tau\f$ between noise and a colour edge, in the units of the data (e.g. 0..255 for
        CV_8U), applied to Euclidean distances over all channels of an element. EPF_MODE_DEFAULT reads it
        as the noise it admits: total noise variance \f$\nu=\tau^2/4\f$ over the channels (e.g. tau 20 for
        Gaussian noise of sigma of about 6 per channel of a colour image). Must be finite and >= 0, or
        EPF_THRESHOLD_AUTO (-1): then \f$\tau\f$ = estimateThreshold(src), from a robust noise estimate. */
    CV_PROP_RW double threshold;
    /** Gaussian pre-smoothing of the data the window statistics are computed on (thesis 2.2.2, step b):
        kernel size (odd, 1 = off, at most kMaxSmoothingKernel) and sigma. Thesis heuristic: 5 and 0.3. */
    CV_PROP_RW int smoothingKernel;
    CV_PROP_RW double smoothingSigma;
    /** Border handling: BORDER_REFLECT_101 (default, thesis Fig. 2.5 mirrored borders), BORDER_REFLECT,
        BORDER_REPLICATE or BORDER_WRAP (periodic). */
    CV_PROP_RW int borderType;
    /** EpfWindowShape. */
    CV_PROP_RW int windowShape;
    /** EPF_MODE_DEFAULT only: a value is an impulse (salt-and-pepper outlier) when it lies more than
        impulseFactor * threshold above the second-largest (or below the second-smallest) value of its
        neighbours in the same channel (third-largest / third-smallest in a second pass over 1-D signals)
        (see keepSpecks for elements whose channels all stand out together).
        Impulses are far outside the noise that threshold describes, and a factor of 3 keeps fine
        texture peaks. 0 disables the impulse stage. */
    CV_PROP_RW double impulseFactor;
    /** EPF_MODE_DEFAULT only: exponent p of the trust in a window, \f$w_c = (\nu / (s_c + \nu))^p\f$ with
        \f$s_c\f$ the window's total variance and \f$\nu = \tau^2/4\f$ (see @ref epf). Larger p lets the
        flattest windows covering an element dominate, which suits piecewise-constant signals (1-D steps:
        measured in the README); 1 is best on natural images. Integer from 1 to 8. */
    CV_PROP_RW int trustExponent;
    /** Distance between elements: NORM_L2 (Euclidean over channels, default), NORM_L1 or NORM_INF.
        EPF_MODE_DEFAULT measures window spread as a variance and supports NORM_L2 only. */
    CV_PROP_RW int distanceNorm;
    /** EPF_MODE_DEFAULT only: keep an outlier whose element has every channel standing out to the same side
        (an isolated bright or dark speck of the scene, e.g. a star). Off by default: such elements are also
        what whole-pixel impulses (dead and hot pixels, white and black specks) look like. Lines, corners and
        structures of two or more elements are kept either way. No effect on one-channel data. */
    CV_PROP_RW bool keepSpecks;
};

/** Limits of the filter (issue #17), checked before anything is allocated; past one the call raises
cv::Exception (StsBadArg) naming the limit and the value. Largest input: elements x channels of src (the
kernels index the data with int). */
const int64 kMaxFilterElements = INT_MAX;
/** Largest subwindow: the product of the window sizes over the axes (its offsets are listed once; each
element visits them all, so 2^20 is already about 10^6 operations per element). */
const int64 kMaxWindowElements = int64(1) << 20;
/** Largest EdgePreservingParams::smoothingKernel (its taps are allocated; the thesis uses 5). */
const int kMaxSmoothingKernel = 1025;

/** EdgePreservingParams::impulseFactor that edgePreservingFilter(src, dst, d, threshold) and
edgePreservingFilter1D use for 1-D signals (at most one axis of src longer than 1): the threshold that
smooths Gaussian noise (tau of 30-60 at sigma 10) would put 3 tau above the impulses of a signal of range
100; 1.5 wins the Gaussian + salt-and-pepper cells of thesis Table 2.2 (README). */
const double kSignalImpulseFactor = 1.5;
/** EdgePreservingParams::trustExponent that the plain API uses for 1-D signals: sampled signals are often
piecewise smooth, where the flattest windows should dominate (4 wins the Gaussian cells of the alternating
line and the sawtooth in Table 2.2; 1 stays best on images). */
const int kSignalTrustExponent = 4;

/** @brief Edge-preserving filter with the signature of cv::ximgproc::edgePreservingFilter.

@param src input of any dimension (see @ref epf), depth CV_8U, CV_16U, CV_16S, CV_32F or CV_64F, any
number of channels; may be a ROI; may be the same Mat as dst (in-place).
@param dst output of the size and type of src.
@param d window diameter, odd, >= 1 (used along every dimension).
@param threshold \f$\tau\f$ in data units, >= 0, or EPF_THRESHOLD_AUTO (estimated from src, see
estimateThreshold).

Uses EPF_MODE_DEFAULT and the other defaults of EdgePreservingParams, except for 1-D signals (src with at
most one axis longer than 1, any number of channels): there impulseFactor is kSignalImpulseFactor and
trustExponent kSignalTrustExponent. Float input must be finite:
NaN or Inf raise cv::Exception (StsBadArg) naming `src`.
*/
CV_EXPORTS_W void edgePreservingFilter(InputArray src, OutputArray dst, int d, double threshold);

/** @overload Full parameter set. */
CV_EXPORTS_W void edgePreservingFilter(InputArray src, OutputArray dst, const EdgePreservingParams& params);

/** @overload 1-D signal as std::vector<float> or std::vector<double> (or a 1 x n / n x 1 Mat), filtered
with the 1-D defaults of the plain API (kSignalImpulseFactor, kSignalTrustExponent). */
CV_EXPORTS_W void edgePreservingFilter1D(InputArray src, OutputArray dst, int d, double threshold);

/** @brief The filter as a cv::Algorithm that keeps its work buffers between calls (video streams).

@code
Ptr<epf::EdgePreservingFilter> f = epf::createEdgePreservingFilter(params);
for (;;) { cap >> frame; f->apply(frame, out); }
@endcode
*/
class CV_EXPORTS_W EdgePreservingFilter : public Algorithm {
public:
    /** Filters src into dst (see edgePreservingFilter). */
    CV_WRAP virtual void apply(InputArray src, OutputArray dst) = 0;
    /** Replaces the parameters (validated as in createEdgePreservingFilter()). */
    CV_WRAP virtual void setParams(const EdgePreservingParams& params) = 0;
    /** The current parameters. */
    CV_WRAP virtual EdgePreservingParams getParams() const = 0;
    /** Bytes of work memory held between calls. */
    CV_WRAP virtual size_t bufferBytes() const = 0;
};

/** Creates the filter; parameters are validated here and again against each input in apply(). */
CV_EXPORTS_W Ptr<EdgePreservingFilter> createEdgePreservingFilter(
    const EdgePreservingParams& params = EdgePreservingParams());

//! @}

}  // namespace epf
}  // namespace cv

#endif
