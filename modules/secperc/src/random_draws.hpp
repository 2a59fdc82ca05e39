// Random draws in a fixed order for the synthetic scenes. The order in which a function's (or a constructor's)
// arguments are evaluated is unspecified: GCC evaluates them last to first, clang first to last, so
// `Vec2d(rng.uniform(..), rng.uniform(..))` gave a different scene for the same seed with each compiler (found by
// the clang sanitizer build: seed 4 of put_on_top became another scene). These draw the last component first, the
// order of the GCC builds the tests' seeds and the READMEs' figures were made with, on every compiler.
#ifndef OPENCV_SECPERC_RANDOM_DRAWS_HPP
#define OPENCV_SECPERC_RANDOM_DRAWS_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace secperc {
namespace detail {

/** A point with x uniform in [x0, x1) and y uniform in [y0, y1); y is drawn first. */
inline cv::Vec2d uniformXY(cv::RNG& rng, double x0, double x1, double y0, double y1) {
    const double y = rng.uniform(y0, y1);
    const double x = rng.uniform(x0, x1);
    return cv::Vec2d(x, y);
}

/** An object colour, each channel uniform in [30, 230); the last channel is drawn first. */
inline cv::Vec3b randomColour(cv::RNG& rng) {
    cv::Vec3b c;
    for (int i = 2; i >= 0; --i) c[i] = (uchar)rng.uniform(30, 230);
    return c;
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif
