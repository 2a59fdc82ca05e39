// Public entry points of cv::epf: argument checks, in-place handling, mode dispatch, the Algorithm.
#include "filter_stages.hpp"

#include <mutex>

namespace cv {
namespace epf {

namespace {

/** The default mode in the best build of its kernels for this CPU (cpu_namespace.hpp). */
void filterDefaultForCpu(const Mat& src, Mat& dst, const detail::FilterPlan& plan,
                         std::vector<detail::Workspace>& pool) {
#ifdef RV_HAVE_CPU_VARIANT_AVX2
    if (checkHardwareSupport(CV_CPU_AVX2)) return detail::avx2::filterDefault(src, dst, plan, pool);
#endif
    detail::baseline::filterDefault(src, dst, plan, pool);
}

bool overlaps(const Mat& a, const Mat& b) { return a.datastart < b.dataend && b.datastart < a.dataend; }

void run(InputArray _src, OutputArray _dst, const EdgePreservingParams& params, std::vector<detail::Workspace>& pool) {
    if (_src.empty()) CV_Error(Error::StsBadArg, "src is empty");
    Mat src = _src.getMat();
    detail::checkParams(params);
    detail::checkSource(src);
    EdgePreservingParams resolved = params;
    if (params.threshold == EPF_THRESHOLD_AUTO) resolved.threshold = estimateThreshold(src);
    detail::FilterPlan plan = detail::makeFilterPlan(src, resolved);
    detail::adaptToImpulseDensity(plan, src);
    _dst.create(src.dims, src.size.p, src.type());
    Mat dst = _dst.getMat();
    if (overlaps(src, dst)) src = src.clone();  // in-place: every output reads a neighbourhood of inputs
    if (plan.mode == EPF_MODE_THESIS)
        detail::filterThesis(src, dst, plan, pool);
    else
        filterDefaultForCpu(src, dst, plan, pool);
}

/** True if src has at most one axis longer than 1: a 1-D signal, as makeFilterPlan counts axes. */
bool isSignal(const Mat& src) {
    int longAxes = 0;
    for (int k = 0; k < src.dims; ++k) longAxes += src.size[k] > 1;
    return longAxes <= 1;
}

/** The plain API's parameters: the EdgePreservingParams defaults, and for 1-D signals the impulse factor
    and trust exponent that suit sampled signals (Table 2.2 in the README); images keep the defaults. */
EdgePreservingParams paramsFor(const Mat& src, int d, double threshold) {
    EdgePreservingParams p;
    p.windowSize.assign(1, d);
    p.threshold = threshold;
    if (isSignal(src)) {
        p.impulseFactor = kSignalImpulseFactor;
        p.trustExponent = kSignalTrustExponent;
    }
    return p;
}

class EdgePreservingFilterImpl CV_FINAL : public EdgePreservingFilter {
public:
    explicit EdgePreservingFilterImpl(const EdgePreservingParams& p) { setParams(p); }
    void apply(InputArray src, OutputArray dst) CV_OVERRIDE { run(src, dst, params_, pool_); }
    void setParams(const EdgePreservingParams& p) CV_OVERRIDE {
        detail::checkParams(p);
        params_ = p;
    }
    EdgePreservingParams getParams() const CV_OVERRIDE { return params_; }
    size_t bufferBytes() const CV_OVERRIDE {
        size_t n = 0;
        for (const detail::Workspace& w : pool_) n += w.bytes();
        return n;
    }
    String getDefaultName() const CV_OVERRIDE { return "epf.EdgePreservingFilter"; }

private:
    EdgePreservingParams params_;
    std::vector<detail::Workspace> pool_;
};

}  // namespace

void edgePreservingFilter(InputArray src, OutputArray dst, const EdgePreservingParams& params) {
    // Fresh work buffers on every call cost more than the filtering for small images (page faults on
    // first touch), so the free function keeps one set for the next call; a concurrent call (another
    // user thread) gets its own. Sets above kMaxCachedBytes are released after the call.
    static std::mutex cacheMutex;
    static std::vector<detail::Workspace> cache;
    const size_t kMaxCachedBytes = size_t(64) << 20;
    std::unique_lock<std::mutex> lock(cacheMutex, std::try_to_lock);
    if (!lock.owns_lock()) {
        std::vector<detail::Workspace> pool;
        run(src, dst, params, pool);
        return;
    }
    try {
        run(src, dst, params, cache);
    } catch (...) {
        cache.clear();
        throw;
    }
    size_t bytes = 0;
    for (const detail::Workspace& w : cache) bytes += w.bytes();
    if (bytes > kMaxCachedBytes) cache.clear();
}

void edgePreservingFilter(InputArray src, OutputArray dst, int d, double threshold) {
    edgePreservingFilter(src, dst, paramsFor(src.getMat(), d, threshold));
}

void edgePreservingFilter1D(InputArray src, OutputArray dst, int d, double threshold) {
    if (src.empty()) CV_Error(Error::StsBadArg, "src is empty");
    const Mat s = src.getMat();
    if (s.dims > 2 || (s.rows != 1 && s.cols != 1))
        CV_Error_(Error::StsBadArg,
                  ("src must be a 1-D signal (1 x n or n x 1, or a std::vector), got %d dims of %d x %d", s.dims,
                   s.rows, s.cols));
    edgePreservingFilter(src, dst, paramsFor(s, d, threshold));
}

Ptr<EdgePreservingFilter> createEdgePreservingFilter(const EdgePreservingParams& params) {
    return makePtr<EdgePreservingFilterImpl>(params);
}

}  // namespace epf
}  // namespace cv
