// Plain, obviously-correct reference implementations of both filter modes, written straight from the
// equations (thesis Eq. 2.4-2.10; README "How the default mode works") with multi-index loops, double
// precision and no optimisation. The optimised library is checked against these.
//
// Both work on the data extended by the border rule ("padded"), then run every stage on the
// extended data, exactly as the filter is specified.
#ifndef OPENCV_EPF_TEST_REFERENCE_HPP
#define OPENCV_EPF_TEST_REFERENCE_HPP

#include "test_precomp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace opencv_test {
namespace epf_reference {

/** Values on the index box [lo, hi) per axis (coordinates of the original data), cn values each. */
struct Field {
    std::vector<int> lo, hi;
    int cn = 1;
    std::vector<double> v;

    Field(const std::vector<int>& lo_, const std::vector<int>& hi_, int cn_) : lo(lo_), hi(hi_), cn(cn_) {
        size_t n = 1;
        for (size_t a = 0; a < lo.size(); ++a) n *= (size_t)(hi[a] - lo[a]);
        v.assign(n * cn, 0.0);
    }
    size_t index(const std::vector<int>& p) const {
        size_t k = 0;
        for (size_t a = 0; a < lo.size(); ++a) {
            CV_Assert(p[a] >= lo[a] && p[a] < hi[a]);
            k = k * (size_t)(hi[a] - lo[a]) + (size_t)(p[a] - lo[a]);
        }
        return k * cn;
    }
    double* at(const std::vector<int>& p) { return &v[index(p)]; }
    const double* at(const std::vector<int>& p) const { return &v[index(p)]; }
};

/** Calls f(p) for every p in the box [lo, hi). */
inline void forBox(const std::vector<int>& lo, const std::vector<int>& hi,
                   const std::function<void(const std::vector<int>&)>& f) {
    std::vector<int> p(lo);
    for (;;) {
        f(p);
        int a = (int)p.size() - 1;
        while (a >= 0 && ++p[a] == hi[a]) p[a] = lo[a], --a;
        if (a < 0) return;
    }
}

inline std::vector<int> add(const std::vector<int>& a, const std::vector<int>& b, int k = 1) {
    std::vector<int> r(a);
    for (size_t i = 0; i < a.size(); ++i) r[i] += k * b[i];
    return r;
}

struct Setup {
    std::vector<int> matAxis, size;  // axes of the Mat with more than one element
    std::vector<int> wr;             // window radius per such axis
    int cn;
    cv::epf::EdgePreservingParams p;

