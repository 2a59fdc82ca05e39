// Default mode, stage 1: impulse (salt-and-pepper) removal by rank statistics of the immediate
// neighbourhood. A value is an outlier when it lies more than t = impulseFactor * tau above the
// second-largest (or below the second-smallest) value of the same channel among its neighbours (third-
// largest / third-smallest for 1-D signals, see closeNeighboursNeeded): a lone spike has no neighbour
// near it, whereas an edge or a one-element-wide line always has at least two. Outliers are replaced by
// the median of the neighbours; everything else is copied unchanged.
// "x - hi2 > t" is tested as "fewer than two neighbours reach x - t" (and likewise below), which
// needs one comparison and one add per neighbour instead of a running top-2.
#ifndef OPENCV_EPF_IMPULSE_STAGE_HPP
#define OPENCV_EPF_IMPULSE_STAGE_HPP

#include "block.hpp"
#include "filter_plan.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

// Inlines a lambda into its callers (GCC and clang; elsewhere the compiler decides): the per-vector
// steps of the impulse stage have two call sites each, and as calls they pass their sorted neighbours
// through memory, a third of the stage's instructions on noise-like data.
#if defined(__GNUC__)
#define EPF_LAMBDA_INLINE __attribute__((always_inline))
#else
#define EPF_LAMBDA_INLINE
#endif

