// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_QUADROTOR_HPP
#define OPENCV_OMNISIM_QUADROTOR_HPP

#include "opencv2/omnisim/flight.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Physical parameters of QuadrotorModel (mass-normalised: forces are accelerations). */
struct CV_EXPORTS QuadrotorParams {
    double attitudeTimeConstant = 0.08;  //!< s: the attitude approaches the commanded one as exp(-t / tau)
    double maxBodyRate = 6.0;            //!< rad/s: the attitude loop's rate limit
    double drag = 0.3;                   //!< 1/s: linear drag, a_drag = -drag (v - wind)
    double maxThrust = 2.0 * 9.81;       //!< m/s^2: largest collective thrust (thrust-to-weight 2)
    double maxTiltDeg = 35;              //!< commanded attitudes are tilted at most this much (degrees)
    Vec3d wind;                          //!< mean wind (m/s, world frame)
    double gustSigma = 0;                //!< m/s: standard deviation of the gusts (Ornstein-Uhlenbeck per axis)
    double gustTimeConstant = 1.0;       //!< s: correlation time of the gusts
    double groundHeight = 0;             //!< z of the floor (m): the body rests on it and cannot go below
    double maxStep = 1e-3;               //!< s: longest integration sub-step
    uint64 seed = 1;                     //!< seed of the gusts
    /** @brief Throws StsBadArg naming the first bad field. */
    void validate() const;
};

/** @brief What the flight controller commands: collective thrust along body z and a body attitude. */
struct CV_EXPORTS QuadrotorCommand {
    double thrust = 9.81;               //!< mass-normalised collective thrust (m/s^2), clamped to [0, maxThrust]
    Matx33d attitude = Matx33d::eye();  //!< commanded body-to-world rotation (tilt clamped to maxTiltDeg)
};

/** @brief Rigid-body quadrotor for closed-loop simulation: translational dynamics with the thrust along body z,
gravity (-9.81 z), linear drag against the air (mean wind plus gusts), and an attitude that follows the
commanded one with a first-order response (time constant attitudeTimeConstant, rate-limited), as an inner
attitude loop does. The floor (groundHeight) stops the body: touching it zeroes the velocity (landed).

state() is an omnisim::FlightState (body = IMU frame), so OmniRenderer (camera pose via
Flight::cameraToBody) and ImuSynthesizer work on it unchanged: acceleration and omegaBody are those of the
last sub-step.
@code
    QuadrotorModel quad(QuadrotorParams(), start);
    quad.step(command, 0.005);
    const ImuSample s = imu.sample(quad.state());
@endcode */
class CV_EXPORTS QuadrotorModel {
public:
    /** @brief Starts at rest in the given state (its velocity, acceleration and rate are used as given); throws
    StsBadArg for bad parameters, a non-finite state or a start below the floor. */
    QuadrotorModel(const QuadrotorParams& params, const FlightState& initial);

    /** @brief Advances by dt seconds (finite, > 0, <= 1) under the command, in sub-steps of at most maxStep.
    Throws StsBadArg for a bad dt or a non-finite command. */
    void step(const QuadrotorCommand& command, double dt);

    /** @brief True state after the last step. */
    const FlightState& state() const { return state_; }
    /** @brief Whether the body rests on the floor. */
    bool onGround() const { return onGround_; }
    /** @brief Air velocity (wind plus gust) of the last sub-step. */
    Vec3d air() const { return params_.wind + gust_; }
    /** @brief The parameters. */
    const QuadrotorParams& params() const { return params_; }
    /** @brief The command with thrust and tilt clamped as the model applies them. */
    QuadrotorCommand limited(const QuadrotorCommand& command) const;

private:
    void subStep(const QuadrotorCommand& command, double dt);
    QuadrotorParams params_;
    FlightState state_;
    Vec3d gust_;
    RNG rng_;
    bool onGround_ = false;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
