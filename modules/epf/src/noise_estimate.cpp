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
// an element stands out unless this many of its neighbours come close (impulse pairs stand out as well)
const int kCloseNeighbours = 3;
// the first round keeps this share of the positions, those that stand out least: at 20 % impulses only
// 0.8^9 = 13 % of the 3 x 3 supports are free of impulses, so half would let impulses set the start
const double kFirstRoundShare = 0.1;
const double kMinSharedTextureFactor = 0.5;  // sharedTextureFactor removes at most half of the estimate
// the second difference runs over at most this many (the innermost) axes: a 3 x 3 x 3 support is free of
// impulses at 20 % impulses in 0.8^27 = 0.2 % of the positions only, a 3 x 3 one in 13 %
const int kMaxActiveAxes = 2;

/** Where the samples are taken: the (at most kMaxActiveAxes innermost) axes of the Mat with at least
    2 * kMargin + 1 elements carry the second difference ("active"), the other axes are only iterated. */
struct SampleGrid {
    std::vector<int> lo, extent;                 // per Mat axis: first index and count of sample positions
    std::vector<size_t> step;                    // bytes per index along each Mat axis
    std::vector<ptrdiff_t> support, neighbours;  // byte offsets of the 3^n support and of the 3^n - 1 neighbours
    std::vector<double> weight;                  // weight of each support offset (tensor product of 1, -2, 1)
    int activeAxes = 0;
    size_t positions = 0;

