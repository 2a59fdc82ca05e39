// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_IMU_SYNTHESIZER_HPP
#define OPENCV_OMNISIM_IMU_SYNTHESIZER_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnisim/flight.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Streaming IMU synthesis: one sample per call from a true body state, with the Kalibr noise model
(white noise sigma sqrt(rate), bias random walk sigma_b / sqrt(rate) per sample). synthesizeImu() is this class
run over a Flight; a closed-loop simulation (QuadrotorModel) calls it after every step. */
class CV_EXPORTS ImuSynthesizer {
public:
    /** @brief rate (Hz, > 0) sets the noise per sample; throws StsBadArg for a bad rate or negative densities. */
    ImuSynthesizer(double rate, const omnidata::ImuNoise& noise, uint64 seed = 1, double timeOffset = 0);
    /** @brief The sample of a state: gyro = omegaBody + bias + noise, acc = R^T (a + g) + bias + noise; the biases
    then take one random-walk step. The timestamp is state.t + timeOffset. */
    omnidata::ImuSample sample(const FlightState& state);
    /** @brief Current gyro bias (rad/s). */
    Vec3d gyroBias() const { return bg_; }
    /** @brief Current accelerometer bias (m/s^2). */
    Vec3d accBias() const { return ba_; }

private:
    Vec3d gauss3(double sigma);
    omnidata::ImuNoise noise_;
    RNG rng_;
    double sqrtRate_, timeOffset_;
    Vec3d bg_, ba_;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
