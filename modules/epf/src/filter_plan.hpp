// The validated, resolved description of one filter call: which axes the data has, window radii and
// weights per axis, pre-smoothing taps, border rule. Built once per call (or per size change in the
// Algorithm) by makeFilterPlan(), which is also where every parameter is checked.
#ifndef OPENCV_EPF_FILTER_PLAN_HPP
#define OPENCV_EPF_FILTER_PLAN_HPP

#include "precomp.hpp"

namespace cv {
namespace epf {
namespace detail {

/** One offset of a non-separable window mask (disc), in window coordinates centred at 0. */
struct MaskTap {
    std::vector<int> offset;
    double weight;
    bool onBorder;  //!< element of the window border (thesis: never smoothed when judged noise)
};

struct FilterPlan {
    int mode = EPF_MODE_DEFAULT;
    int depth = CV_8U;
    int cn = 1;
    int borderType = BORDER_REFLECT_101;
    int windowShape = EPF_WINDOW_RECT;
    int distanceNorm = NORM_L2;
    double threshold = 0;
    double impulseThreshold = 0;  //!< impulseFactor * threshold (default mode; 0 = no impulse stage)
    int trustExponent = 1;        //!< default mode: exponent of the window trust
    bool keepSpecks = false;      //!< default mode: keep elements whose channels all stand out the same way

    // Effective axes: the axes of the Mat with more than one element (at least one axis is kept).
    std::vector<int> size;           //!< extent per effective axis, outermost first
    std::vector<int> matAxis;        //!< which Mat axis each effective axis is
    std::vector<int> windowRadius;   //!< (window size - 1) / 2 per effective axis
    std::vector<int> impulseRadius;  //!< radius of the outlier neighbourhood per axis (default mode)
    int impulsePasses = 2;           //!< the second pass, on the first one's result, removes impulses that had
                                     //!< impulse neighbours (dense impulses, clusters)
    int firstPassNeeds = 2;          //!< close neighbours the first pass needs: 2, or 3 where impulses are
                                     //!< common (adaptToImpulseDensity; then the second pass needs 3 too)
    int secondPassNeeds = 1;         //!< close neighbours the second pass needs: 1 (what the first pass left
                                     //!< isolated; 2 would shorten every line end by one more element), 3 for
                                     //!< 1-D signals (clusters of three next to clean edges)
    std::vector<int> smoothRadius;   //!< radius of the Gaussian pre-smoothing per axis (0 = none)

    std::vector<double> smoothTaps;               //!< 1-D Gaussian taps (2*r+1), shared by all axes
    std::vector<std::vector<double>> windowTaps;  //!< separable window weights per axis (rect, gaussian)
    std::vector<MaskTap> mask;                    //!< all window taps (every shape), for non-separable use
    bool separable = true;

    int dims() const { return (int)size.size(); }
    /** Halo each stage chain needs around the output along axis a. */
    int halo(int a) const;
};

/** Validates params against src and resolves them. Throws cv::Exception naming the bad parameter. */
FilterPlan makeFilterPlan(const Mat& src, const EdgePreservingParams& params);

/** Default mode: share of the values of src (sampled at up to 4096 positions) that the first impulse
    pass takes for impulses (impulse_density.cpp); 0 without an impulse stage or neighbours. */
double impulseShare(const Mat& src, const FilterPlan& plan);

/** Default mode, images and volumes: both impulse passes need three close neighbours when impulses are common in src
    (impulseShare above 2 %): clusters of impulses then pass the two-neighbour test. Data with few or no
    impulses keep the plan unchanged, so one-element lines and their ends survive there. */
void adaptToImpulseDensity(FilterPlan& plan, const Mat& src);

/** Values the impulse stage settled one at a time rather than by whole vectors (images: row tails, the
    line-end test of a value with one close neighbour, keepSpecks), summed over every call in the process
    (impulse_density.cpp). Read by the test that noise-like input stays on the vector path. */
unsigned long long scalarImpulseTests();
/** Adds n to scalarImpulseTests (once per call of the impulse stage, not per value). */
void countScalarImpulseTests(size_t n);

/** Validates params that do not depend on the data (used by createEdgePreservingFilter). */
void checkParams(const EdgePreservingParams& params);

/** Validates the data itself: not empty, a supported depth, finite (float depths). Throws cv::Exception
    naming `src`. */
void checkSource(const Mat& src);

}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
