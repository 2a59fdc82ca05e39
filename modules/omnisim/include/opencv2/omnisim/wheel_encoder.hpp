// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_WHEEL_ENCODER_HPP
#define OPENCV_OMNISIM_WHEEL_ENCODER_HPP

#include "opencv2/omnidata/wheels.hpp"
#include "opencv2/omnisim/ground_vehicle.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Wheel encoder model; validate() names the first bad field. */
struct CV_EXPORTS WheelEncoderOptions {
    double rate = 50;               //!< samples per second (Hz, > 0)
    int ticksPerRevolution = 1024;  //!< encoder resolution (>= 1)
    double wheelRadius = 0.05;      //!< wheel radius (m, > 0): converts ticks to rim distance
    /** @brief Longitudinal slip (fraction, in [0, 0.5]): the wheels turn this much faster than their contacts
    move over the ground (traction slip), so the encoders over-read the distance by 1 + slip. */
    double longitudinalSlip = 0;
    double speedNoise = 0.005;  //!< white noise on each reported speed of a turning wheel (m/s, >= 0): timing
                                //!< jitter of the counts (a wheel at rest reads 0)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief Reads the wheel encoders of a GroundVehicle: at every 1 / rate seconds it counts the ticks each
wheel turned since the previous sample (the wheel angle is (1 + slip) times the contact distance over the
radius; ticks are its floor, so the count is quantised but never drifts) and reports the mean rim speed
ticks * 2 pi r / N / dt, plus the speed noise. Samples start at time 1 / rate.
*/
class CV_EXPORTS WheelEncoder {
public:
    /** @brief Validates the options. */
    explicit WheelEncoder(const WheelEncoderOptions& options = WheelEncoderOptions(), uint64 seed = 1);
    /** @brief The samples with times up to vehicle.time() that were not read yet, in time order. */
    std::vector<omnidata::WheelSample> readUpTo(const GroundVehicle& vehicle);
    /** @brief The options. */
    const WheelEncoderOptions& options() const { return options_; }

private:
    WheelEncoderOptions options_;
    RNG rng_;
    long next_ = 1;
    Vec2d lastTicks_;
    double speed(double ticks, double ticksPerMetreSecond);
};

/** @brief All encoder samples of a driven vehicle (WheelEncoder over the whole history). */
CV_EXPORTS std::vector<omnidata::WheelSample> synthesizeWheels(
    const GroundVehicle& vehicle, const WheelEncoderOptions& options = WheelEncoderOptions(), uint64 seed = 1);

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
