// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_FLIGHT_HPP
#define OPENCV_OMNISIM_FLIGHT_HPP

#include "opencv2/omnieval/trajectory.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief The synthetic scenes of omni_sim (after thesis 2.3.6 and Fig. 2.21). */
enum class SceneType {
    URBAN_CANYON,  //!< street canyon of textured buildings, 400 m flight along the street
    INDOOR,        //!< furnished room, circle of 3 m diameter flown three times (28.3 m)
    OFFICE_EIGHT   //!< office with obstacles, figure-of-eight of 19.4 m in 38.4 s, landing at the start
};

/** @brief Parses "urban_canyon", "indoor" or "office_eight"; throws StsBadArg naming the value otherwise. */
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

private:
    struct Axis {
        double offset = 0, linear = 0;
        std::vector<Vec3d> waves;  // (amplitude, angular frequency in sigma, phase)
        double eval(double s, int derivative) const;
    };
    SceneType scene_;
    Axis axes_[3];
    double duration_ = 1, ramp_ = 1;
    std::vector<Vec3d> yawTurns_;  // (start, duration, angle)
    Vec3d curve(double s, int derivative) const;
    void timeWarp(double t, double& s, double& ds, double& dds) const;
    Matx33d attitude(double t) const;
    void scaleToLength(double length);
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
