// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The check of the simulator's options structs: a bad field throws StsBadArg naming the struct, the field, the
// rule and the value ("GroundVehicleOptions.step must be in (0, 0.01], got 0.1").
#ifndef OPENCV_OMNISIM_OPTION_CHECK_HPP
#define OPENCV_OMNISIM_OPTION_CHECK_HPP

#include <opencv2/core.hpp>
#include <cmath>

namespace cv {
namespace omnisim {
namespace detail {

/** `const OptionCheck check("RouteFollowerOptions"); check.positive("lookahead", lookahead);` */
class OptionCheck {
public:
    explicit OptionCheck(const char* options) : options_(options) {}
    /** Throws unless ok (a non-finite value never passes). */
    void operator()(bool ok, const char* field, double value, const char* rule) const {
        if (!ok || !std::isfinite(value))
            CV_Error_(Error::StsBadArg, ("%s.%s must be %s, got %g", options_, field, rule, value));
    }
    /** Throws unless value > 0. */
    void positive(const char* field, double value) const { (*this)(value > 0, field, value, "> 0"); }

private:
    const char* options_;
};

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

#endif
