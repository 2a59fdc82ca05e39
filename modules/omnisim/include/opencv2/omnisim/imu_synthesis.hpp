// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_IMU_SYNTHESIS_HPP
#define OPENCV_OMNISIM_IMU_SYNTHESIS_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnisim/flight.hpp"
#include "opencv2/omnisim/ground_vehicle.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Samples the IMU of a flight.
@param flight the flight.
@param rate sample rate (Hz, > 0; omni_sim uses 200).
@param noise noise model.
@param seed random seed of the noise.
@param timeOffset added to every IMU timestamp (the IMU clock runs ahead by this many seconds). */
CV_EXPORTS std::vector<omnidata::ImuSample> synthesizeImu(const Flight& flight, double rate,
                                                          const omnidata::ImuNoise& noise, uint64 seed = 1,
                                                          double timeOffset = 0);

/** @brief Samples the IMU of a ground vehicle over its driven history, from time 0 to vehicle.time(). */
CV_EXPORTS std::vector<omnidata::ImuSample> synthesizeImu(const GroundVehicle& vehicle, double rate,
                                                          const omnidata::ImuNoise& noise, uint64 seed = 1,
                                                          double timeOffset = 0);

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
