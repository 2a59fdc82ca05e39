// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_APPS_MISSION_HPP
#define ROBOVISION_APPS_MISSION_HPP

#include "robovision/apps/config_reader.hpp"
#include <string>
#include <vector>

namespace rv {
namespace apps {

/** @brief Axis-aligned box of the world (metres) a robot may be commanded to. */
struct WorldBounds {
    cv::Vec3d lo = cv::Vec3d(-1e3, -1e3, -1e3);  //!< smallest x, y, z
    cv::Vec3d hi = cv::Vec3d(1e3, 1e3, 1e3);     //!< largest x, y, z
    /** @brief Whether p lies inside (borders included). */
    bool contains(const cv::Vec3d& p) const;
    /** @brief Reads "min: [x, y, z]" and "max: [x, y, z]" of a config section; StsBadArg (file and key) unless
    min < max on every axis. */
    static WorldBounds read(const ConfigReader& section);
};

/** @brief One goal of a mission. */
struct Waypoint {
    cv::Vec3d position;       //!< goal position in the world (metres)
    double yawDeg = 0;        //!< goal heading (degrees, about world z, 0 = along x)
    double hoverSeconds = 0;  //!< time to stay at the goal once reached
    double tolerance = 0.1;   //!< the goal counts as reached within this distance (metres)
};

/** @brief A mission: waypoints flown (or driven) in order. */
struct Mission {
    std::string name;                 //!< "name" of the file ("" if absent)
    double speed = 0;                 //!< cruise speed between waypoints (m/s); 0: the app's default
    std::vector<Waypoint> waypoints;  //!< at least one
};

/** @brief Reads a mission file (YAML):
@code
    name: square
    speed: 0.5           # optional, m/s
    hover: 1.0           # optional default hover seconds of every waypoint
    tolerance: 0.10      # optional default tolerance (metres)
    waypoints:
      - { x: 0.0, y: 0.0, z: 1.0, yaw: 0 }
      - { x: 1.0, y: 0.0, z: 1.0, yaw: 90, hover: 2.0, tolerance: 0.05 }
@endcode
Throws StsBadArg naming the file and the key ("waypoints[2].z") for a missing or empty waypoint list, a missing
coordinate, a non-finite value (.nan, .inf), a negative hover or tolerance, and a waypoint outside bounds
(unreachable: the message gives the bounds). */
Mission loadMission(const std::string& file, const WorldBounds& bounds);

}  // namespace apps
}  // namespace rv

#endif
