// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_MISSION_PATH_HPP
#define FLYPI_MISSION_PATH_HPP

#include "flypi/controller.hpp"
#include "robovision/apps/mission.hpp"
#include <vector>

namespace rv {
namespace apps {

/** @brief The commanded path of a mission: a timed, smooth reference from the start through the waypoints.

Each leg between two waypoints is a quintic polynomial in time (position, velocity and acceleration continuous).
A waypoint with hover time (and the last one) is an end at rest, held for its hover seconds; one without is
passed at speed, with a Catmull-Rom velocity (the chord of its neighbours over the two leg durations). A leg takes
length / speed seconds, times 1.875 / 1.44 / 1 with two / one / no ends at rest (so its peak speed stays near the
cruise speed), and at least minLegSeconds. Yaw moves from waypoint to waypoint along the shorter way, at rest at
each waypoint's end (quintic, same timing). */
class MissionPath {
public:
    /** @brief start: where the flight starts (e.g. on the floor below the first waypoint) with its yaw (rad);
    speed (m/s, > 0) is used when the mission gives none. Throws StsBadArg for a mission without waypoints or
    non-finite input. */
    MissionPath(const Mission& mission, const cv::Vec3d& start, double startYaw, double speed,
                double minLegSeconds = 1.0);

    /** @brief Reference at time t (s from the start; before 0 the start, after duration() the last waypoint). */
    ControlReference at(double t) const;
    /** @brief Time at which the last hover ends. */
    double duration() const { return legs_.empty() ? 0 : legs_.back().end + legs_.back().hold; }
    /** @brief Time window [arrive, arrive + hover] of waypoint i (arrival = end of its leg). */
    void waypointWindow(size_t i, double& arrive, double& leave) const;
    /** @brief Number of waypoints. */
    size_t waypoints() const { return legs_.size(); }

private:
    struct Leg {
        double begin = 0, end = 0, hold = 0;  // leg from begin to end, then hold at its goal
        cv::Vec3d p0, v0, p1, v1;
        double yaw0 = 0, yaw1 = 0;
    };
    std::vector<Leg> legs_;
};

}  // namespace apps
}  // namespace rv

#endif
