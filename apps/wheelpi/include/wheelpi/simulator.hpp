// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_SIMULATOR_HPP
#define ROBOVISION_WHEELPI_SIMULATOR_HPP

#include "wheelpi/config.hpp"
#include "opencv2/omnicam/polynomial_camera.hpp"
#include "opencv2/omnisim/imu_synthesizer.hpp"
#include "opencv2/omnisim/renderer.hpp"
#include <memory>

namespace rv {
namespace apps {

/** @brief One sensor reading of the simulated robot, in time order. */
struct SimulatedReading {
    enum Kind { IMU, WHEELS, FRAME };
    Kind kind = IMU;                        //!< which members hold the data
    double t = 0;                           //!< time (s)
    cv::omnidata::ImuSample imu;            //!< IMU
    cv::omnidata::WheelSample wheels;       //!< WHEELS
    cv::Mat image;                          //!< FRAME: rendered from the true camera pose
    cv::omnieval::StampedPose cameraTruth;  //!< FRAME: the true camera-to-world pose
};

/** @brief The simulated WheelPi robot: a GroundVehicle in an omnisim scene with the omni camera (rendered from
the true state, Flight::cameraToBody rig), the IMU (omnisim::ImuSynthesizer, 200 Hz) and the wheel encoders.
drive() advances the vehicle and returns what the sensors produced meanwhile, merged in time order (IMU
before wheels before frames at equal times). */
class WheelPiSimulator {
public:
    /** @brief The robot at rest at start with heading yaw (rad); throws StsBadArg for a bad simulation config. */
    WheelPiSimulator(const WheelPiSimulation& config, const cv::Vec2d& start, double yaw);
    ~WheelPiSimulator();

    /** @brief Drives dt seconds with a command; returns the readings with times in (previous time, new time]. */
    std::vector<SimulatedReading> drive(const cv::omnisim::GroundCommand& command, double dt);

    /** @brief The true vehicle (its whole history). */
    const cv::omnisim::GroundVehicle& vehicle() const;
    /** @brief The camera calibration the estimator gets: Eq. 2.11 fitted to the mirror, as omni_sim writes it. */
    const cv::omnicam::PolynomialCamera& calibration() const;
    /** @brief The valid-pixel mask of the renderer. */
    const cv::Mat& mask() const;
    /** @brief Wall time spent rendering so far (s). */
    double renderSeconds() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/** @brief Gives a reading to the pipeline (feedImu, feedWheels or feedImage); returns the frame's estimate for a
FRAME, null otherwise. */
const WheelPiEstimate* feedReading(WheelPiPipeline& pipeline, const SimulatedReading& reading);

}  // namespace apps
}  // namespace rv

#endif
