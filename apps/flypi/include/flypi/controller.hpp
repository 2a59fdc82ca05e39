// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_CONTROLLER_HPP
#define FLYPI_CONTROLLER_HPP

#include <opencv2/core.hpp>

namespace rv {
namespace apps {

/** @brief Gains and limits of FlyPiController (per world axis x, y, z). */
struct FlyPiControllerGains {
    cv::Vec3d kp = cv::Vec3d(3.0, 3.0, 4.0);  //!< 1/s^2: acceleration per metre of position error
    cv::Vec3d kd = cv::Vec3d(2.8, 2.8, 3.2);  //!< 1/s: acceleration per m/s of velocity error
    cv::Vec3d ki = cv::Vec3d(0.4, 0.4, 0.8);  //!< 1/s^3: acceleration per metre-second of integrated error
    double maxIntegral = 0.5;                 //!< m s: the integral of the error is clamped to +-this per axis
    double maxTiltDeg = 30;                   //!< largest commanded tilt of the thrust axis (degrees)
    double maxUpAcc = 5.0;                    //!< m/s^2: largest commanded upward acceleration
    double maxDownAcc = 4.0;                  //!< m/s^2: largest commanded downward acceleration (< g)
    double gravity = 9.81;                    //!< m/s^2
    /** @brief Throws StsBadArg naming the first bad field (negative or non-finite gains, limits out of range). */
    void validate() const;
};

/** @brief What the controller should track at one instant. */
struct ControlReference {
    cv::Vec3d position;      //!< m, world
    cv::Vec3d velocity;      //!< m/s (feed-forward)
    cv::Vec3d acceleration;  //!< m/s^2 (feed-forward)
    double yaw = 0;          //!< rad about world z
};

/** @brief Controller output: the commanded acceleration and the thrust + attitude that realise it. */
struct ControlOutput {
    cv::Vec3d acceleration;  //!< commanded world acceleration after the limits (m/s^2, without gravity)
    double thrust = 0;       //!< mass-normalised collective thrust along body z (m/s^2)
    cv::Matx33d attitude = cv::Matx33d::eye();  //!< commanded body-to-world rotation (body z on the thrust)
    bool saturated = false;                     //!< a limit (tilt or vertical) was active
    cv::Vec3d integral;                         //!< the integrated position error (m s) after this update
};

/** @brief PID position controller with yaw for a quadrotor (FlyPi, thesis 2.1.2): a = a_ref + kp (p_ref - p)
+ kd (v_ref - v) + ki int(p_ref - p), on the estimated position and velocity; the vertical acceleration is limited
to [-maxDownAcc, maxUpAcc] and the horizontal one so that the thrust axis tilts at most maxTiltDeg; the thrust
axis is a + g z, the thrust its length, the heading the reference yaw. Anti-windup: the integral is clamped to
maxIntegral and does not grow on an axis whose command is saturated in the direction of its error.
@code
    FlyPiController c(gains);
    const ControlOutput u = c.update(reference, estimatedPosition, estimatedVelocity, dt);
@endcode */
class FlyPiController {
public:
    explicit FlyPiController(const FlyPiControllerGains& gains = FlyPiControllerGains());
    /** @brief One control step of dt seconds (> 0, <= 1); throws StsBadArg for non-finite inputs or a bad dt. */
    ControlOutput update(const ControlReference& reference, const cv::Vec3d& position, const cv::Vec3d& velocity,
                         double dt);
    /** @brief Clears the integral (e.g. at take-off). */
    void reset() { integral_ = cv::Vec3d(); }
    /** @brief Thrust and attitude realising a world acceleration (without gravity) at a yaw (no limits applied). */
    static void thrustAndAttitude(const cv::Vec3d& acceleration, double yaw, double gravity, double& thrust,
                                  cv::Matx33d& attitude);
    const FlyPiControllerGains& gains() const { return gains_; }

private:
    cv::Vec3d limit(const cv::Vec3d& a, bool& saturated, cv::Vec3b& axisSaturated) const;
    FlyPiControllerGains gains_;
    cv::Vec3d integral_;
};

}  // namespace apps
}  // namespace rv

#endif