namespace cv {
namespace epf {
namespace detail {
inline namespace EPF_CPU_NS {

/** Loads and broadcasts for a vector type V of the universal intrinsics or of WideFloats (the other
    operations are overloads of the same names). */
template <typename V>
struct VectorOf {
    typedef typename V::lane_type WT;
    static V load(const WT* p) { return v_load(p); }
    static V all(WT x) { return SimdOf<WT>::all(x); }
};

#if defined(__AVX2__)
/** Eight floats in one AVX register, for the sorting-network path of the impulse stage in the AVX2 build
    (OpenCV's 256-bit universal intrinsics are only there when OpenCV itself is built for AVX2). The same
    operations as v_float32x4 lane by lane (min, max, ordered comparisons, masks), so the same bits. */
struct WideFloats {
    typedef float lane_type;
    enum { nlanes = 8 };
    __m256 val;
};
CV_ALWAYS_INLINE WideFloats v_min(const WideFloats& a, const WideFloats& b) { return {_mm256_min_ps(a.val, b.val)}; }
CV_ALWAYS_INLINE WideFloats v_max(const WideFloats& a, const WideFloats& b) { return {_mm256_max_ps(a.val, b.val)}; }
CV_ALWAYS_INLINE WideFloats operator+(const WideFloats& a, const WideFloats& b) {
    return {_mm256_add_ps(a.val, b.val)};
}
CV_ALWAYS_INLINE WideFloats operator-(const WideFloats& a, const WideFloats& b) {
    return {_mm256_sub_ps(a.val, b.val)};
}
CV_ALWAYS_INLINE WideFloats operator*(const WideFloats& a, const WideFloats& b) {
    return {_mm256_mul_ps(a.val, b.val)};
}
CV_ALWAYS_INLINE WideFloats operator&(const WideFloats& a, const WideFloats& b) {
    return {_mm256_and_ps(a.val, b.val)};
}
CV_ALWAYS_INLINE WideFloats operator|(const WideFloats& a, const WideFloats& b) { return {_mm256_or_ps(a.val, b.val)}; }
CV_ALWAYS_INLINE WideFloats operator~(const WideFloats& a) {
    return {_mm256_xor_ps(a.val, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))};
}
CV_ALWAYS_INLINE WideFloats operator<(const WideFloats& a, const WideFloats& b) {
    return {_mm256_cmp_ps(a.val, b.val, _CMP_LT_OQ)};
}
CV_ALWAYS_INLINE WideFloats operator<=(const WideFloats& a, const WideFloats& b) {
    return {_mm256_cmp_ps(a.val, b.val, _CMP_LE_OQ)};
}
CV_ALWAYS_INLINE WideFloats operator>(const WideFloats& a, const WideFloats& b) { return b < a; }
CV_ALWAYS_INLINE WideFloats operator>=(const WideFloats& a, const WideFloats& b) { return b <= a; }
CV_ALWAYS_INLINE WideFloats operator!=(const WideFloats& a, const WideFloats& b) {
    return {_mm256_cmp_ps(a.val, b.val, _CMP_NEQ_UQ)};
}
CV_ALWAYS_INLINE WideFloats operator==(const WideFloats& a, const WideFloats& b) {
    return {_mm256_cmp_ps(a.val, b.val, _CMP_EQ_OQ)};
}
/** mask ? a : b per lane (mask lanes all ones or all zeros, as comparisons give them). */
CV_ALWAYS_INLINE WideFloats v_select(const WideFloats& mask, const WideFloats& a, const WideFloats& b) {
    return {_mm256_blendv_ps(b.val, a.val, mask.val)};
}
CV_ALWAYS_INLINE int v_signmask(const WideFloats& a) { return _mm256_movemask_ps(a.val); }
CV_ALWAYS_INLINE bool v_check_any(const WideFloats& a) { return _mm256_movemask_ps(a.val) != 0; }
CV_ALWAYS_INLINE void v_store(float* p, const WideFloats& a) { _mm256_storeu_ps(p, a.val); }
template <>
struct VectorOf<WideFloats> {
    typedef float WT;
    static WideFloats load(const float* p) { return {_mm256_loadu_ps(p)}; }
    static WideFloats all(float x) { return {_mm256_set1_ps(x)}; }
};
#endif

/** The vectors of the sorting-network path: eight floats in the AVX2 build, otherwise those of SimdOf. */
template <typename WT>
struct SortedSimdOf {
    typedef typename SimdOf<WT>::V V;
};
#if defined(__AVX2__)
template <>
struct SortedSimdOf<float> {
    typedef WideFloats V;
};
#endif

/** Flat offsets of all neighbours of an element in `in` within `radius` (the element itself excluded). */
template <typename WT>
std::vector<ptrdiff_t> neighbourOffsets(const Block<WT>& in, const std::vector<int>& radius) {
    const int n = in.dims();
    std::vector<ptrdiff_t> offs;
    std::vector<int> o(n);
    for (int a = 0; a < n; ++a) o[a] = -radius[a];
    for (;;) {
        bool centre = true;
        for (int a = 0; a < n; ++a) centre = centre && o[a] == 0;
        if (!centre) offs.push_back(in.offset(o));
        int a = n - 1;
        while (a >= 0 && ++o[a] > radius[a]) o[a] = -radius[a], --a;
        if (a < 0) break;
    }
    return offs;
}

/** Batcher's sorting network for 8 values: 19 branch-free compare-exchanges, for scalars and for vectors
    (lo / hi: the minimum and maximum of two). */
template <typename T, typename Lo, typename Hi>
CV_ALWAYS_INLINE void sort8(T* v, Lo lo, Hi hi) {
    // written out, not looped over a table: with constant indices the values stay in registers
    auto cx = [&](int i, int j) {
        const T a = v[i], b = v[j];
        v[i] = lo(a, b);
        v[j] = hi(a, b);
    };
    cx(0, 1), cx(2, 3), cx(4, 5), cx(6, 7), cx(0, 2), cx(1, 3), cx(4, 6), cx(5, 7), cx(1, 2), cx(5, 6);
    cx(0, 4), cx(1, 5), cx(2, 6), cx(3, 7), cx(2, 4), cx(3, 5), cx(1, 2), cx(3, 4), cx(5, 6);
}

/** Median of 8 values (the 2-D neighbourhood) by the sorting network instead of nth_element, which
    matters on noise-like data where many values are judged outliers. */
template <typename WT>
WT medianOf8(WT* v) {
    sort8(
        v, [](WT a, WT b) { return std::min(a, b); }, [](WT a, WT b) { return std::max(a, b); });
    return (WT)((v[3] + v[4]) / 2);
}

/** The 8 neighbours of `lanes` consecutive values of an image, sorted lane by lane (sortNeighbours8), and,
    for the line test of the three-neighbour rule (sideOfSorted), the extremes of the four pairs of opposite
    neighbours: some pair lies wholly at or above u exactly when bothAbove >= u, wholly at or below d exactly
    when bothBelow <= d. One maximum and one minimum per pair instead of loading and testing the pairs again
    for every threshold. */
template <typename V>
struct Neighbours8 {
    V sorted[8];
    V bothAbove;  //!< max over the opposite pairs (a, b) of min(a, b) (only with pairs)
    V bothBelow;  //!< min over the opposite pairs (a, b) of max(a, b) (only with pairs)
};

/** The 8 neighbours of `lanes` consecutive values at s, sorted lane by lane by the network of medianOf8:
    sorted[3], sorted[4] give the same median, and the ranks give every threshold test (sideOfSorted). With
    `pairs`, also the extremes of the opposite pairs (offs[k] and offs[7 - k], as neighbourOffsets orders them). */
template <typename V, typename WT>
CV_ALWAYS_INLINE void sortNeighbours8(const WT* s, const ptrdiff_t* offs, Neighbours8<V>& nb, bool pairs) {
    V* v = nb.sorted;
    for (int k = 0; k < 8; ++k) v[k] = VectorOf<V>::load(s + offs[k]);
    if (pairs) {
        V above = v_min(v[0], v[7]), below = v_max(v[0], v[7]);
        for (int k = 1; k < 4; ++k)
            above = v_max(above, v_min(v[k], v[7 - k])), below = v_min(below, v_max(v[k], v[7 - k]));
        nb.bothAbove = above;
        nb.bothBelow = below;
    } else {
        nb.bothAbove = nb.bothBelow = v[0];  // unread (no line test), but defined
    }
    sort8(
        v, [](const V& a, const V& b) { return v_min(a, b); }, [](const V& a, const V& b) { return v_max(a, b); });
}

template <typename WT>
WT medianOf(WT* v, int n) {
    if (n == 8) return medianOf8(v);
    std::nth_element(v, v + n / 2, v + n);
    const WT hi = v[n / 2];
    if (n % 2) return hi;
    const WT lo = *std::max_element(v, v + n / 2);
    return (WT)((lo + hi) / 2);
}

/** Quick exit of the outlier test: `need` neighbours within [x - t, x + t] settle "no outlier" exactly
    (they count on both sides); almost every value outside texture and edges passes here. The neighbours
    tried are the ones next to the centre in offset order. */
template <typename V, typename WT>
inline bool surelyInlier(const WT* s, const V& up, const V& down, const std::vector<ptrdiff_t>& offs, int need) {
    const size_t mid = offs.size() / 2;
    for (int k = 0; k < need; ++k) {
        const V n = v_load(s + offs[mid - k]);
        if (!v_check_all((n >= up) & (n <= down))) return false;
    }
    return true;
}

/** surelyInlier for NEED known at compile time, with the neighbours' offsets given (the same neighbours):
    all within [x - t, x + t]. */
template <int NEED, typename V, typename WT>
CV_ALWAYS_INLINE bool surelyInlierAt(const WT* s, const V& x, const V& vt, const ptrdiff_t* n) {
    const V up = x - vt, down = x + vt;
    V inside = (v_load(s + n[0]) >= up) & (v_load(s + n[0]) <= down);
    for (int k = 1; k < NEED; ++k) {
        const V a = v_load(s + n[k]);
        inside = inside & ((a >= up) & (a <= down));
    }
    return v_check_all(inside);
}

/** Outlier test of `lanes` consecutive values at s: true if in any lane fewer than `need` neighbours
    reach x - t, or fewer than `need` reach down to x + t (t = vt). */
template <int N, typename WT>
inline bool anyOutlier(const WT* s, const std::vector<ptrdiff_t>& offsList, const typename SimdOf<WT>::V& vt,
                       int need) {
    typedef SimdOf<WT> S;
    const typename S::V x = v_load(s), up = x - vt, down = x + vt, one = S::all(1), two = S::all((WT)need);
    if (surelyInlier(s, up, down, offsList, need)) return false;
    typename S::V above = S::all(0), below = above;  // neighbour counts (a true mask AND 1.0 is 1.0)
    const ptrdiff_t* offs = offsList.data();
    const int count = N > 0 ? N : (int)offsList.size();  // N: neighbour count known at compile time
    for (int k = 0; k < count; ++k) {
        const typename S::V n = v_load(s + offs[k]);
        above += (n >= up) & one;
        below += (n <= down) & one;
    }
    return v_check_any((above < two) | (below < two));
}

/** Float version: comparison masks (-1 as integers) summed directly, one operation less per neighbour. */
template <int N>
inline bool anyOutlier(const float* s, const std::vector<ptrdiff_t>& offsList, const v_float32x4& vt, int need) {
    const v_float32x4 x = v_load(s), up = x - vt, down = x + vt;
    if (surelyInlier(s, up, down, offsList, need)) return false;
    v_int32x4 above = v_setzero_s32(), below = above;  // minus the neighbour counts
    const ptrdiff_t* offs = offsList.data();
    const int count = N > 0 ? N : (int)offsList.size();
    for (int k = 0; k < count; ++k) {
        const v_float32x4 n = v_load(s + offs[k]);
        above += v_reinterpret_as_s32(n >= up);
        below += v_reinterpret_as_s32(n <= down);
    }
    const v_int32x4 minusTwo = v_setall_s32(-need);
    return v_check_any((above > minusTwo) | (below > minusTwo));
}

/** Neighbours of the value at s that come within t of it from the side `side` (+1: reach s[0] - t). */
template <typename WT>
inline int closeOnSide(const WT* s, const std::vector<ptrdiff_t>& offs, WT t, int side) {
    int n = 0;
    for (ptrdiff_t off : offs) n += side > 0 ? s[off] >= s[0] - t : s[off] <= s[0] + t;
    return n;
}

/** The same test for one value, with its side: +1 above its neighbours (fewer than `need` reach x - t),
    -1 below them (fewer than `need` reach down to x + t), 0 no outlier. With at least 1 neighbour both
    cannot hold at once. With lineEnds (images and volumes; 1-D signals have no lines) and need = 2, the
    end of a one-element-wide line is no outlier: a value with exactly one close neighbour, which itself
    has exactly two close neighbours on the same side (the value and the next element of the line). A pair
    of impulses is an outlier (each has only the other), and so is an impulse next to a bright or dark
    region (its close neighbour there has more than two). With need = 3 (common impulses), a value whose
    two close neighbours lie opposite each other is inside a one-element line and no outlier; a cluster of
    three impulses is bent in most cases (24 of the 28 neighbour pairs are not opposite). Line ends are
    not kept then: at 20 % impulses one in seven would pass that test, and lines lose one element per end
    and pass instead.
    Reads up to twice the neighbourhood radius. */
template <typename WT>
inline int outlierSide(const WT* s, const std::vector<ptrdiff_t>& offs, WT t, int need, bool lineEnds) {
    const WT up = s[0] - t, down = s[0] + t;
    int above = 0, below = 0;
    for (ptrdiff_t off : offs) above += s[off] >= up, below += s[off] <= down;
    const int side = above < need ? 1 : below < need ? -1 : 0;
    const int close = side > 0 ? above : below;
    if (side == 0 || !lineEnds || need < 2 || close < 1 || close > need - 1 || close > 2) return side;
    auto isClose = [&](ptrdiff_t off) { return side > 0 ? s[off] >= up : s[off] <= down; };
    ptrdiff_t first = 0;
    for (ptrdiff_t off : offs)
        if (isClose(off)) {
            first = off;
            break;
        }
    if (close == 1) return need == 2 && closeOnSide(s + first, offs, t, side) == 2 ? 0 : side;
    return isClose(-first) ? 0 : side;  // two close neighbours opposite each other: inside a line
}

/** outlierSide of `lanes` consecutive values x at s of an image at once, from their 8 neighbours sorted
    (sortNeighbours8; offs[k] and offs[7 - k] opposite each other, as neighbourOffsets orders them): per
    lane +1, -1 or 0 as a WT, the same results. Fewer than `need` neighbours reach x - t exactly when the
    need-th largest does not, so each threshold costs two comparisons. Only the line-end test of a value with
    one close neighbour (need 2), which reads that neighbour's own neighbours, goes to outlierSide, lane by
    lane (counted in oneByOne); the rest costs the same whatever the data, so noise-like input, where most values are outliers,
    does not fall back to one value at a time. */
template <typename V, typename WT>
CV_ALWAYS_INLINE V sideOfSorted(const WT* s, const V& x, const Neighbours8<V>& nb, const std::vector<ptrdiff_t>& offs,
                                WT t, int need, bool lineEnds, size_t& oneByOne) {
    typedef VectorOf<V> S;
    const V up = x - S::all(t), down = x + S::all(t), one = S::all(1), zero = S::all(0);
    const V* sorted = nb.sorted;
    const V high = sorted[8 - need] < up, low = (sorted[need - 1] > down) & ~high;
    const V side = (high & one) - (low & one);
    if (!lineEnds || need < 2) return side;
    if (need == 2) {  // exactly one close neighbour: maybe the end of a line, ask outlierSide
        const int lanes = v_signmask((high & (sorted[7] >= up)) | (low & (sorted[0] <= down)));
        if (lanes == 0) return side;
        WT sides[V::nlanes];
        v_store(sides, side);
        for (int l = 0; l < (int)V::nlanes; ++l)
            if (lanes >> l & 1) sides[l] = (WT)outlierSide(s + l, offs, t, need, lineEnds), ++oneByOne;
        return S::load(sides);
    }
    // exactly two close neighbours, opposite each other: inside a one-element line (then they are the only
    // opposite pair on that side); branch-free: on noise-like data whether a vector has such a lane is a coin toss
    const V two = (high & (sorted[6] >= up) & (sorted[5] < up)) | (low & (sorted[1] <= down) & (sorted[2] > down));
    const V opposite = v_select(high, nb.bothAbove >= up, nb.bothBelow <= down);
    return v_select(two & opposite, zero, side);
}

/** Channel k of the element starting at e is an impulse: an outlier in its channel. With keepSpecks (off by
    default), not when every channel of the element stands out to the same side: that keeps isolated bright
    or dark specks of the scene, but also whole-pixel impulses (dead and hot pixels, white and black specks),
    which is why it is off. */
template <typename WT>
inline bool isImpulse(const WT* e, int k, int cn, const std::vector<ptrdiff_t>& offs, WT t, int need, bool keepSpecks,
                      bool lineEnds) {
    const int side = outlierSide(e + k, offs, t, need, lineEnds);
    if (side == 0 || cn == 1 || !keepSpecks) return side != 0;
    for (int c = 0; c < cn; ++c)
        if (c != k && outlierSide(e + c, offs, t, need, lineEnds) != side) return true;
    return false;
}

/** The side of each element's first nonzero value (channel order), for every value of the element: out[e + c] =
    the first s[e + k] != 0, or 0 (elements of cn values from 0 to n). */
template <typename WT>
void elementSides(const WT* s, WT* out, size_t n, int cn) {
    for (size_t e = 0; e + (size_t)cn <= n; e += (size_t)cn) {
        WT side = 0;
        for (int c = cn - 1; c >= 0; --c) side = s[e + c] != 0 ? s[e + c] : side;
        for (int c = 0; c < cn; ++c) out[e + c] = side;
    }
}

/** The channel of each lane of a vector starting at a value of channel p, for p = 0..cn - 1: cn rows of
    V::nlanes values (WT). */
template <typename V, typename WT = typename VectorOf<V>::WT>
std::vector<WT> channelsOfLanes(int cn) {
    std::vector<WT> ch((size_t)cn * V::nlanes);
    for (int p = 0; p < cn; ++p)
        for (int l = 0; l < (int)V::nlanes; ++l) ch[(size_t)p * V::nlanes + l] = (WT)((p + l) % cn);
    return ch;
}

/** elementSides a vector at a time, handed to use(j, sides) for the vector of values j..j + V::nlanes - 1
    instead of stored (out gets the sides of the tail only, from the start of its first element): for a lane
    of channel k, channel c of its element lies c - k values away, so every channel of every lane's element
    is a select among 2 cn - 1 shifted loads; s must be readable cn - 1 values before 0 and after n. The same
    results, without a dependent select chain per element (the scalar loop costs about 17 cycles per element). */
template <int CN, typename V, typename WT, typename Use>
void elementSidesByVectors(const WT* s, WT* out, size_t n, const WT* laneChannels, Use& use) {
    constexpr int cn = CN;  // unrolled: with cn known the masks and shifted loads stay in registers
    const int lanes = (int)V::nlanes;
    const V zero = VectorOf<V>::all(0);
    const int phaseStep = lanes % cn;  // the channel of lane 0 advances by this from vector to vector
    size_t j = 0;
    for (int p = 0; j + lanes <= n; j += lanes, p = p + phaseStep >= cn ? p + phaseStep - cn : p + phaseStep) {
        const V ch = VectorOf<V>::load(laneChannels + (size_t)p * lanes);
        V isChannel[cn];
        for (int k = 0; k < cn; ++k) isChannel[k] = ch == VectorOf<V>::all((WT)k);
        V side = zero;
        for (int c = cn - 1; c >= 0; --c) {
            V value = zero;  // channel c of each lane's element
            for (int k = 0; k < cn; ++k) value = v_select(isChannel[k], VectorOf<V>::load(s + j + c - k), value);
            side = v_select(value != zero, value, side);
        }
        use(j, side);
    }
    const size_t e = j - j % (size_t)cn;  // the tail, from the start of its first element
    elementSides(s + e, out + e, n - e, cn);
}

/** elementSidesByVectors for any cn: by vectors for 2, 3 and 4 channels (the cost grows as cn squared),
    otherwise by elementSides into out, then handed over vector by vector. */
template <typename V, typename WT, typename Use>
void elementSidesOf(const WT* s, WT* out, size_t n, int cn, const WT* laneChannels, Use& use) {
    if (cn == 2) return elementSidesByVectors<2, V>(s, out, n, laneChannels, use);
    if (cn == 3) return elementSidesByVectors<3, V>(s, out, n, laneChannels, use);
    if (cn == 4) return elementSidesByVectors<4, V>(s, out, n, laneChannels, use);
    elementSides(s, out, n, cn);
    for (size_t j = 0; j + V::nlanes <= n; j += V::nlanes) use(j, VectorOf<V>::load(out + j));
}

/** An element of a row with a strong impulse in some channel and that impulse's side. */
struct FlaggedElement {
    size_t element;
    int side;
};

/** The flagged elements of a row, appended in row order without a branch per lane (noise-like data flag
    about every other element, a coin toss for the branch predictor), at most one entry per element. The
    count and the last element appended are plain members, so that a local copy keeps them in registers: as
    variables of the caller, seen through the entries' stores (a size_t may alias them), every lane would
    reload them, a store-to-load forwarding on the chain from one lane to the next. */
struct FlagList {
    FlaggedElement* entries;
    size_t count = 0;
    size_t last = std::numeric_limits<size_t>::max();  //!< no element equals it

