// Random vectors drawn in a fixed order. The order in which a function's (or a constructor's) arguments are
// evaluated is unspecified: GCC evaluates them last to first, clang first to last, so
// `Vec3d(rng.gaussian(s), rng.gaussian(s), rng.gaussian(s))` gives other numbers for the same seed with each
// compiler (found by the clang sanitizer build: an EKF test's noise realisation, and with it its result, changed).
// These draw the LAST component first, the order of the GCC builds the tests' seeds and the READMEs' figures were
// made with, on every compiler. (modules/omnisim and modules/secperc keep private copies for their library code,
// which must not depend on robovision_common.)
#ifndef ROBOVISION_RANDOM_DRAWS_HPP
#define ROBOVISION_RANDOM_DRAWS_HPP

#include <opencv2/core.hpp>

namespace rv {

/** A vector of independent N(0, sigma[i]^2) components; the last one is drawn first. A component with sigma 0 is
 *  0 and takes no draw (as a constant argument of the constructor call this replaces did not). */
template <typename T, int n>
cv::Vec<T, n> gaussianVec(cv::RNG& rng, const cv::Vec<T, n>& sigma) {
    cv::Vec<T, n> v;
    for (int i = n - 1; i >= 0; --i) v[i] = sigma[i] == 0 ? T(0) : (T)rng.gaussian(sigma[i]);
    return v;
}

/** Three independent N(0, sigma^2) components; the last one is drawn first. */
inline cv::Vec3d gaussianVec3(cv::RNG& rng, double sigma) { return gaussianVec(rng, cv::Vec3d::all(sigma)); }

/** A vector with component i uniform in [lo[i], hi[i]) (RNG::uniform of T); the last one is drawn first. A
 *  component with lo[i] == hi[i] is that value and takes no draw (a constant argument of the constructor call this
 *  replaces did not; RNG::uniform of doubles would). */
template <typename T, int n>
cv::Vec<T, n> uniformVec(cv::RNG& rng, const cv::Vec<T, n>& lo, const cv::Vec<T, n>& hi) {
    cv::Vec<T, n> v;
    for (int i = n - 1; i >= 0; --i) v[i] = lo[i] == hi[i] ? lo[i] : rng.uniform(lo[i], hi[i]);
    return v;
}

/** Three components uniform in [lo, hi); the last one is drawn first. */
inline cv::Vec3d uniformVec3(cv::RNG& rng, double lo, double hi) {
    return uniformVec(rng, cv::Vec3d::all(lo), cv::Vec3d::all(hi));
}

}  // namespace rv

#endif
