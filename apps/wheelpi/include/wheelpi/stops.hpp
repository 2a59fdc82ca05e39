// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_WHEELPI_STOPS_HPP
#define ROBOVISION_WHEELPI_STOPS_HPP

#include "opencv2/omnisim/route_follower.hpp"
#include <vector>

namespace rv {
namespace apps {

/** @brief A route with stops: waypoints and, per waypoint, the seconds the robot stands still there (0: it
drives through; the first waypoint's hold is not used, the robot starts at rest anyway, nor the last one's). */
struct StopRoute {
    std::vector<cv::Vec2d> waypoints;  //!< x, y (m)
    std::vector<double> holds;         //!< one per waypoint (s, >= 0)
};

/** @brief The waypoints with a stop of `seconds` every `everyMetres` along the polyline (at 1 x, 2 x, ... that
distance, strictly before its end; a stop within 1 cm of a waypoint is put on that waypoint). everyMetres <= 0
or seconds == 0: no stops. Throws StsBadArg for fewer than two waypoints, a non-finite value or seconds < 0. */
StopRoute addStops(const std::vector<cv::Vec2d>& waypoints, double everyMetres, double seconds);

/** @brief Pure pursuit (omnisim::RouteFollower) leg by leg between the stops of a StopRoute: it brakes to a stop
at every waypoint with a hold (the follower's planned deceleration), commands zero speed for the hold, then
drives the next leg. A real street robot stops at crossings; the stops are where WheelPi's standstill updates
observe the gyro bias. */
class StopAndGoFollower {
public:
    /** @brief Throws StsBadArg for holds of another length than the waypoints, a negative or non-finite hold,
    and what RouteFollower rejects. */
    StopAndGoFollower(const StopRoute& route, const cv::omnisim::RouteFollowerOptions& options);
    /** @brief Command for the vehicle at (position, yaw) at time t (s, not decreasing). */
    cv::omnisim::GroundCommand command(const cv::Vec2d& position, double yaw, double t);
    /** @brief True once the last leg is finished. */
    bool finished() const { return finished_; }
    /** @brief Cross-track error against the current leg (m). */
    double crossTrackError(const cv::Vec2d& position) const;
    /** @brief The heading of the route at its start (rad). */
    double startYaw() const;
    /** @brief Stops made so far. */
    int stops() const { return stops_; }

private:
    std::vector<cv::omnisim::RouteFollower> legs_;
    std::vector<double> legHolds_;  // the hold after each leg
    size_t leg_ = 0;
    double holdUntil_ = -1;
    bool holding_ = false, finished_ = false;
    int stops_ = 0;
};

/** @brief omnisim::driveRoute with stops: the vehicle at rest for startPause seconds, then StopAndGoFollower on
the TRUE pose at controlRate Hz, then two seconds to come to rest. Throws StsBadArg for bad rates or durations and
StsError if the route is not finished in maxDuration seconds. */
cv::omnisim::GroundVehicle driveRouteWithStops(const StopRoute& route, const cv::omnisim::GroundVehicleOptions& vehicle,
                                               const cv::omnisim::RouteFollowerOptions& follower,
                                               double controlRate = 50, double startPause = 1.0,
                                               double maxDuration = 1000);

}  // namespace apps
}  // namespace rv

#endif
