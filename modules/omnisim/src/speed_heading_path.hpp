// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// A planar path flown as phases in which the speed and the heading each move by a quintic smoothstep (issue #19's
// urban_loop): speed and heading are C^2, so velocity is C^2 and position C^3, and the synthesised IMU integrates
// back to the path.
#ifndef OPENCV_OMNISIM_SPEED_HEADING_PATH_HPP
#define OPENCV_OMNISIM_SPEED_HEADING_PATH_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnisim {
namespace detail {

class SpeedHeadingPath {
public:
    /** Starts at rest at `start` (z is the constant altitude) with heading `heading` (radians from +x). */
    SpeedHeadingPath(const Vec3d& start, double heading);

    /** Appends a phase of `duration` s in which the speed moves from the current one to `speed` and the heading
    turns by `turn` radians, both by a smoothstep. */
    void add(double duration, double speed, double turn);
    /** Freezes the path: tabulates positions (call before position()). */
    void finish();

    double duration() const { return phases_.empty() ? 0 : phases_.back().start + phases_.back().duration; }
    double speed() const { return phases_.empty() ? 0 : phases_.back().speed1; }
    double heading() const { return phases_.empty() ? heading0_ : phases_.back().heading1; }
    /** Distance flown during the whole path (analytic for speed phases, quadrature in turns). */
    double length() const;

    /** Speed u, its derivative, heading psi and its first two derivatives at time t. */
    void profile(double t, double& u, double& du, double& psi, double& dpsi, double& ddpsi) const;
    Vec3d position(double t) const;
    Vec3d velocity(double t) const;
    Vec3d acceleration(double t) const;
    /** Horizontal unit vector of the heading at t (defined at rest too). */
    Vec3d headingVector(double t) const;

private:
    struct Phase {
        double start, duration, speed0, speed1, heading0, heading1;
    };
    Vec3d start_;
    double heading0_;
    std::vector<Phase> phases_;
    std::vector<Vec3d> table_;  // position every kTableStep seconds
    Vec3d integrate(double t0, double t1) const;
};

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

#endif