    explicit SampleGrid(const Mat& m) {
        std::vector<int> active;
        lo.assign(m.dims, 0), extent.assign(m.dims, 0);
        for (int a = m.dims - 1; a >= 0; --a) {
            const bool act = m.size[a] >= 2 * kMargin + 1 && (int)active.size() < kMaxActiveAxes;
            lo[a] = act ? kMargin : 0;
            extent[a] = act ? m.size[a] - 2 * kMargin : m.size[a];
            if (act) active.insert(active.begin(), a);
        }
        for (int a = 0; a < m.dims; ++a) step.push_back(m.step[a]);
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

/** Inserts v into the kCloseNeighbours largest values seen so far (top[0] the largest), without branches. */
inline void keepLargest(double* top, double v) {
    for (int r = 0; r < kCloseNeighbours; ++r) {
        const double t = top[r];
        top[r] = std::max(t, v);
        v = std::min(t, v);
    }
}

/** How far an element stands out of its neighbours: max(x - rank-th largest, rank-th smallest - x), rank
    kCloseNeighbours (a pair of impulses of one kind, frequent at 20 % impulses, stands out as well) or 2
    for 1-D signals, which have two neighbours. */
template <typename T>
double standOut(const uchar* e, int c, const std::vector<ptrdiff_t>& neighbours) {
    const int rank = std::min<int>(kCloseNeighbours, (int)neighbours.size());
    double hi[kCloseNeighbours], lo[kCloseNeighbours];  // largest values and negated smallest values
    std::fill(hi, hi + kCloseNeighbours, -DBL_MAX), std::fill(lo, lo + kCloseNeighbours, -DBL_MAX);
    for (ptrdiff_t off : neighbours) {
        const double v = (double)reinterpret_cast<const T*>(e + off)[c];
        keepLargest(hi, v), keepLargest(lo, -v);
    }
    const double x = (double)reinterpret_cast<const T*>(e)[c];
    return std::max(x - hi[rank - 1], -lo[rank - 1] - x);
}

/** Per channel: h and the largest standOut over the support of each sampled position, and the values. */
struct Samples {
    std::vector<std::vector<double>> response, standOut, value;
};

template <typename T>
Samples takeSamples(const Mat& m, const SampleGrid& g) {
    const int cn = m.channels();
    Samples s;
    s.response.resize(cn), s.standOut.resize(cn), s.value.resize(cn);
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
            s.response[c].push_back(h);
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

/** Fewer positions than this (of `count`) do not make an estimate. */
size_t minSamples(size_t count) { return std::max<size_t>(16, count / 20); }

/** Rounds of "median |h| over the positions whose support stands out less than kExcludeFactor sigma". */
double sigmaOf(const std::vector<double>& response, const std::vector<double>& standOut, double responseNorm) {
    const size_t minCount = minSamples(response.size());
    // the first round keeps the half of the positions that stand out least, so that dense impulses cannot
    // inflate the first estimate; the rounds then settle at the fixed point sigma = MAD(h | standOut <= 4 sigma)
    double limit = std::max(0.0, quantile(standOut, kFirstRoundShare)), sigma = -1;
    std::vector<double> kept;
    for (int round = 0; round < 30; ++round) {
        kept.clear();
        for (size_t i = 0; i < response.size(); ++i)
            if (standOut[i] <= limit) kept.push_back(std::abs(response[i]));
        if (kept.size() < minCount) break;  // keep the previous round's estimate
        const double next = quantile(kept, 0.5) * kMadToSigma / responseNorm;
        const bool settled = sigma >= 0 && std::abs(next - sigma) <= 1e-3 * sigma;
        sigma = next;
        if (settled) break;
        limit = kExcludeFactor * sigma;
    }
    return std::max(sigma, 0.0);
}

/** Three channels: the factor (0.5 to 1) that takes out of the per-channel estimates what the channels
    share. Texture is mostly common to the channels (luminance), noise independent per channel: the two
    colour-difference channels of the opponent basis (rows (1,0,-1)/sqrt 2, (1,-2,1)/sqrt 6) keep all the
    noise but little texture, and for noise independent across channels with any variances s_0, s_1, s_2
    their variances c_1 = (s_0 + s_2)/2 and c_2 = (s_0 + 4 s_1 + s_2)/6 give the total s_0 + s_1 + s_2 =
    1.5 (c_1 + c_2) exactly. The responses h are linear, so those of the colour differences are combinations
    of the channels' h, taken where no channel's support stands out. The factor is at least 0.5, so that
    noise correlated across channels (which the colour differences do not see) is not estimated away, and 1
    for channels that are equal at every sampled position (a grey image stored as colour). */
double sharedTextureFactor(const Samples& s, const std::vector<double>& sigma, double responseNorm) {
    const size_t count = s.response[0].size();
    bool equalChannels = true;
    std::vector<double> d1, d2;
    for (size_t i = 0; i < count; ++i) {
        equalChannels = equalChannels && s.value[0][i] == s.value[1][i] && s.value[1][i] == s.value[2][i];
        bool clean = true;
        for (int c = 0; c < 3; ++c) clean = clean && s.standOut[c][i] <= kExcludeFactor * sigma[c];
        if (!clean) continue;
        const double h0 = s.response[0][i], h1 = s.response[1][i], h2 = s.response[2][i];
        d1.push_back(std::abs(h0 - h2) / std::sqrt(2.0));
        d2.push_back(std::abs(h0 - 2 * h1 + h2) / std::sqrt(6.0));
    }
    const double total = sigma[0] * sigma[0] + sigma[1] * sigma[1] + sigma[2] * sigma[2];
    if (equalChannels || d1.size() < minSamples(count) || total <= 0) return 1.0;
    const double c1 = quantile(d1, 0.5) * kMadToSigma / responseNorm,
                 c2 = quantile(d2, 0.5) * kMadToSigma / responseNorm;
    return std::min(1.0, std::max(kMinSharedTextureFactor, std::sqrt(1.5 * (c1 * c1 + c2 * c2) / total)));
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
        st.sigma[c] = sigmaOf(s.response[c], s.standOut[c], responseNorm);
        st.spread[c] = spreadOf(s.value[c], s.standOut[c]);
    }
    if (cn == 3) {
        const double k = sharedTextureFactor(s, st.sigma, responseNorm);
        for (double& v : st.sigma) v *= k;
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
