// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Auto-exposure with a first-order lag in log gain (issue #19).
#include "precomp.hpp"

namespace cv {
namespace omnisim {

AutoExposure::AutoExposure(const SensorModel& model) : model_(model) {
    model.validate();
    gain_ = std::min(model.maxGain, std::max(model.minGain, 1.0));
}

void AutoExposure::update(double meanLevel, double dt) {
    if (!(meanLevel >= 0 && std::isfinite(meanLevel)))
        CV_Error_(Error::StsBadArg, ("AutoExposure::update: meanLevel must be >= 0, got %g", meanLevel));
    if (!(dt > 0 && std::isfinite(dt)))
        CV_Error_(Error::StsBadArg, ("AutoExposure::update: dt must be > 0, got %g", dt));
    const double wanted = meanLevel > 0 ? gain_ * model_.targetLevel / meanLevel : model_.maxGain;
    const double alpha = model_.exposureLag > 0 ? 1 - std::exp(-dt / model_.exposureLag) : 1.0;
    const double logGain = std::log(gain_) + alpha * (std::log(wanted) - std::log(gain_));
    gain_ = std::min(model_.maxGain, std::max(model_.minGain, std::exp(logGain)));
}

}  // namespace omnisim
}  // namespace cv
