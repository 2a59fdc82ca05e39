#include "filter_plan.hpp"

#include <sstream>

namespace cv {
namespace epf {
namespace detail {

namespace {

std::string str(const std::vector<int>& v) {
    std::ostringstream s;
    s << "{";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << "}";
    return s.str();
}

bool supportedBorder(int b) {
    return b == BORDER_REFLECT_101 || b == BORDER_REFLECT || b == BORDER_REPLICATE || b == BORDER_WRAP;
}

/** Window sizes per effective axis from the user's list (one value, one per effective axis, or one per Mat axis). */
std::vector<int> windowPerAxis(const Mat& src, const std::vector<int>& matAxis, const std::vector<int>& ws) {
    const int n = (int)matAxis.size();
    if (ws.size() == 1) return std::vector<int>(n, ws[0]);
    if ((int)ws.size() == n) return ws;
    if ((int)ws.size() == src.dims) {
        std::vector<int> out;
        for (int k = 0; k < src.dims; ++k) {
            const bool effective = std::find(matAxis.begin(), matAxis.end(), k) != matAxis.end();
            if (effective)
                out.push_back(ws[k]);
            else if (ws[k] != 1)
                CV_Error_(Error::StsBadArg, ("windowSize[%d]=%d but the data has a single element along axis %d; "
                                             "use 1 there",
                                             k, ws[k], k));
        }
        if (out.empty()) out.push_back(1);
        return out;
    }
    CV_Error_(Error::StsBadArg, ("windowSize has %d entries; give 1, %d (one per non-singleton axis) or %d (one per "
                                 "Mat axis)",
                                 (int)ws.size(), n, src.dims));
}

std::vector<double> gaussianTaps(int ksize, double sigma) {
    std::vector<double> taps(ksize);
    const int r = ksize / 2;
    double sum = 0;
    for (int i = 0; i < ksize; ++i) sum += taps[i] = std::exp(-0.5 * (i - r) * (i - r) / (sigma * sigma));
    for (double& t : taps) t /= sum;
    return taps;
}

/** Window weights: separable taps for rect and gaussian, and the full mask for every shape. */
void buildWindow(FilterPlan& p) {
    const int n = p.dims();
    p.windowTaps.assign(n, {});
    for (int a = 0; a < n; ++a) {
        const int r = p.windowRadius[a];
        if (p.windowShape == EPF_WINDOW_GAUSSIAN && r > 0)
            p.windowTaps[a] = gaussianTaps(2 * r + 1, (2 * r + 1) / 4.0);
        else
            p.windowTaps[a].assign(2 * r + 1, 1.0);
    }
    p.separable = p.windowShape != EPF_WINDOW_DISC;
    p.mask.clear();
    std::vector<int> off(n);
    for (int a = 0; a < n; ++a) off[a] = -p.windowRadius[a];
    auto inside = [&](const std::vector<int>& o) {
        if (p.windowShape != EPF_WINDOW_DISC) {
            for (int a = 0; a < n; ++a)
                if (std::abs(o[a]) > p.windowRadius[a]) return false;
            return true;
        }
        double q = 0;  // ellipsoid inscribed in the box; radius + 0.5 keeps the axis ends like a digital disc
        for (int a = 0; a < n; ++a) {
            const double r = p.windowRadius[a] + 0.5;
            q += (o[a] / r) * (o[a] / r);
        }
        return q <= 1.0;
    };
    for (;;) {
        if (inside(off)) {
            MaskTap t;
            t.offset = off;
            t.weight = 1;
            for (int a = 0; a < n; ++a) t.weight *= p.windowTaps[a][off[a] + p.windowRadius[a]];
            t.onBorder = false;
            for (int a = 0; a < n && !t.onBorder; ++a) {
                if (p.windowRadius[a] == 0) continue;
                std::vector<int> o2 = off;
                o2[a] += 1;
                const bool outPlus = !inside(o2);
                o2[a] -= 2;
                t.onBorder = outPlus || !inside(o2);
            }
            p.mask.push_back(t);
        }
        int a = n - 1;
        while (a >= 0 && ++off[a] > p.windowRadius[a]) off[a] = -p.windowRadius[a], --a;
        if (a < 0) break;
    }
}

}  // namespace

int FilterPlan::halo(int a) const {
    const int stages = smoothRadius[a] + 2 * windowRadius[a];
    return mode == EPF_MODE_DEFAULT ? stages + 2 * impulsePasses * impulseRadius[a] : stages;  // see removeImpulses
}

void checkParams(const EdgePreservingParams& params) {
    if (params.mode != EPF_MODE_DEFAULT && params.mode != EPF_MODE_THESIS)
        CV_Error_(Error::StsBadArg, ("mode=%d: use EPF_MODE_DEFAULT (0) or EPF_MODE_THESIS (1)", params.mode));
    if (params.windowSize.empty()) CV_Error(Error::StsBadArg, "windowSize is empty");
    for (size_t k = 0; k < params.windowSize.size(); ++k) {
        const int w = params.windowSize[k];
        if (w < 1) CV_Error_(Error::StsBadArg, ("windowSize[%d]=%d must be >= 1", (int)k, w));
        if (w % 2 == 0)
            CV_Error_(Error::StsBadArg,
                      ("windowSize[%d]=%d must be odd: windows are centred on the element", (int)k, w));
    }
    if (!std::isfinite(params.threshold) || (params.threshold < 0 && params.threshold != EPF_THRESHOLD_AUTO))
        CV_Error_(Error::StsBadArg,
                  ("threshold=%g must be finite and >= 0, or EPF_THRESHOLD_AUTO (-1)", params.threshold));
    if (!std::isfinite(params.impulseFactor) || params.impulseFactor < 0)
        CV_Error_(Error::StsBadArg,
                  ("impulseFactor=%g must be finite and >= 0 (0 = no impulse stage)", params.impulseFactor));
    if (params.trustExponent < 1 || params.trustExponent > 8)
        CV_Error_(Error::StsBadArg, ("trustExponent=%d must be an integer from 1 to 8", params.trustExponent));
    if (params.smoothingKernel < 1 || params.smoothingKernel % 2 == 0)
        CV_Error_(Error::StsBadArg,
                  ("smoothingKernel=%d must be odd and >= 1 (1 = no pre-smoothing)", params.smoothingKernel));
    if (params.smoothingKernel > kMaxSmoothingKernel)
        CV_Error_(Error::StsBadArg, ("smoothingKernel=%d exceeds the limit kMaxSmoothingKernel=%d",
                                     params.smoothingKernel, kMaxSmoothingKernel));
    if (params.smoothingKernel > 1 && !(std::isfinite(params.smoothingSigma) && params.smoothingSigma > 0))
        CV_Error_(Error::StsBadArg, ("smoothingSigma=%g must be finite and > 0", params.smoothingSigma));
    if (!supportedBorder(params.borderType))
        CV_Error_(Error::StsBadArg, ("borderType=%d: use BORDER_REFLECT_101, BORDER_REFLECT, BORDER_REPLICATE or "
                                     "BORDER_WRAP",
                                     params.borderType));
    if (params.windowShape < EPF_WINDOW_RECT || params.windowShape > EPF_WINDOW_GAUSSIAN)
        CV_Error_(Error::StsBadArg,
                  ("windowShape=%d: use EPF_WINDOW_RECT, EPF_WINDOW_DISC or EPF_WINDOW_GAUSSIAN", params.windowShape));
    if (params.distanceNorm != NORM_L2 && params.distanceNorm != NORM_L1 && params.distanceNorm != NORM_INF)
        CV_Error_(Error::StsBadArg, ("distanceNorm=%d: use NORM_L2, NORM_L1 or NORM_INF", params.distanceNorm));
    if (params.mode == EPF_MODE_DEFAULT && params.distanceNorm != NORM_L2)
        CV_Error_(Error::StsBadArg, ("distanceNorm=%d: EPF_MODE_DEFAULT measures window spread as a variance and "
                                     "supports NORM_L2 only (use EPF_MODE_THESIS for L1/INF)",
                                     params.distanceNorm));
}

void checkSource(const Mat& src) {
    if (src.empty()) CV_Error(Error::StsBadArg, "src is empty");
    const int64 elements = (int64)src.total() * src.channels();
    if (elements > kMaxFilterElements)
        CV_Error_(Error::StsBadArg, ("src has %lld elements x channels, more than the limit kMaxFilterElements=%lld",
                                     (long long)elements, (long long)kMaxFilterElements));
    const int depth = src.depth();
    if (depth != CV_8U && depth != CV_16U && depth != CV_16S && depth != CV_32F && depth != CV_64F)
        CV_Error_(Error::StsUnsupportedFormat,
                  ("src depth %s is not supported: use CV_8U, CV_16U, CV_16S, CV_32F or CV_64F",
                   typeToString(src.type()).c_str()));
    if (depth != CV_32F && depth != CV_64F) return;
    const Mat dense = src.isContinuous() ? src : src.clone();
    const Mat flat(1, (int)(dense.total() * dense.channels()), dense.depth(), dense.data);
    if (!checkRange(flat, true))
        CV_Error(Error::StsBadArg,
                 "src contains NaN or Inf: the filter needs finite values "
                 "(replace them first, e.g. with cv::patchNaNs)");
}

FilterPlan makeFilterPlan(const Mat& src, const EdgePreservingParams& params) {
    checkSource(src);
    const int depth = src.depth();
    checkParams(params);
    CV_Assert(params.threshold >= 0);  // EPF_THRESHOLD_AUTO is resolved by the caller (edge_preserving_filter.cpp)

    FilterPlan p;
    p.mode = params.mode;
    p.depth = depth;
    p.cn = src.channels();
    p.borderType = params.borderType;
    p.windowShape = params.windowShape;
    p.distanceNorm = params.distanceNorm;
    p.threshold = params.threshold;
    p.impulseThreshold = params.impulseFactor * params.threshold;
    p.trustExponent = params.trustExponent;
    p.keepSpecks = params.keepSpecks;
    for (int k = 0; k < src.dims; ++k)
        if (src.size[k] > 1) p.matAxis.push_back(k), p.size.push_back(src.size[k]);
    if (p.size.empty()) p.matAxis.push_back(src.dims - 1), p.size.push_back(1);

    const std::vector<int> ws = windowPerAxis(src, p.matAxis, params.windowSize);
    const int n = p.dims();
    for (int a = 0; a < n; ++a) {
        if (ws[a] > p.size[a])
            CV_Error_(Error::StsBadArg,
                      ("windowSize %s: %d exceeds the data size %d along axis %d (data size %s)",
                       str(params.windowSize).c_str(), ws[a], p.size[a], p.matAxis[a], str(p.size).c_str()));
        p.windowRadius.push_back(ws[a] / 2);
        // Outliers are judged against the 3^n - 1 neighbours; a 1-D signal gets 3 on each side, so that two
        // adjacent outliers and a step edge are still told apart by the second-largest neighbour.
        const int ir = n == 1 ? 3 : 1;
        p.impulseRadius.push_back(std::min(ir, std::max(0, p.size[a] - 1)));
    }
    int64 windowElements = 1;
    for (int a = 0; a < n; ++a) windowElements = std::min(windowElements * ws[a], kMaxWindowElements + 1);
    if (windowElements > kMaxWindowElements)
        CV_Error_(Error::StsBadArg, ("windowSize %s: the window has more than kMaxWindowElements=%lld elements",
                                     str(params.windowSize).c_str(), (long long)kMaxWindowElements));
    p.impulsePasses = 2;
    p.secondPassNeeds = n == 1 ? 3 : 1;
    p.smoothTaps = params.smoothingKernel > 1 ? gaussianTaps(params.smoothingKernel, params.smoothingSigma)
                                              : std::vector<double>(1, 1.0);
    // Outer taps below 1e-9 of the centre change no result beyond rounding (the thesis default, 5 px with
    // sigma 0.3, has outer taps of 2e-10): dropping them saves two passes' worth of work.
    while (p.smoothTaps.size() > 1 && p.smoothTaps.front() < 1e-9 * p.smoothTaps[p.smoothTaps.size() / 2]) {
        p.smoothTaps.erase(p.smoothTaps.begin());
        p.smoothTaps.pop_back();
    }
    p.smoothRadius.assign(n, (int)p.smoothTaps.size() / 2);
    buildWindow(p);
    return p;
}

}  // namespace detail
}  // namespace epf
}  // namespace cv
