// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Inverse-compositional affine Lucas-Kanade refinement of tracks against a reference template (internal to
// FeatureTracker). Baker & Matthews, "Lucas-Kanade 20 Years On" (IJCV 2004), section 3.2, with an additive
// brightness offset as a 7th parameter.
#ifndef OPENCV_OMNIVIO_AFFINE_PATCH_REFINER_HPP
#define OPENCV_OMNIVIO_AFFINE_PATCH_REFINER_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnivio {
namespace detail {

/** Keeps one reference template per slot (the patch around a track in its anchor frame, with the steepest-descent
images and the inverse Hessian computed once at anchoring) and refines the track's position in later frames by
aligning the template with an affine warp at full resolution. Chained frame-to-frame flow adds its error at every
frame; aligning against a fixed template does not, and the affine warp follows the rotation and scale of the omni
image's flow field that bias a translation-only window. All buffers are sized once in configure(). */
class AffinePatchRefiner {
public:
    struct Params {
        int halfWindow = 10;          // template is (2 h + 1)^2 pixels
        int maxIterations = 4;        // Gauss-Newton iterations per frame
        float maxDeformation = 0.4f;  // re-anchor when a singular value of the warp leaves [1/(1+x), 1+x]
        float maxError = 12.f;        // mean absolute grey residual above which the alignment is not trusted
        float maxShift = 1.f;         // pixels; larger moves away from the coarse estimate are not trusted
        double deformationPrior = 1;  // damping of the deformation, relative to a patch's own mean gradient energy
    };
    enum Outcome { REFINED, REFINED_REANCHOR, FAILED };

    /** Sizes the slot pool (maxSlots tracks) and the template buffers; frees all slots. */
    void configure(const Params& params, int maxSlots);
    /** A free slot, or -1 if none is left. */
    int acquire();
    void release(int slot);
    void releaseAll();
    /** Takes the template around pixel in image (CV_8UC1); pixels where validMask (CV_8UC1, same size, may be
        empty) is zero do not count. False (slot left unanchored) if the patch leaves the image or lacks texture. */
    bool anchor(int slot, const Mat& image, const Mat& validMask, const Point2f& pixel);
    bool anchored(int slot) const { return slots_[slot].anchored; }
    /** Aligns the slot's template with image, starting at the coarse position pixel and the last warp. On
        REFINED / REFINED_REANCHOR pixel is the refined position (REFINED_REANCHOR: the warp is too deformed, the
        caller should anchor again there); on FAILED pixel is unchanged. */
    Outcome refine(int slot, const Mat& image, Point2f& pixel, int& iterations);

private:
    enum { NPARAM = 7 };
    struct Slot {
        bool used = false, anchored = false;
        float a[4] = {1, 0, 0, 1};  // warp matrix (row-major 2x2): template offset u -> image a u + t
        Point2f offset;             // feature position minus the integer anchor pixel, in the anchor frame
        float bias = 0;             // brightness offset of the current frame against the template
        Matx<double, NPARAM, NPARAM> hessianInverse;
    };
    float* templ(int slot) { return &templates_[size_t(slot) * pixels_]; }
    float* steepest(int slot) { return &steepest_[size_t(slot) * pixels_ * NPARAM]; }
    bool sampleResiduals(const Mat& image, const Slot& s, float tx, float ty, const float* t);

    Params params_;
    int used_ = 0, pixels_ = 0;             // template pixels, and that rounded up to a multiple of the SIMD lanes
    std::vector<float> offsetU_, offsetV_;  // template pixel offsets from the anchor pixel
    std::vector<Slot> slots_;
    std::vector<int> free_;
    std::vector<float> templates_, steepest_;  // per slot: pixels_ values, NPARAM x pixels_ weighted SD images
    std::vector<float> residual_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