    /** Appends (e, side) if yes and e is not the last entry. */
    CV_ALWAYS_INLINE void append(size_t e, int side, bool yes) {
        entries[count] = {e, side};            // written always, kept only when counted
        const bool added = yes & (last != e);  // & not &&: no branch
        count += (size_t)added;
        last = added ? e : last;
    }
    void clear() { count = 0, last = std::numeric_limits<size_t>::max(); }
};

/** out = in with outliers replaced; in = out plus twice `radius` per axis (see outlierSide). A value is kept when at least
    `closeNeeded` neighbours come within tau of it on each side (at most half the neighbours, at least two),
    and, without keepSpecks, within tau / 2 on the side of a strong impulse (beyond 1.5 tau) in another
    channel of its element.
    tau <= 0 disables the stage (every difference is then an edge). */
template <int NEED, typename WT>
void removeImpulsesNeeding(const Block<WT>& in, Block<WT>& out, const std::vector<int>& radius,
                           const std::vector<ptrdiff_t>& offs, double tau, bool keepSpecks) {
    typedef SimdOf<WT> S;
    const int lanes = (int)S::V::nlanes;
    const size_t run = (size_t)out.ext.back() * (size_t)out.cn;
    const WT t = (WT)tau;
    const typename S::V vt = S::all(t);
    const bool enabled = tau > 0 && !offs.empty();
    std::vector<WT> scratch(offs.size());
    auto replace = [&](const WT* s, WT* d) {  // rare: the median of the neighbours
        for (size_t k = 0; k < offs.size(); ++k) scratch[k] = s[offs[k]];
        *d = medianOf(scratch.data(), (int)offs.size());
    };
    const int cn = in.cn;
    const bool lineEnds = in.dims() >= 2;
    constexpr int need = NEED;  // close neighbours needed (see removeImpulses)
    // Elements of the row with a strong impulse (beyond 1.5 t) in some channel: their other channels are
    // tested again, once the row is written, at half the threshold and on the same side. An impulse that
    // hits a whole pixel (a dead or hot pixel, a white or black speck) moves every channel the same way, but
    // some only by a little (a black speck on dark red); a per-channel impulse leaves the other channels
    // clean, and they pass either way. (Triggering at t instead of 1.5 t costs 0.2 dB on Gaussian noise:
    // texture peaks just beyond t.)
    const bool siblings = cn > 1 && !keepSpecks;
    const WT tSibling = t / 2, tStrong = t * (WT)1.5;
    // Where impulses are common (three close neighbours needed) on images, most vectors hold a strong
    // impulse: each tested vector stores the side of its strong impulses (rowStrong, 0 elsewhere) and the
    // rule runs over the whole row (siblingsOfRow), without a step per lane. Elsewhere they are rare: the
    // flagged elements are listed (FlagList) and only they are visited.
    const bool eight = offs.size() == 8;
    const bool rowSiblings = siblings && need == 3 && eight && lineEnds;
    std::vector<FlaggedElement> flaggedRow(siblings && !rowSiblings ? run / (size_t)cn + 1 : 1);
    FlagList flagged{flaggedRow.data()};
    // rowStrong is padded by cn - 1 zeros on both sides: the vectors of elementSides read that far
    std::vector<WT> rowSides(rowSiblings ? 2 * run + 2 * (size_t)cn : 0);
    WT* const rowStrong = rowSides.data() + (rowSiblings ? cn - 1 : 0);  // per value: its strong impulse's side, or 0
    WT* const rowElementSide = rowStrong + (rowSiblings ? run + (size_t)cn : 0);  // its element's (siblingsOfRow)
    bool anyStrong = false;                                                       // some rowStrong set in this row
    size_t scalarTests = 0;                              // values settled one at a time (countScalarImpulseTests)
    auto test = [&](const WT* src, WT* dst, size_t v) {  // value v of a row (rows start at an element)
        ++scalarTests;
        const int k = (int)(v % (size_t)cn);
        if (!isImpulse(src + v - k, k, cn, offs, t, need, keepSpecks, lineEnds)) return;
        replace(src + v, dst + v);
        const int side = siblings ? outlierSide(src + v, offs, tStrong, need, lineEnds) : 0;
        if (side == 0) return;
        if (rowSiblings)
            rowStrong[v] = (WT)side, anyStrong = true;
        else
            flagged.append(v - k, side, true);
    };
    // Images (8 neighbours) without keepSpecks test and replace whole vectors (sidesOf8, neighbourMedian8):
    // bounded work per value on any data, noise included; the rest goes value by value (test).
    const bool vectorised = eight && lineEnds && !(keepSpecks && cn > 1);
    const bool sparse = need < 3;  // few impulses (adaptToImpulseDensity): most tested vectors hold none
    // With `vectorised`, every vector that is tested keeps its neighbours' median and its side at the
    // sibling threshold for the sibling test of its row (rowMedian, rowSibling; rowReady per vector), and the
    // sibling test computes them for the vectors that the quick exit skipped.
    typedef typename SortedSimdOf<WT>::V W;  // the vectors of that path: wlanes values
    const int wlanes = (int)W::nlanes, step = vectorised ? wlanes : lanes;
    const size_t vectors = run / (size_t)wlanes;
    std::vector<WT> rowBuffers(vectorised ? 2 * run : 0);
    std::vector<int> rowReadyFlags(vectorised ? vectors : 0);  // int, not uchar: a char store may alias anything
    WT* const rowMedian = rowBuffers.data();
    WT* const rowSibling = rowMedian + (vectorised ? run : 0);
    int* const rowReady = rowReadyFlags.data();
    bool anyReady = false;  // some rowReady set in this row (most rows of a photo have none: no clearing)
    const W half = VectorOf<W>::all((WT)0.5), zero = VectorOf<W>::all(0);
    const std::vector<WT> laneChannels = rowSiblings ? channelsOfLanes<W>(cn) : std::vector<WT>();
    const bool pairs = lineEnds && need == 3;  // see sideOfSorted
    auto testSorted = [&](const WT* src, size_t j, Neighbours8<W>& nb, const W& x) EPF_LAMBDA_INLINE {  // the median
        sortNeighbours8(src + j, offs.data(), nb, pairs);
        const W median = (nb.sorted[3] + nb.sorted[4]) * half;
        if (siblings) {
            v_store(rowMedian + j, median);
            v_store(rowSibling + j, sideOfSorted(src + j, x, nb, offs, tSibling, need, lineEnds, scalarTests));
            rowReady[j / (size_t)wlanes] = 1;
            anyReady = true;
        }
        return median;
    };
    auto siblingOf = [&](const WT* src, WT* dst, size_t u, int side) EPF_LAMBDA_INLINE {
        const size_t base = u - u % (size_t)wlanes;
        if (!vectorised || base + wlanes > run) {
            ++scalarTests;
            if (outlierSide(src + u, offs, tSibling, need, lineEnds) == side) replace(src + u, dst + u);
            return;
        }
        if (!rowReady[base / (size_t)wlanes]) {
            Neighbours8<W> nb;
            testSorted(src, base, nb, VectorOf<W>::load(src + base));
        }
        const WT median = rowMedian[u], kept = dst[u];
        dst[u] = rowSibling[u] == (WT)side ? median : kept;  // a select, not a branch (a coin toss on noise)
    };
    // rowSiblings: the side of each element's first strong channel for all its values, then the rule vector by
    // vector (the same decisions as the list: the side of the element's first flagged channel, in row order)
    auto siblingsOfRow = [&](const WT* src, WT* dst) {
        auto replaceSiblings = [&](size_t j, const W& side) EPF_LAMBDA_INLINE {
            const W inElement = side != zero;
            if (!rowReady[j / (size_t)wlanes]) {  // rare where impulses are common: the quick exit passed it
                if (!v_check_any(inElement)) return;
                Neighbours8<W> nb;
                testSorted(src, j, nb, VectorOf<W>::load(src + j));
            }
            const W hit = inElement & (VectorOf<W>::load(rowSibling + j) == side);
            v_store(dst + j, v_select(hit, VectorOf<W>::load(rowMedian + j), VectorOf<W>::load(dst + j)));
        };
        elementSidesOf<W>(rowStrong, rowElementSide, run, cn, laneChannels.data(), replaceSiblings);
        for (size_t u = vectors * (size_t)wlanes; u < run; ++u)  // the row's tail
            if (rowElementSide[u] != 0) siblingOf(src, dst, u, (int)rowElementSide[u]);
        std::fill(rowStrong + vectors * (size_t)wlanes, rowStrong + run, (WT)0);  // the tail's, set by test
    };
    auto testSiblings = [&](const WT* src, WT* dst) {
        if (anyStrong) siblingsOfRow(src, dst);
        anyStrong = false;
        for (size_t i = 0; i < flagged.count; ++i) {
            const size_t e = flagged.entries[i].element, last = e + (size_t)cn - 1;
            const size_t firstVector = e / (size_t)wlanes, lastVector = last / (size_t)wlanes;
            const WT side = (WT)flagged.entries[i].side;
            // usual case on noise: the element's vectors were tested, no check per channel
            if (vectorised && (lastVector + 1) * (size_t)wlanes <= run && rowReady[firstVector] &&
                rowReady[lastVector]) {
                for (size_t u = e; u <= last; ++u) {
                    const WT median = rowMedian[u], kept = dst[u];
                    dst[u] = rowSibling[u] == side ? median : kept;
                }
                continue;
            }
            for (int c = 0; c < cn; ++c) siblingOf(src, dst, e + c, flagged.entries[i].side);
        }
        flagged.clear();
        if (anyReady && !rowSiblings) std::fill(rowReady, rowReady + rowReadyFlags.size(), 0);
        anyReady = false;
    };
    auto testVector8 = [&](const WT* src, WT* dst, size_t j) EPF_LAMBDA_INLINE {
        // the counting test first: on photos most vectors that miss the quick exit hold no outlier at all
        if (sparse) {
            bool any = false;
            for (int h = 0; h < wlanes; h += lanes) any = any || anyOutlier<8>(src + j + h, offs, vt, need);
            if (!any) return;
        }
        Neighbours8<W> nb;
        const W x = VectorOf<W>::load(src + j), median = testSorted(src, j, nb, x);
        const W impulse = sideOfSorted(src + j, x, nb, offs, t, need, lineEnds, scalarTests) != zero;
        // where impulses are common, whether a vector holds one is a coin toss for the branch predictor
        if (sparse && !v_check_any(impulse)) return;
        v_store(dst + j, v_select(impulse, median, x));
        if (!siblings) return;
        const W strong = sideOfSorted(src + j, x, nb, offs, tStrong, need, lineEnds, scalarTests);
        if (rowSiblings) {
            const W strongSides = v_select(impulse, strong, zero);
            v_store(rowStrong + j, strongSides);
            anyStrong = anyStrong | v_check_any(strongSides != zero);
            return;
        }
        const int flags = v_signmask(impulse & (strong != zero));
        if (flags == 0) return;
        WT strongSide[W::nlanes];
        v_store(strongSide, strong);
        int k = (int)(j % (size_t)cn);  // channel of lane l (one division per vector, not per lane)
        FlagList list = flagged;        // a local copy stays in registers (see FlagList)
        for (int l = 0; l < wlanes; ++l, k = k + 1 == cn ? 0 : k + 1)
            list.append(j + l - k, (int)strongSide[l], flags >> l & 1);
        flagged = list;
    };
    auto testVector = [&](const WT* src, WT* dst, size_t j) EPF_LAMBDA_INLINE {
        if (vectorised) return testVector8(src, dst, j);
        if (!(eight ? anyOutlier<8>(src + j, offs, vt, need) : anyOutlier<0>(src + j, offs, vt, need))) return;
        for (int l = 0; l < lanes; ++l) test(src, dst, j + l);
    };
    // the quick exit of surelyInlier for two vectors at once, with its neighbours' offsets in registers
    // (only used when enabled: without neighbours offs.data() may be null, and null + offset is undefined;
    // found by fuzz/fuzz_epf_filter.cpp)
    const ptrdiff_t* quick = enabled ? offs.data() + offs.size() / 2 - (need - 1) : nullptr;
    // Copies a row two vectors at a time and tests the vectors that miss the quick exit; returns where it
    // stopped. The quick exit inline for every `need` (the second pass over images needs one close
    // neighbour: there almost every vector leaves here, without a call per vector).
    // rowSiblings: the vectors the quick exit settles have no strong impulse and are not tested; the row's
    // every vector is written (here or by testSorted), so rowStrong and rowReady need no clearing per row
    auto untested = [&](size_t j, int n) EPF_LAMBDA_INLINE {
        for (int h = 0; h < n; h += wlanes) v_store(rowStrong + j + h, zero), rowReady[(j + h) / (size_t)wlanes] = 0;
    };
    auto quickPairs = [&](const WT* src, WT* dst) {
        ptrdiff_t n[NEED];
        for (int k = 0; k < NEED; ++k) n[k] = quick[k];
        size_t j = 0;
        for (; j + 2 * lanes <= run; j += 2 * lanes) {
            const typename S::V a = v_load(src + j), b = v_load(src + j + lanes);
            v_store(dst + j, a);  // copied while they are in registers anyway
            v_store(dst + j + lanes, b);
            if (surelyInlierAt<NEED>(src + j, a, vt, n) && surelyInlierAt<NEED>(src + j + lanes, b, vt, n)) {
                if (rowSiblings) untested(j, 2 * lanes);
                continue;
            }
            for (int h = 0; h < 2 * lanes; h += step) testVector(src, dst, j + h);
        }
        return j;
    };
    std::vector<int> margin(radius);  // the line-end exception of outlierSide looks twice as far
    for (int& m : margin) m *= 2;
    forEachRow(out.ext, out.cn, in.ext, in.cn, margin, [&](size_t o, size_t i) {
        WT* dst = out.data + o;
        const WT* src = in.data + i;
        if (!enabled) {
            std::copy(src, src + run, dst);
            return;
        }
        size_t j = quickPairs(src, dst);
        for (; j + step <= run; j += step) {
            std::copy(src + j, src + j + step, dst + j);
            testVector(src, dst, j);
        }
        for (; j < run; ++j) {
            dst[j] = src[j];
            test(src, dst, j);
        }
        testSiblings(src, dst);
    });
    if (scalarTests > 0) countScalarImpulseTests(scalarTests);
}

/** removeImpulses with the close-neighbour count known at compile time (1, 2 or 3): the ranks it reads
    from the sorted neighbours are then fixed, so they stay in registers. */
template <typename WT>
void removeImpulses(const Block<WT>& in, Block<WT>& out, const std::vector<int>& radius, double tau, int closeNeeded,
                    bool keepSpecks) {
    const std::vector<ptrdiff_t> offs = neighbourOffsets(in, radius);
    // one close neighbour is enough only where asked for (the second pass over images); otherwise at least
    // two and at most half the neighbours (closeNeeded is 1, 2 or 3)
    const int need = closeNeeded == 1 ? 1 : std::max(2, std::min(closeNeeded, (int)offs.size() / 2));
    CV_Assert(need >= 1 && need <= 3);
    if (need == 1)
        removeImpulsesNeeding<1>(in, out, radius, offs, tau, keepSpecks);
    else if (need == 2)
        removeImpulsesNeeding<2>(in, out, radius, offs, tau, keepSpecks);
    else
        removeImpulsesNeeding<3>(in, out, radius, offs, tau, keepSpecks);
}

}  // namespace EPF_CPU_NS
}  // namespace detail
}  // namespace epf
}  // namespace cv

#endif
