// Robust noise estimate for the automatic threshold (opencv2/epf/noise_estimate.hpp): the median absolute
// second difference (Immerkaer's mask generalised to n axes) over sampled positions whose neighbourhood
// holds no impulse and no edge, refined over a few rounds.
#include "filter_plan.hpp"

#include <cfloat>

namespace cv {
namespace epf {

namespace {

const int kMaxSamples = 1 << 12;    // positions per channel: the median of |h| to about 2 %
const double kExcludeFactor = 4.0;  // an element more than 4 sigma off its neighbours' rank 2 is excluded
const double kMadToSigma = 1.0 / 0.6744897501960817;  // sigma of a normal distribution per median |x|
// tau / sqrt(sum sigma_k^2), tuned on the bundled photos (README): one channel wants the noise it admits,
// tau^2 / 4, at the noise variance (alpha 2); colour images (opponent basis, whose colour-difference
// channels are smoother than luminance) a third more
const double kThresholdPerSigma = 2.3, kThresholdPerSigmaGrey = 2.0;
// tau >= this fraction of the data's 10-90 % spread (spreadOf), so that impulses on otherwise noise-free
// data are removed without replacing texture: 0.04 chosen on the tuning photos with impulses only
// (per-element 5 % and 20 %, random-valued 10 %); 0.02 left these 0.3-1.7 dB below the best tau
const double kSpreadFloor = 0.04;
const int kMargin = 2;  // the neighbourhood of every element of the 3^n support

/** Where the samples are taken: the axes of the Mat with at least 2 * kMargin + 1 elements carry the second
    difference ("active"), the other axes are only iterated. */
struct SampleGrid {
    std::vector<int> lo, extent;                 // per Mat axis: first index and count of sample positions
    std::vector<size_t> step;                    // bytes per index along each Mat axis
    std::vector<ptrdiff_t> support, neighbours;  // byte offsets of the 3^n support and of the 3^n - 1 neighbours
    std::vector<double> weight;                  // weight of each support offset (tensor product of 1, -2, 1)
    int activeAxes = 0;
    size_t positions = 0;

