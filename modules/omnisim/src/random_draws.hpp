// Random draws in a fixed order for the simulator. The order in which a function's (or a constructor's)
// arguments are evaluated is unspecified: GCC evaluates them last to first, clang first to last, so
// `Vec3d(rng.gaussian(s), rng.gaussian(s), rng.gaussian(s))` gave other noise, gusts and scenes for the same seed
// with each compiler (found with the clang sanitizer build; see modules/secperc/src/random_draws.hpp). These keep
// the order of the GCC builds the READMEs' flights and figures were made with, on every compiler.
#ifndef OPENCV_OMNISIM_RANDOM_DRAWS_HPP
#define OPENCV_OMNISIM_RANDOM_DRAWS_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace omnisim {
namespace detail {

/** Three independent N(0, sigma^2) components; the last one is drawn first. */
inline Vec3d gaussianVec3(RNG& rng, double sigma) {
    Vec3d v;
    for (int i = 2; i >= 0; --i) v[i] = rng.gaussian(sigma);
    return v;
}

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

#endif
