// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_ROUTE_FOLLOWER_HPP
#define OPENCV_OMNISIM_ROUTE_FOLLOWER_HPP

#include "opencv2/omnisim/ground_vehicle.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Options of RouteFollower; validate() names the first bad field. */
struct CV_EXPORTS RouteFollowerOptions {
    double lookahead = 1.0;               //!< pure-pursuit look-ahead distance along the route (m, > 0)
    double cruiseSpeed = 1.5;             //!< speed on straight parts (m/s, > 0)
    double maxLateralAcceleration = 0.8;  //!< v^2 * curvature is kept below this (m/s^2, > 0)
    double deceleration = 0.4;            //!< planned deceleration towards the goal (m/s^2, > 0)
    double goalTolerance = 0.05;          //!< the route is finished within this distance of the goal (m, > 0)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief Pure-pursuit controller along a polyline of waypoints (Coulter's pure pursuit), with a speed that
respects a lateral-acceleration limit and stops at the last waypoint.

The route is resampled at 5 cm or less. The controller tracks its progress along the route locally (it searches
the nearest route point only a few metres around the last one), so a loop that ends where it starts is
followed to its end. command() takes the pose the caller believes in: in the closed loop the estimated pose.
*/
class CV_EXPORTS RouteFollower {
public:
    /** @brief Needs at least two waypoints, finite, consecutive ones at least 1 cm apart (StsBadArg otherwise). */
    RouteFollower(const std::vector<Vec2d>& waypoints, const RouteFollowerOptions& options = RouteFollowerOptions());

    /** @brief Command for the vehicle at (position, yaw); updates the progress. Non-finite input: StsBadArg. */
    GroundCommand command(const Vec2d& position, double yaw);

    /** @brief True once the vehicle came within goalTolerance of the last waypoint after passing the route. */
    bool finished() const { return finished_; }
    /** @brief Distance along the route of the nearest route point (m). */
    double progress() const;
    /** @brief Route length (m). */
    double length() const;
    /** @brief Distance from a point to the route near the current progress (m): the cross-track error. */
    double crossTrackError(const Vec2d& position) const;
    /** @brief The resampled route. */
    const std::vector<Vec2d>& route() const { return route_; }

private:
    RouteFollowerOptions options_;
    std::vector<Vec2d> route_;
    std::vector<double> curvature_;  // |curvature| at each route point (1/m)
    std::vector<double> arc_;        // distance along the route of each route point (m)
    size_t nearest_ = 0;
    bool finished_ = false;
    size_t nearestAround(const Vec2d& position) const;
};

/** @brief The standard ground routes of omni_sim --vehicle ground (start at the first waypoint, heading to
the second, end at the start): urban_canyon: a 200 m loop along the street (two straights of 90.58 m at
y = -3 and y = +3 m joined by two half circles of 3 m radius, counter-clockwise); indoor: the 3 m diameter
circle of the indoor flight, driven twice (18.85 m). Throws StsBadArg for office_eight (no ground route). */
CV_EXPORTS std::vector<Vec2d> groundRoute(SceneType scene);

/** @brief Drives a vehicle along a route with the true pose in the loop: at rest for startPause seconds (so an
IMU can initialise at rest), then RouteFollower commands at controlRate Hz until the route is finished (plus
two seconds to come to rest) or maxDuration seconds passed. What omni_sim --vehicle ground records. Throws StsBadArg for
bad rates or durations and StsError if the route was not finished in maxDuration. */
CV_EXPORTS GroundVehicle driveRoute(const std::vector<Vec2d>& waypoints,
                                    const GroundVehicleOptions& vehicle = GroundVehicleOptions(),
                                    const RouteFollowerOptions& follower = RouteFollowerOptions(),
                                    double controlRate = 50, double startPause = 1.0, double maxDuration = 1000);

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