    explicit SampleGrid(const Mat& m) {
        std::vector<int> active;
        for (int a = 0; a < m.dims; ++a) {
            step.push_back(m.step[a]);
            const bool act = m.size[a] >= 2 * kMargin + 1;
            lo.push_back(act ? kMargin : 0);
            extent.push_back(act ? m.size[a] - 2 * kMargin : m.size[a]);
            if (act) active.push_back(a);
        }
        activeAxes = (int)active.size();
        positions = 1;
        for (int e : extent) positions *= (size_t)e;
        if (activeAxes == 0) {
            positions = 0;
            return;
        }
        std::vector<int> o(activeAxes, -1);
        for (;;) {
            ptrdiff_t off = 0;
            double w = 1;
            bool centre = true;
            for (int k = 0; k < activeAxes; ++k) {
                off += (ptrdiff_t)o[k] * (ptrdiff_t)step[active[k]];
                w *= o[k] == 0 ? -2.0 : 1.0;
                centre = centre && o[k] == 0;
            }
            support.push_back(off);
            weight.push_back(w);
            if (!centre) neighbours.push_back(off);
            int k = activeAxes - 1;
            while (k >= 0 && ++o[k] > 1) o[k] = -1, --k;
            if (k < 0) break;
        }
    }
    /** Byte offset of sample position i (of `positions`, row-major over the Mat axes). */
    size_t offsetOf(size_t i) const {
        size_t off = 0;
        for (int a = (int)extent.size() - 1; a >= 0; --a) {
            off += (size_t)(lo[a] + (int)(i % (size_t)extent[a])) * step[a];
            i /= (size_t)extent[a];
        }
        return off;
    }
};

/** How far an element stands out of its neighbours: max(x - second largest, second smallest - x). */
template <typename T>
double standOut(const uchar* e, int c, const std::vector<ptrdiff_t>& neighbours) {
    double hi1 = -DBL_MAX, hi2 = -DBL_MAX, lo1 = DBL_MAX, lo2 = DBL_MAX;
    for (ptrdiff_t off : neighbours) {
        const double v = (double)reinterpret_cast<const T*>(e + off)[c];
        if (v > hi1)
            hi2 = hi1, hi1 = v;
        else if (v > hi2)
            hi2 = v;
        if (v < lo1)
            lo2 = lo1, lo1 = v;
        else if (v < lo2)
            lo2 = v;
    }
    if (neighbours.size() < 2) hi2 = hi1, lo2 = lo1;
    const double x = (double)reinterpret_cast<const T*>(e)[c];
    return std::max(x - hi2, lo2 - x);
}

/** Per channel: |h| and the largest standOut over the support of each sampled position, and the values. */
struct Samples {
    std::vector<std::vector<double>> absResponse, standOut, value;
};

template <typename T>
Samples takeSamples(const Mat& m, const SampleGrid& g) {
    const int cn = m.channels();
    Samples s;
    s.absResponse.resize(cn), s.standOut.resize(cn), s.value.resize(cn);
    const size_t count = std::min(g.positions, (size_t)kMaxSamples);
    // golden-ratio sequence: evenly spread positions without aliasing against row lengths
    const double phi = 0.6180339887498949;
    for (size_t i = 0; i < count; ++i) {
        const size_t idx = count == g.positions ? i : (size_t)(std::fmod(0.5 + i * phi, 1.0) * (double)g.positions);
        const uchar* centre = m.data + g.offsetOf(std::min(idx, g.positions - 1));
        for (int c = 0; c < cn; ++c) {
            double h = 0, worst = -DBL_MAX;
            for (size_t k = 0; k < g.support.size(); ++k) {
                const uchar* e = centre + g.support[k];
                h += g.weight[k] * (double)reinterpret_cast<const T*>(e)[c];
                worst = std::max(worst, standOut<T>(e, c, g.neighbours));
            }
            s.absResponse[c].push_back(std::abs(h));
            s.standOut[c].push_back(worst);
            s.value[c].push_back((double)reinterpret_cast<const T*>(centre)[c]);
        }
    }
    return s;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    const size_t k = std::min(v.size() - 1, (size_t)(q * (double)(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + (ptrdiff_t)k, v.end());
    return v[k];
}

/** Rounds of "median |h| over the positions whose support stands out less than kExcludeFactor sigma". */
double sigmaOf(const std::vector<double>& absResponse, const std::vector<double>& standOut, double responseNorm) {
    const size_t minCount = std::max<size_t>(16, absResponse.size() / 20);
    // the first round keeps the half of the positions that stand out least, so that dense impulses cannot
    // inflate the first estimate; the rounds then settle at the fixed point sigma = MAD(h | standOut <= 4 sigma)
    double limit = std::max(0.0, quantile(standOut, 0.5)), sigma = -1;
    std::vector<double> kept;
    for (int round = 0; round < 30; ++round) {
        kept.clear();
        for (size_t i = 0; i < absResponse.size(); ++i)
            if (standOut[i] <= limit) kept.push_back(absResponse[i]);
        if (kept.size() < minCount) break;  // keep the previous round's estimate
        const double next = quantile(kept, 0.5) * kMadToSigma / responseNorm;
        const bool settled = sigma >= 0 && std::abs(next - sigma) <= 1e-3 * sigma;
        sigma = next;
        if (settled) break;
        limit = kExcludeFactor * sigma;
    }
    return std::max(sigma, 0.0);
}

/** 10-90 % quantile range of the values at the half of the positions that stand out least: impulses,
    which would widen it to the full range of the data at high density, are left out. */
double spreadOf(const std::vector<double>& value, const std::vector<double>& standOut) {
    const double limit = quantile(standOut, 0.5);
    std::vector<double> kept;
    for (size_t i = 0; i < value.size(); ++i)
        if (standOut[i] <= limit) kept.push_back(value[i]);
    return quantile(kept, 0.9) - quantile(kept, 0.1);
}

struct NoiseStats {
    std::vector<double> sigma, spread;  // per channel
};

NoiseStats noiseStats(InputArray _src) {
    if (_src.empty()) CV_Error(Error::StsBadArg, "src is empty");
    const Mat src = _src.getMat();
    detail::checkSource(src);
    const SampleGrid g(src);
    const int cn = src.channels();
    NoiseStats st;
    st.sigma.assign(cn, 0.0), st.spread.assign(cn, 0.0);
    if (g.positions == 0) return st;
    Samples s;
    switch (src.depth()) {
        case CV_8U:
            s = takeSamples<uchar>(src, g);
            break;
        case CV_16U:
            s = takeSamples<ushort>(src, g);
            break;
        case CV_16S:
            s = takeSamples<short>(src, g);
            break;
        case CV_32F:
            s = takeSamples<float>(src, g);
            break;
        default:
            s = takeSamples<double>(src, g);
            break;
    }
    const double responseNorm = std::pow(6.0, 0.5 * g.activeAxes);
    for (int c = 0; c < cn; ++c) {
        st.sigma[c] = sigmaOf(s.absResponse[c], s.standOut[c], responseNorm);
        st.spread[c] = spreadOf(s.value[c], s.standOut[c]);
    }
    return st;
}

double euclidean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
}

}  // namespace

std::vector<double> estimateNoiseSigma(InputArray src) { return noiseStats(src).sigma; }

double estimateThreshold(InputArray src) {
    const NoiseStats st = noiseStats(src);
    const double alpha = st.sigma.size() == 1 ? kThresholdPerSigmaGrey : kThresholdPerSigma;
    return std::max(alpha * euclidean(st.sigma), kSpreadFloor * euclidean(st.spread));
}

}  // namespace epf
}  // namespace cv
