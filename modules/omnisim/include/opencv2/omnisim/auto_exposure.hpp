// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_AUTO_EXPOSURE_HPP
#define OPENCV_OMNISIM_AUTO_EXPOSURE_HPP

#include "opencv2/omnisim/renderer.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Auto-exposure with a lag (issue #19): the gain follows the one that would bring the frame's mean level to
SensorModel::targetLevel as a first-order lag in log gain, log g += (1 - exp(-dt / exposureLag)) (log g* - log g),
clamped to [minGain, maxGain]; so after a brightness step the frames are too bright or too dark for about
exposureLag seconds, as with a real camera.
@code
    AutoExposure ae(options.sensor);
    renderer.renderExposure(scene, poses, ae.gain(), image, &mean);
    ae.update(mean, 1.0 / rate);
@endcode */
class CV_EXPORTS AutoExposure {
public:
    /** @brief Starts at gain 1 (clamped); throws StsBadArg for a bad model. */
    explicit AutoExposure(const SensorModel& model);
    /** @brief The gain for the next frame. */
    double gain() const { return gain_; }
    /** @brief Updates from the mean level measured at the current gain over dt seconds (finite, > 0); a mean of 0
    (a black frame) moves towards maxGain. Throws StsBadArg for a negative or non-finite mean or a bad dt. */
    void update(double meanLevel, double dt);

private:
    SensorModel model_;
    double gain_ = 1;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
