// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Inverse-compositional affine Lucas-Kanade refinement of tracks (internal to FeatureTracker).
#include "precomp.hpp"
#include "affine_patch_refiner.hpp"
#include <opencv2/core/hal/intrin.hpp>
#include <cstring>

namespace cv {
namespace omnivio {
namespace detail {

namespace {

const int LANES = 8;  // template rows are padded to a multiple of this so the dot products vectorise

// Sum of a[k] * b[k] over n (a multiple of LANES) with LANES partial sums: the compiler turns the inner loop into
// SIMD without -ffast-math (no reassociation of one long sum).
float dotPadded(const float* a, const float* b, int n) {
    float acc[LANES] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int k = 0; k < n; k += LANES)
        for (int l = 0; l < LANES; ++l) acc[l] += a[k + l] * b[k + l];
    float s = 0;
    for (int l = 0; l < LANES; ++l) s += acc[l];
    return s;
}

// out[j] = dotPadded(a + j * stride, b, n) for j < Count, with b read once: the same per-lane sums in the same
// order (lanes 0-3 and 4-7 of dotPadded as two 4-lane vectors), so the results are bit-identical.
template <int Count>
void dotsPadded(const float* a, size_t stride, const float* b, int n, double* out) {
#if CV_SIMD128
    v_float32x4 lo[Count], hi[Count];
    for (int j = 0; j < Count; ++j) lo[j] = hi[j] = v_setzero_f32();
    for (int k = 0; k < n; k += LANES) {
        const v_float32x4 b0 = v_load(b + k), b1 = v_load(b + k + 4);
        for (int j = 0; j < Count; ++j) {
            lo[j] += v_load(a + j * stride + k) * b0;
            hi[j] += v_load(a + j * stride + k + 4) * b1;
        }
    }
    for (int j = 0; j < Count; ++j) {
        float acc[LANES];
        v_store(acc, lo[j]);
        v_store(acc + 4, hi[j]);
        float s = 0;
        for (int l = 0; l < LANES; ++l) s += acc[l];
        out[j] = s;
    }
#else
    for (int j = 0; j < Count; ++j) out[j] = dotPadded(a + j * stride, b, n);
#endif
}

// The two bytes at p (a pixel and its right neighbour) as one little-endian value.
inline ushort pairAt(const uchar* p) {
    ushort v;
    std::memcpy(&v, p, 2);
    return v;
}

// Minimum mean squared gradient (grey levels^2 per pixel^2, smallest eigenvalue of the translation block of the
// Hessian over the valid pixels) for a template to be worth anchoring; flat patches give ill-conditioned warps.
const double MIN_TEXTURE = 1.0;

// Pixels; the iterations stop when the feature point moves less than this (a tenth of the accuracy sought;
// 1e-3 px doubled the iterations on the rendered flights without a measurable gain).
const float CONVERGED_SHIFT = 0.01f;

}  // namespace

void AffinePatchRefiner::configure(const Params& params, int maxSlots) {
    params_ = params;
    const int h = params.halfWindow;
    // Template pixel offsets as lists, so warping them vectorises. (Using only a checkerboard half of them, at half
    // the cost, lost a third of the accuracy on the rendered flights: the sharp-edged textures alias.)
    offsetU_.clear();
    offsetV_.clear();
    for (int v = -h; v <= h; ++v)
        for (int u = -h; u <= h; ++u) offsetU_.push_back(float(u)), offsetV_.push_back(float(v));
    used_ = int(offsetU_.size());
    pixels_ = (used_ + LANES - 1) / LANES * LANES;
    offsetU_.resize(size_t(pixels_), 0.f);
    offsetV_.resize(size_t(pixels_), 0.f);
    slots_.assign(size_t(maxSlots), Slot());
    templates_.assign(size_t(maxSlots) * pixels_, 0.f);
    steepest_.assign(size_t(maxSlots) * pixels_ * NPARAM, 0.f);
    residual_.assign(size_t(pixels_), 0.f);
    free_.clear();
    free_.reserve(size_t(maxSlots));
    for (int i = maxSlots - 1; i >= 0; --i) free_.push_back(i);
}

int AffinePatchRefiner::acquire() {
    if (free_.empty()) return -1;
    const int slot = free_.back();
    free_.pop_back();
    slots_[slot].used = true;
    slots_[slot].anchored = false;
    return slot;
}

void AffinePatchRefiner::release(int slot) {
    if (slot < 0 || !slots_[slot].used) return;
    slots_[slot].used = slots_[slot].anchored = false;
    free_.push_back(slot);
}

void AffinePatchRefiner::releaseAll() {
    for (int i = int(slots_.size()) - 1; i >= 0; --i) release(i);
}

bool AffinePatchRefiner::anchor(int slot, const Mat& image, const Mat& validMask, const Point2f& pixel) {
    Slot& s = slots_[slot];
    s.anchored = false;
    const int h = params_.halfWindow, cx = cvRound(pixel.x), cy = cvRound(pixel.y);
    if (!(cx - h - 1 >= 0 && cy - h - 1 >= 0 && cx + h + 1 < image.cols && cy + h + 1 < image.rows)) return false;
    float* T = templ(slot);
    float* sd = steepest(slot);
    std::fill(T, T + pixels_, 0.f);
    std::fill(sd, sd + size_t(pixels_) * NPARAM, 0.f);  // the padding stays zero
    int valid = 0;
    for (int k = 0; k < used_; ++k) {
        const int u = int(offsetU_[k]), v = int(offsetV_[k]), x = cx + u, y = cy + v;
        // A pixel counts if it and its four neighbours (used by the gradient) are valid: the mirror border
        // does not move with the scene and would pull the warp towards zero motion.
        if (!validMask.empty() &&
            !(validMask.at<uchar>(y, x) && validMask.at<uchar>(y, x - 1) && validMask.at<uchar>(y, x + 1) &&
              validMask.at<uchar>(y - 1, x) && validMask.at<uchar>(y + 1, x)))
            continue;
        ++valid;
        const uchar* row = image.ptr<uchar>(y);
        const float gx = 0.5f * (float(row[x + 1]) - float(row[x - 1]));
        const float gy = 0.5f * (float(image.at<uchar>(y + 1, x)) - float(image.at<uchar>(y - 1, x)));
        T[k] = float(row[x]);
        // Steepest-descent images of the warp x' = (1 + p0) u + p2 v + p4, y' = p1 u + (1 + p3) v + p5 and of the
        // brightness offset p6 (Baker & Matthews 2004, eq. 36 with the offset appended).
        sd[0 * pixels_ + k] = gx * float(u);
        sd[1 * pixels_ + k] = gy * float(u);
        sd[2 * pixels_ + k] = gx * float(v);
        sd[3 * pixels_ + k] = gy * float(v);
        sd[4 * pixels_ + k] = gx;
        sd[5 * pixels_ + k] = gy;
        sd[6 * pixels_ + k] = 1.f;  // also the pixel's weight (0 for masked pixels)
    }
    if (2 * valid < used_) return false;
    Matx<double, NPARAM, NPARAM> H;
    for (int i = 0; i < NPARAM; ++i)
        for (int j = i; j < NPARAM; ++j)
            H(i, j) = H(j, i) = dotPadded(sd + size_t(i) * pixels_, sd + size_t(j) * pixels_, pixels_);
    const double txx = H(4, 4), txy = H(4, 5), tyy = H(5, 5);
    const double minEig = 0.5 * (txx + tyy - std::sqrt((txx - tyy) * (txx - tyy) + 4 * txy * txy));
    if (!(minEig >= MIN_TEXTURE * valid)) return false;
    // Damping of the four deformation parameters (a prior pulling them towards the current warp at every
    // iteration): on the common patches with one corner or edge (aperture problem) some of them are not observable
    // and would wander off and drag the position with them. Scaled like the Hessian of a patch with the mean
    // squared gradient of this one. Measured (README): 0 gives the least rotation bias but noisier tracks on the
    // flights; 2 holds the warp back so much that some of the rotation bias returns; 1 is the compromise.
    const double meanSquaredGradient = (txx + tyy) / (2 * valid);
    double moment = 0;  // sum of u^2 over the valid pixels (the same for v on a symmetric patch)
    for (int k = 0; k < used_; ++k) moment += double(sd[6 * pixels_ + k]) * double(offsetU_[k]) * double(offsetU_[k]);
    for (int j = 0; j < 4; ++j) H(j, j) += params_.deformationPrior * meanSquaredGradient * moment;
    bool inverted = false;
    s.hessianInverse = H.inv(DECOMP_CHOLESKY, &inverted);
    if (!inverted) return false;
    s.a[0] = 1, s.a[1] = 0, s.a[2] = 0, s.a[3] = 1;
    s.offset = pixel - Point2f(float(cx), float(cy));
    s.bias = 0;
    s.anchored = true;
    return true;
}

bool AffinePatchRefiner::sampleResiduals(const Mat& image, const Slot& s, float tx, float ty, const float* T) {
    const int h = params_.halfWindow;
    const float* a = s.a;
    // The warped square is a parallelogram: inside the image (with the bilinear neighbour) iff its corners are.
    const float maxX = float(image.cols - 1) - 1e-3f, maxY = float(image.rows - 1) - 1e-3f;
    for (int cu = -1; cu <= 1; cu += 2)
        for (int cv_ = -1; cv_ <= 1; cv_ += 2) {
            const float x = a[0] * cu * h + a[1] * cv_ * h + tx, y = a[2] * cu * h + a[3] * cv_ * h + ty;
            if (!(x >= 0 && y >= 0 && x < maxX && y < maxY)) return false;  // also rejects NaN
        }
    // Bilinear interpolation: the warped positions, their integer parts and weights, the blend and the residual in
    // SIMD; only the gathers of the neighbours are scalar, two bytes (a pixel and its right neighbour) per load.
    const int n = used_;  // a local: stores through the float buffers could alias the member
    const uchar* data = image.data;
    const int step = int(image.step[0]);
    const float* U = offsetU_.data();
    const float* V = offsetV_.data();
    float* r = residual_.data();
    const float a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], bias = s.bias;
    int k = 0;
#if CV_SIMD128
    const v_float32x4 va0 = v_setall_f32(a0), va1 = v_setall_f32(a1), va2 = v_setall_f32(a2), va3 = v_setall_f32(a3);
    const v_float32x4 vtx = v_setall_f32(tx), vty = v_setall_f32(ty), vbias = v_setall_f32(bias);
    const v_int32x4 vstep = v_setall_s32(step);
    const v_uint16x8 lowByte = v_setall_u16(0xff);
    int index[4];
    for (; k + 4 <= n; k += 4) {
        const v_float32x4 u = v_load(U + k), v = v_load(V + k);
        const v_float32x4 x = va0 * u + va1 * v + vtx, y = va2 * u + va3 * v + vty;
        const v_int32x4 x0 = v_trunc(x), y0 = v_trunc(y);  // truncation = floor: inside the image, so >= 0
        const v_float32x4 fx = x - v_cvt_f32(x0), fy = y - v_cvt_f32(y0);
        v_store(index, y0 * vstep + x0);
        // Top pairs (pixel, right neighbour) of the four samples, then the bottom pairs, inserted into the vector
        // one by one: written to a stack buffer and loaded as one vector they stall on the store forwarding.
        const v_uint16x8 pairs(pairAt(data + index[0]), pairAt(data + index[1]), pairAt(data + index[2]),
                               pairAt(data + index[3]), pairAt(data + index[0] + step), pairAt(data + index[1] + step),
                               pairAt(data + index[2] + step), pairAt(data + index[3] + step));
        v_uint32x4 p00, p10, p01, p11;
        v_expand(pairs & lowByte, p00, p10);  // little endian: the low byte is the left pixel
        v_expand(pairs >> 8, p01, p11);
        const v_float32x4 f00 = v_cvt_f32(v_reinterpret_as_s32(p00)), f01 = v_cvt_f32(v_reinterpret_as_s32(p01));
        const v_float32x4 f10 = v_cvt_f32(v_reinterpret_as_s32(p10)), f11 = v_cvt_f32(v_reinterpret_as_s32(p11));
        const v_float32x4 top = f00 + fx * (f01 - f00), bottom = f10 + fx * (f11 - f10);
        v_store(r + k, top + fy * (bottom - top) - v_load(T + k) - vbias);
    }
#endif
    for (; k < n; ++k) {  // the same arithmetic, one sample at a time
        const float x = a0 * U[k] + a1 * V[k] + tx, y = a2 * U[k] + a3 * V[k] + ty;
        const int x0 = int(x), y0 = int(y);
        const float fx = x - float(x0), fy = y - float(y0);
        const uchar* p = data + y0 * step + x0;
        const float top = float(p[0]) + fx * (float(p[1]) - float(p[0]));
        const float bottom = float(p[step]) + fx * (float(p[step + 1]) - float(p[step]));
        r[k] = top + fy * (bottom - top) - T[k] - bias;
    }
    return true;
}

AffinePatchRefiner::Outcome AffinePatchRefiner::refine(int slot, const Mat& image, Point2f& pixel, int& iterations) {
    Slot& s = slots_[slot];
    if (!s.anchored) return FAILED;
    const Slot saved = s;
    const float* T = templ(slot);
    const float* sd = steepest(slot);
    // Start at the coarse position with the last warp: t such that a * offset + t = pixel.
    float tx = pixel.x - (s.a[0] * s.offset.x + s.a[1] * s.offset.y);
    float ty = pixel.y - (s.a[2] * s.offset.x + s.a[3] * s.offset.y);
    bool sampled = false;
    for (int it = 0; it < params_.maxIterations; ++it) {
        ++iterations;
        if (!sampleResiduals(image, s, tx, ty, T)) {
            s = saved;
            return FAILED;
        }
        sampled = true;
        Vec<double, NPARAM> b;
        dotsPadded<NPARAM>(sd, size_t(pixels_), residual_.data(), pixels_, b.val);
        const Vec<double, NPARAM> d = s.hessianInverse * b;
        s.bias += float(d[6]);
        // Inverse composition W <- W o W(d)^-1 (Baker & Matthews 2004, eq. 32).
        const double b00 = 1 + d[0], b01 = d[2], b10 = d[1], b11 = 1 + d[3];
        const double det = b00 * b11 - b01 * b10;
        if (!(std::fabs(det) > 1e-6)) {
            s = saved;
            return FAILED;
        }
        const double i00 = b11 / det, i01 = -b01 / det, i10 = -b10 / det, i11 = b00 / det;
        const double ctx = -(i00 * d[4] + i01 * d[5]), cty = -(i10 * d[4] + i11 * d[5]);
        const double a0 = s.a[0], a1 = s.a[1], a2 = s.a[2], a3 = s.a[3];
        s.a[0] = float(a0 * i00 + a1 * i10);
        s.a[1] = float(a0 * i01 + a1 * i11);
        s.a[2] = float(a2 * i00 + a3 * i10);
        s.a[3] = float(a2 * i01 + a3 * i11);
        const float ntx = float(a0 * ctx + a1 * cty + tx), nty = float(a2 * ctx + a3 * cty + ty);
        // Movement of the feature point itself (not of the patch corners) decides convergence.
        const float mx = (s.a[0] - float(a0)) * s.offset.x + (s.a[1] - float(a1)) * s.offset.y + ntx - tx;
        const float my = (s.a[2] - float(a2)) * s.offset.x + (s.a[3] - float(a3)) * s.offset.y + nty - ty;
        tx = ntx, ty = nty;
        if (mx * mx + my * my < CONVERGED_SHIFT * CONVERGED_SHIFT) break;
    }
    if (!sampled) return FAILED;
    // Mean absolute residual over the valid template pixels (residuals of the last sampling, before its update).
    const float* w = sd + size_t(6) * pixels_;
    float absSum = 0, count = 0;
    for (int k = 0; k < pixels_; ++k) {
        absSum += w[k] * std::fabs(residual_[k]);
        count += w[k];
    }
    const Point2f refined(s.a[0] * s.offset.x + s.a[1] * s.offset.y + tx,
                          s.a[2] * s.offset.x + s.a[3] * s.offset.y + ty);
    const Point2f moved = refined - pixel;
    if (!(absSum <= params_.maxError * count) || !(moved.dot(moved) <= params_.maxShift * params_.maxShift)) {
        s = saved;
        return FAILED;
    }
    pixel = refined;
    // Singular values of the 2x2 warp: rotation is harmless, scale and shear distort the template.
    const Matx22f A(s.a[0], s.a[1], s.a[2], s.a[3]);
    const float e = A(0, 0) * A(0, 0) + A(0, 1) * A(0, 1) + A(1, 0) * A(1, 0) + A(1, 1) * A(1, 1);
    const float det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    const float root = std::sqrt(std::max(e * e - 4 * det * det, 0.f));
    const float sMax = std::sqrt(0.5f * (e + root)), sMin = std::sqrt(std::max(0.5f * (e - root), 0.f));
    const float limit = 1 + params_.maxDeformation;
    return (sMax > limit || sMin * limit < 1) ? REFINED_REANCHOR : REFINED;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
