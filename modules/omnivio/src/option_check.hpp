// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The one check of the estimator's options structs (issue #16): a bad field throws StsBadArg naming the struct,
// the field, the rule and the value.
#ifndef OPENCV_OMNIVIO_OPTION_CHECK_HPP
#define OPENCV_OMNIVIO_OPTION_CHECK_HPP

#include <opencv2/core.hpp>
#include <cmath>

namespace cv {
namespace omnivio {
namespace detail {

/** Checks the fields of one options struct: `OptionCheck check("ImuEkfOptions"); check(x > 0, "x", x, "> 0");`
throws "ImuEkfOptions.x must be > 0, got -1". */
class OptionCheck {
public:
    explicit OptionCheck(const char* options) : options_(options) {}
    /** Throws unless ok. */
    void operator()(bool ok, const char* field, double value, const char* rule) const {
        if (!ok) CV_Error_(Error::StsBadArg, ("%s.%s must be %s, got %g", options_, field, rule, value));
    }
    /** Throws unless value is finite and > 0. */
    void positive(const char* field, double value) const {
        (*this)(value > 0 && std::isfinite(value), field, value, "> 0");
    }

private:
    const char* options_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