    Setup(const Mat& src, const cv::epf::EdgePreservingParams& params) : cn(src.channels()), p(params) {
        for (int k = 0; k < src.dims; ++k)
            if (src.size[k] > 1) matAxis.push_back(k), size.push_back(src.size[k]);
        if (size.empty()) matAxis.push_back(src.dims - 1), size.push_back(1);
        std::vector<int> ws;
        if (params.windowSize.size() == 1)
            ws.assign(size.size(), params.windowSize[0]);
        else if (params.windowSize.size() == size.size())
            ws = params.windowSize;
        else
            for (int k : matAxis) ws.push_back(params.windowSize[k]);
        for (int w : ws) wr.push_back(w / 2);
    }
    int dims() const { return (int)size.size(); }
    std::vector<int> zeros() const { return std::vector<int>(dims(), 0); }
};

/** The source extended by the border rule to [-halo, size + halo). */
inline Field padded(const Mat& src, const Setup& s, int halo) {
    const int n = s.dims();
    std::vector<int> lo(n, -halo), hi(s.size);
    for (int a = 0; a < n; ++a) hi[a] += halo;
    Field f(lo, hi, s.cn);
    Mat d;
    src.convertTo(d, CV_64F);
    forBox(lo, hi, [&](const std::vector<int>& p) {
        std::vector<int> idx(src.dims, 0);
        for (int a = 0; a < n; ++a)
            idx[s.matAxis[a]] = s.size[a] == 1 ? 0 : cv::borderInterpolate(p[a], s.size[a], s.p.borderType);
        const double* e = d.ptr<double>(idx.data());
        std::copy(e, e + s.cn, f.at(p));
    });
    return f;
}

/** Window mask: offset, weight, on-border flag. */
struct MaskEntry {
    std::vector<int> o;
    double w;
    bool border;
};

inline std::vector<MaskEntry> windowMask(const Setup& s) {
    const int n = s.dims();
    auto inside = [&](const std::vector<int>& o) {
        for (int a = 0; a < n; ++a)
            if (std::abs(o[a]) > s.wr[a]) return false;
        if (s.p.windowShape != cv::epf::EPF_WINDOW_DISC) return true;
        double q = 0;
        for (int a = 0; a < n; ++a) q += std::pow(o[a] / (s.wr[a] + 0.5), 2);
        return q <= 1.0;
    };
    std::vector<MaskEntry> mask;
    std::vector<int> lo(n), hi(n);
    for (int a = 0; a < n; ++a) lo[a] = -s.wr[a], hi[a] = s.wr[a] + 1;
    forBox(lo, hi, [&](const std::vector<int>& o) {
        if (!inside(o)) return;
        double w = 1;
        if (s.p.windowShape == cv::epf::EPF_WINDOW_GAUSSIAN)
            for (int a = 0; a < n; ++a) {
                if (s.wr[a] == 0) continue;
                const double sigma = (2 * s.wr[a] + 1) / 4.0;
                double norm = 0;
                for (int k = -s.wr[a]; k <= s.wr[a]; ++k) norm += std::exp(-0.5 * k * k / (sigma * sigma));
                w *= std::exp(-0.5 * o[a] * o[a] / (sigma * sigma)) / norm;
            }
        bool border = false;
        for (int a = 0; a < n; ++a) {
            if (s.wr[a] == 0) continue;
            std::vector<int> up(o), down(o);
            up[a] += 1, down[a] -= 1;
            border = border || !inside(up) || !inside(down);
        }
        mask.push_back({o, w, border});
    });
    return mask;
}

/** Gaussian pre-smoothing (separable, full kernel) of f onto the box shrunk by the kernel radius. */
inline Field smooth(const Field& f, const Setup& s) {
    const int k = s.p.smoothingKernel, r = k / 2;
    std::vector<double> g(k, 1.0);
    if (k > 1) {
        double sum = 0;
        for (int i = 0; i < k; ++i)
            sum += g[i] = std::exp(-0.5 * (i - r) * (i - r) / (s.p.smoothingSigma * s.p.smoothingSigma));
        for (double& x : g) x /= sum;
    }
    Field cur = f;
    for (int a = 0; a < s.dims(); ++a) {
        std::vector<int> lo(cur.lo), hi(cur.hi);
        lo[a] += r, hi[a] -= r;
        Field next(lo, hi, s.cn);
        forBox(lo, hi, [&](const std::vector<int>& p) {
            for (int t = -r; t <= r; ++t) {
                std::vector<int> q(p);
                q[a] += t;
                for (int c = 0; c < s.cn; ++c) next.at(p)[c] += g[t + r] * cur.at(q)[c];
            }
        });
        cur = next;
    }
    return cur;
}

inline double dist(const double* a, const double* b, int cn, int norm) {
    double d = 0;
    for (int c = 0; c < cn; ++c) {
        const double x = std::abs(a[c] - b[c]);
        if (norm == NORM_L2)
            d += x * x;
        else if (norm == NORM_L1)
            d += x;
        else
            d = std::max(d, x);
    }
    return norm == NORM_L2 ? std::sqrt(d) : d;
}

inline Mat toMat(const Field& out, const Mat& like, const Setup& s) {
    Mat d(like.dims, like.size.p, CV_MAKETYPE(CV_64F, s.cn));
    forBox(s.zeros(), s.size, [&](const std::vector<int>& p) {
        std::vector<int> idx(like.dims, 0);
        for (int a = 0; a < s.dims(); ++a) idx[s.matAxis[a]] = p[a];
        std::copy(out.at(p), out.at(p) + s.cn, d.ptr<double>(idx.data()));
    });
    Mat res;
    d.convertTo(res, like.type());
    return res;
}

/** Largest window radius over the axes. */
inline int maxWindowRadius(const Setup& s) {
    int maxWr = 0;
    for (int r : s.wr) maxWr = std::max(maxWr, r);
    return maxWr;
}

/** Thesis mode, scatter form: every window distributes its mean to the noise pixels it contains. */
inline Mat thesis(const Mat& src, const cv::epf::EdgePreservingParams& params) {
    const Setup s(src, params);
    const int n = s.dims(), cn = s.cn, sr = params.smoothingKernel / 2;
    const int maxWr = maxWindowRadius(s);
    const int halo = sr + 2 * maxWr;
    const Field raw = padded(src, s, halo);
    const Field psi = smooth(raw, s);  // box [-2 maxWr, size + 2 maxWr)
    const std::vector<MaskEntry> mask = windowMask(s);
    double wsum = 0;
    for (const MaskEntry& m : mask) wsum += m.w;
    const double tau = params.threshold;

    Field theta(s.zeros(), s.size, cn), omega(s.zeros(), s.size, 1);
    forBox(s.zeros(), s.size, [&](const std::vector<int>& p) {
        std::copy(raw.at(p), raw.at(p) + cn, theta.at(p));
        *omega.at(p) = 1.0;
    });
    std::vector<int> lo(n), hi(n);
    for (int a = 0; a < n; ++a) lo[a] = -s.wr[a], hi[a] = s.size[a] + s.wr[a];
    forBox(lo, hi, [&](const std::vector<int>& c) {
        std::vector<double> m(cn, 0.0);
        for (const MaskEntry& e : mask)
            for (int k = 0; k < cn; ++k) m[k] += e.w * psi.at(add(c, e.o))[k] / wsum;
        double dm = 0;
        for (const MaskEntry& e : mask) dm += e.w * dist(psi.at(add(c, e.o)), m.data(), cn, params.distanceNorm) / wsum;
        if (dm > tau) return;  // colour edge
        for (const MaskEntry& e : mask) {
            if (e.border) continue;
            const std::vector<int> q = add(c, e.o);
            bool inside = true;
            for (int a = 0; a < n; ++a) inside = inside && q[a] >= 0 && q[a] < s.size[a];
            if (!inside) continue;
            const double delta = dist(psi.at(q), m.data(), cn, params.distanceNorm);
            if (!(delta > tau)) continue;  // neither
            const double w = e.w * (tau - delta) * (tau - delta);
            for (int k = 0; k < cn; ++k) theta.at(q)[k] += w * m[k];
            *omega.at(q) += w;
        }
    });
    Field out(s.zeros(), s.size, cn);
    forBox(s.zeros(), s.size, [&](const std::vector<int>& p) {
        for (int k = 0; k < cn; ++k) out.at(p)[k] = theta.at(p)[k] / *omega.at(p);
    });
    return toMat(out, src, s);
}

/** Default mode step 1 on `raw` (one neighbourhood radius ir smaller on every side): a value is an
    impulse when fewer than `need` neighbours of the same channel come within impulseTau of it on one
    side (need = min(closeNeeded, half the neighbours), at least 2), unless keepSpecks and every channel of
    its element stands out to the same side (a speck of the scene); impulses get the median of the
    neighbours. */
inline Field removeImpulses(const Field& raw, int ir, const std::vector<int>& size, double impulseTau, int closeNeeded,
                            bool keepSpecks) {
    const int n = (int)raw.lo.size(), cn = raw.cn;
    std::vector<int> lo(raw.lo), hi(raw.hi);
    for (int a = 0; a < n; ++a) lo[a] += 2 * ir, hi[a] -= 2 * ir;
    Field x(lo, hi, cn);
    std::vector<int> rlo(n), rhi(n);
    for (int a = 0; a < n; ++a) {
        const int r = std::min(ir, std::max(0, size[a] - 1));
        rlo[a] = -r, rhi[a] = r + 1;
    }
    auto neighbours = [&](const std::vector<int>& q, int c) {
        std::vector<double> nb;
        forBox(rlo, rhi, [&](const std::vector<int>& o) {
            if (std::any_of(o.begin(), o.end(), [](int v) { return v != 0; })) nb.push_back(raw.at(add(q, o))[c]);
        });
        return nb;
    };
    // close neighbours of q from the side `side` (+1: at least value - t)
    auto closeOnSide = [&](const std::vector<int>& q, int c, double t, int side) {
        int count = 0;
        const double v = raw.at(q)[c];
        for (double m : neighbours(q, c)) count += side > 0 ? m >= v - t : m <= v + t;
        return count;
    };
    // +1 / -1: an outlier above / below its neighbours at threshold t, 0 none; in images and volumes, for
    // need = 2, a line end (exactly one close neighbour, which has exactly two close neighbours on the same
    // side) is none; for need = 3 a value whose two close neighbours are opposite each other is none
    auto sideOf = [&](const std::vector<int>& q, int c, double t) {
        std::vector<double> nb = neighbours(q, c);
        std::sort(nb.begin(), nb.end());
        const size_t k = nb.size(),
                     need = closeNeeded == 1 ? 1 : (size_t)std::max(2, std::min(closeNeeded, (int)k / 2));
        const double v = raw.at(q)[c];
        if (!(t > 0) || k < need) return 0;
        const int side = v - nb[k - need] > t ? 1 : nb[need - 1] - v > t ? -1 : 0;
        const int close = side == 0 ? 0 : closeOnSide(q, c, t, side);
        if (side == 0 || n < 2 || need < 2 || close < 1 || close >= (int)need || close > 2) return side;
        int result = side;
        std::vector<std::vector<int>> closeOffsets;
        forBox(rlo, rhi, [&](const std::vector<int>& o) {
            if (std::all_of(o.begin(), o.end(), [](int x) { return x == 0; })) return;
            const double m = raw.at(add(q, o))[c];
            if (!(side > 0 ? m >= v - t : m <= v + t)) return;
            closeOffsets.push_back(o);
            if (close == 1 && need == 2 && closeOnSide(add(q, o), c, t, side) == 2) result = 0;  // a line end
        });
        // need 3: two close neighbours opposite each other, inside a one-element line
        if (close == 2 && add(closeOffsets[0], closeOffsets[1]) == std::vector<int>(n, 0)) result = 0;
        return result;
    };
    forBox(lo, hi, [&](const std::vector<int>& p) {
        std::vector<std::vector<double>> nbs(cn);
        std::vector<int> side(cn, 0);
        for (int c = 0; c < cn; ++c) {
            nbs[c] = neighbours(p, c);
            std::sort(nbs[c].begin(), nbs[c].end());
            side[c] = sideOf(p, c, impulseTau);
        }
        // without keepSpecks, a strong impulse (beyond 1.5 impulseTau) in one channel makes the element's
        // other channels impulses when they stand out by impulseTau / 2 on its side (a whole-pixel impulse
        // that hits some channels only by a little); the first channel that is an impulse and strong gives
        // the side
        int strongSide = 0;
        for (int c = 0; c < cn && strongSide == 0 && cn > 1 && !keepSpecks; ++c)
            if (side[c] != 0) strongSide = sideOf(p, c, 1.5 * impulseTau);
        for (int c = 0; c < cn && strongSide != 0; ++c)
            if (side[c] == 0 && sideOf(p, c, impulseTau / 2) == strongSide) side[c] = 2;
        for (int c = 0; c < cn; ++c) {
            const std::vector<double>& nb = nbs[c];
            const size_t k = nb.size();
            bool speck = keepSpecks && cn > 1;
            for (int j = 0; j < cn; ++j) speck = speck && side[j] == side[c];
            x.at(p)[c] = side[c] != 0 && !speck ? (k % 2 ? nb[k / 2] : (nb[k / 2 - 1] + nb[k / 2]) / 2) : raw.at(p)[c];
        }
    });
    return x;
}

/** Close neighbours both impulse passes over images and volumes need: 3 when impulses are common, i.e. when more than 2 % of the
    values (counted on every element whose whole neighbourhood lies inside the data) have fewer than two
    neighbours within impulseTau on one side, else 2 (the first pass; the second then needs its usual
    count). */
inline int impulsePassNeeds(const Mat& src, const Setup& s, int ir, double impulseTau) {
    const int n = s.dims();
    if (!(impulseTau > 0) || n < 2) return 2;  // images and volumes only
    const Field f = padded(src, s, 0);
    std::vector<int> lo(n), hi(n), rlo(n), rhi(n);
    int neighbours = 1;
    for (int a = 0; a < n; ++a) {
        const int r = std::min(ir, std::max(0, s.size[a] - 1));
        lo[a] = r, hi[a] = s.size[a] - r, rlo[a] = -r, rhi[a] = r + 1;
        neighbours *= 2 * r + 1;
        if (hi[a] <= lo[a]) return 2;
    }
    if (neighbours - 1 < 4) return 2;
    double values = 0, outliers = 0;
    forBox(lo, hi, [&](const std::vector<int>& p) {
        for (int c = 0; c < s.cn; ++c) {
            const double v = f.at(p)[c];
            int above = 0, below = 0;
            forBox(rlo, rhi, [&](const std::vector<int>& o) {
                if (std::all_of(o.begin(), o.end(), [](int x) { return x == 0; })) return;
                const double m = f.at(add(p, o))[c];
                above += m >= v - impulseTau, below += m <= v + impulseTau;
            });
            values += 1, outliers += above < 2 || below < 2;
        }
    });
    return outliers / values > 0.02 ? 3 : 2;
}

/** Default mode, straight from its definition. */
inline Mat defaultMode(const Mat& src, const cv::epf::EdgePreservingParams& params) {
    const Setup s(src, params);
    const int n = s.dims(), cn = s.cn, sr = params.smoothingKernel / 2;
    const int maxWr = maxWindowRadius(s);
    const int ir = n == 1 ? 3 : 1, passes = 2;
    const double tau = params.threshold, impulseTau = params.impulseFactor * params.threshold;
    const int firstNeeds = impulsePassNeeds(src, s, ir, impulseTau);
    const int secondNeeds = firstNeeds == 3 ? 3 : n == 1 ? 3 : 1;
    const int halo = passes * 2 * ir + sr + 2 * maxWr;  // each pass looks up to 2 ir far (line ends)
    const Field raw = padded(src, s, halo);

    // 1. impulses: two passes, the second on the first one's result; two close neighbours needed, in the
    //    second pass one (images, volumes: what the first pass left isolated) or three (1-D signals: the
    //    first removes single impulses and pairs, so the second sees clean edges); three in both passes
    //    where impulses are common
    const bool ks = params.keepSpecks;
    const Field x = removeImpulses(removeImpulses(raw, ir, s.size, impulseTau, firstNeeds, ks), ir, s.size, impulseTau,
                                   secondNeeds, ks);
    // 2. pre-smoothing
    const Field psi = smooth(x, s);
    // 3. basis: the orthonormal opponent-colour matrix for three channels, the identity otherwise
    std::vector<std::vector<double>> R(cn, std::vector<double>(cn, 0.0));
    for (int k = 0; k < cn; ++k) R[k][k] = 1.0;
    if (cn == 3) {
        const double a = 1 / std::sqrt(3.0), b = 1 / std::sqrt(2.0), c = 1 / std::sqrt(6.0);
        R = {{a, a, a}, {b, 0, -b}, {c, -2 * c, c}};
    }
    auto rotate = [&](const double* v, bool transposed) {
        std::vector<double> y(cn, 0.0);
        for (int i = 0; i < cn; ++i)
            for (int j = 0; j < cn; ++j) y[i] += (transposed ? R[j][i] : R[i][j]) * v[j];
        return y;
    };
    // 4. window statistics of y = R psi for every window centre that covers an output element:
    //    mean, trust w = (nu / (total variance + nu))^p, Wiener gain per channel (nu = tau^2 / 4)
    const std::vector<MaskEntry> mask = windowMask(s);
    double wsum = 0;
    for (const MaskEntry& m : mask) wsum += m.w;
    const double nu = tau * tau / 4, noise = nu / cn;  // sigma_tau = tau / 2
    std::vector<int> clo(n), chi(n);
    for (int a = 0; a < n; ++a) clo[a] = -s.wr[a], chi[a] = s.size[a] + s.wr[a];
    Field mean(clo, chi, cn), gain(clo, chi, cn), trust(clo, chi, 1);
    forBox(clo, chi, [&](const std::vector<int>& c) {
        double* m = mean.at(c);
        for (const MaskEntry& e : mask) {
            const std::vector<double> y = rotate(psi.at(add(c, e.o)), false);
            for (int k = 0; k < cn; ++k) m[k] += e.w * y[k] / wsum;
        }
        std::vector<double> var(cn, 0.0);
        for (const MaskEntry& e : mask) {
            const std::vector<double> y = rotate(psi.at(add(c, e.o)), false);
            for (int k = 0; k < cn; ++k) var[k] += e.w * std::pow(y[k] - m[k], 2) / wsum;
        }
        double total = 0;
        for (int k = 0; k < cn; ++k) {
            total += var[k];
            gain.at(c)[k] = var[k] > noise ? (var[k] - noise) / var[k] : 0.0;
        }
        *trust.at(c) = total + nu > 0 ? std::pow(nu / (total + nu), params.trustExponent) : 0.0;
    });
    // 5. every element gathers the windows covering it, in the basis R, and goes back with R^T
    Field out(s.zeros(), s.size, cn);
    forBox(s.zeros(), s.size, [&](const std::vector<int>& q) {
        const std::vector<double> y = rotate(x.at(q), false);
        std::vector<double> num(cn, 0.0);
        double W = 0;
        for (const MaskEntry& e : mask) {
            const std::vector<int> c = add(q, e.o, -1);
            const double w = e.w * *trust.at(c);
            for (int k = 0; k < cn; ++k) {
                const double a = gain.at(c)[k];
                num[k] += w * (a * y[k] + (1 - a) * mean.at(c)[k]);
            }
            W += w;
        }
        for (int k = 0; k < cn; ++k) num[k] = W > 0 ? num[k] / W : y[k];
        const std::vector<double> z = rotate(num.data(), true);
        for (int k = 0; k < cn; ++k) out.at(q)[k] = W > 0 ? z[k] : x.at(q)[k];
    });
    return toMat(out, src, s);
}

}  // namespace epf_reference
}  // namespace opencv_test

#endif
