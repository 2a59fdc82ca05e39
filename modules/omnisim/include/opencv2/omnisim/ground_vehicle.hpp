// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_GROUND_VEHICLE_HPP
#define OPENCV_OMNISIM_GROUND_VEHICLE_HPP

#include "opencv2/omnisim/flight.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Physical parameters of GroundVehicle (a differential-drive robot such as the thesis' wheeled robot,
2.2.1). validate() names the first bad field. */
struct CV_EXPORTS GroundVehicleOptions {
    double trackWidth = 0.30;      //!< distance between the wheel contacts (m, > 0)
    double bodyHeight = 0.50;      //!< height of the body (IMU) origin above the ground, above the axle centre (m);
                                   //!< the camera sits Flight::cameraToBody() above it
    double responseTime = 0.15;    //!< 1 / natural frequency of the critically damped response to commands (s, > 0)
    double maxAcceleration = 1.0;  //!< limit of |dv/dt| (m/s^2, > 0)
    double maxSpeed = 3.0;         //!< commands are clamped to |v| <= maxSpeed (m/s, > 0)
    double maxYawRate = 2.0;       //!< ... and |omega| <= maxYawRate (rad/s, > 0)
    /** @brief Lateral skid in turns (s, >= 0): the body slides sideways (to the outside of the turn) at
    lateralSlip * v * omega m/s, i.e. proportionally to the lateral acceleration. Wheels do not see it. */
    double lateralSlip = 0;
    double step = 1e-3;  //!< integration step (s, in (0, 0.01])

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief Speed and yaw-rate command of a ground vehicle. */
struct CV_EXPORTS GroundCommand {
    double speed = 0;    //!< forward speed (m/s)
    double yawRate = 0;  //!< yaw rate (rad/s, counter-clockwise seen from above)
};

/** @brief A planar, non-holonomic ground vehicle (unicycle kinematics of a differential drive) on flat ground
z = 0, simulated from speed and yaw-rate commands.

**Model.** Speed v and yaw rate omega follow the (clamped) commands as critically damped second-order
systems (natural frequency 1 / GroundVehicleOptions::responseTime; |dv/dt| limited), so the acceleration and the
angular acceleration are continuous; the body moves along its heading at v plus the
lateral skid -lateralSlip * v * omega (body y), so without skid its velocity has no lateral or vertical
component (the non-holonomic constraint). Integrated with a fixed step; the history of all steps is kept so
state(t) can be asked for any past time (linear interpolation between steps, velocity and acceleration from
the analytic derivatives of the model).

The body (IMU) frame: x forward, y left, z up, at bodyHeight above the axle centre; roll and pitch are zero.
FlightState gives the body state, so OmniRenderer (with Flight::cameraToBody) and synthesizeImu() work as for
flights. The wheels' ground speeds are v -+ omega * trackWidth / 2 (left, right); their integrals, the wheel
distances, feed WheelEncoder.
*/
class CV_EXPORTS GroundVehicle {
public:
    /** @brief A vehicle at rest at (x, y) on the ground with heading yaw (rad), at time 0. Validates the options. */
    explicit GroundVehicle(const GroundVehicleOptions& options = GroundVehicleOptions(), const Vec2d& start = Vec2d(),
                           double yaw = 0);

    /** @brief Drives for dt seconds (> 0, finite) with a constant command (non-finite commands: StsBadArg). */
    void drive(const GroundCommand& command, double dt);

    /** @brief Current time (s). */
    double time() const;
    /** @brief Body state at time t in [0, time()] (StsBadArg outside). */
    FlightState state(double t) const;
    /** @brief Body state now. */
    FlightState state() const { return state(time()); }
    /** @brief Planar pose at time t: (x, y, yaw). */
    Vec3d planarPose(double t) const;
    /** @brief Distance rolled by the left and right wheel contacts from 0 to t (m, signed). */
    Vec2d wheelDistances(double t) const;
    /** @brief Length of the path of the body from 0 to time() (m). */
    double pathLength() const;
    /** @brief Body poses sampled at rate Hz from 0 to time(). */
    omnieval::Trajectory sample(double rate) const;
    /** @brief The options. */
    const GroundVehicleOptions& options() const { return options_; }

private:
    struct Step {
        double t, x, y, yaw, v, omega, dv, domega, left, right, path;
    };
    GroundVehicleOptions options_;
    std::vector<Step> steps_;
    Step interpolate(double t) const;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
