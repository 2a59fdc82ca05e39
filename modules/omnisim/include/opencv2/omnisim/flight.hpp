// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_FLIGHT_HPP
#define OPENCV_OMNISIM_FLIGHT_HPP

#include "opencv2/omnieval/trajectory.hpp"
#include <memory>

namespace cv {
namespace omnisim {
namespace detail {
class SpeedHeadingPath;
}

//! @addtogroup omnisim
//! @{

/** @brief The synthetic scenes of omni_sim (after thesis 2.3.6 and Fig. 2.21). */
enum class SceneType {
    URBAN_CANYON,  //!< street canyon of textured buildings, 400 m flight along the street
    INDOOR,        //!< furnished room, circle of 3 m diameter flown three times (28.3 m)
    OFFICE_EIGHT,  //!< office with obstacles, figure-of-eight of 19.4 m in 38.4 s, landing at the start
    URBAN_LOOP,    //!< street grid, closed loop of about 1 km with 90 degree turns, speed changes and a stop (#19)
    FAST_YAW       //!< office figure-of-eight with fast yaw turns (body rate peaking at 180.3 deg/s, issue #19)
};

/** @brief Parses "urban_canyon", "indoor", "office_eight", "urban_loop" or "fast_yaw"; throws StsBadArg naming the
value otherwise. */
CV_EXPORTS SceneType parseScene(const std::string& name);
/** @brief The name parseScene() reads. */
CV_EXPORTS std::string sceneName(SceneType scene);

/** @brief Kinematic state of the body (IMU) frame at one instant; world frame z up, gravity -9.81 z. */
struct CV_EXPORTS FlightState {
    double t = 0;        //!< time (s)
    Vec3d position;      //!< body position in the world
    Matx33d R;           //!< body-to-world rotation
    Vec3d velocity;      //!< world velocity
    Vec3d acceleration;  //!< world acceleration (without gravity)
    Vec3d omegaBody;     //!< angular rate in the body frame (rad/s)
};

/** @brief Smooth quadrotor flight of a scene.

URBAN_LOOP is built differently: a route through the street grid (urbanLoopBlockSize() between streets) flown at
3.5 m as phases in which the speed and the heading each change by a quintic smoothstep (so speed and heading are
C^2 and the position C^3): 2 s at rest, the legs of 4, 2, 2, 2, 2 and 4 blocks with 90 degree turns (4 left,
one right) flown at 4 m/s over 4 s, cruise speeds of 8-10 m/s, a stop of 4 s in the fifth leg, and 2 s at
rest on the start point. FAST_YAW is the office figure-of-eight with five yaw turns (addYawTurn) that bring the
body rate to 180.3 deg/s at its peak (measured; issue #19 asks for up to 180).

The path is a sum of sinusoids c(sigma), sigma in [0, 1], flown with a speed profile that rises and falls
with quintic smoothsteps (position C^3, so acceleration and angular rate are continuous; the flight starts
and ends at rest). Yaw follows the path tangent; roll and pitch tilt the thrust axis onto a + g, like a
quadrotor. Positions, velocities and accelerations are analytic; the angular rate is the central
difference of the analytic attitude with a 1e-4 s step.
*/
class CV_EXPORTS Flight {
public:
    /** @brief The flight of a scene (the path does not depend on the scene seed). */
    explicit Flight(SceneType scene);

    /** @brief Duration (s). */
    double duration() const { return duration_; }
    /** @brief Analytic path length (metres, numerically integrated). */
    double pathLength() const;
    /** @brief Scene of this flight. */
    SceneType scene() const { return scene_; }

    /** @brief State of the body at time t; throws StsBadArg outside [0, duration]. */
    FlightState state(double t) const;

    /** @brief Body poses sampled at rate Hz from 0 to the duration. */
    omnieval::Trajectory sample(double rate) const;

    /** @brief Adds a sudden yaw turn (issue #17's degraded case): from `start` the body turns by `angle` radians
    about its own z axis (the thrust axis, so the path and the thrust stay as they were) within `duration`
    seconds, with a quintic smoothstep (peak rate 1.875 angle / duration). The IMU synthesised from the flight
    sees it. Turns add up; throws StsBadArg for a non-finite angle, duration <= 0 or a start outside the flight. */
    void addYawTurn(double start, double duration, double angle);

    /** @brief Camera-to-body transform used by omni_sim (camera 8 cm above the IMU, axes aligned). */
    static void cameraToBody(Matx33d& R_BC, Vec3d& t_BC);
    /** @brief Distance between neighbouring streets of the URBAN_LOOP grid (metres; streets along x and y at
    multiples of it, the loop between (0, 0) and 4 blocks). */
    static double urbanLoopBlockSize();

private:
    struct Axis {
        double offset = 0, linear = 0;
        std::vector<Vec3d> waves;  // (amplitude, angular frequency in sigma, phase)
        double eval(double s, int derivative) const;
    };
    SceneType scene_;
    Axis axes_[3];
    double duration_ = 1, ramp_ = 1;
    std::vector<Vec3d> yawTurns_;                            // (start, duration, angle)
    std::shared_ptr<const detail::SpeedHeadingPath> route_;  // URBAN_LOOP; the sinusoids otherwise
    Vec3d curve(double s, int derivative) const;
    void motion(double t, Vec3d& position, Vec3d& velocity, Vec3d& acceleration, Vec3d& tangent) const;
    void timeWarp(double t, double& s, double& ds, double& dds) const;
    Matx33d attitude(double t) const;
    void scaleToLength(double length);
    void addFastYawTurns();
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
