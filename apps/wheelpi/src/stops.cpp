// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Routes with stops for WheelPi: where they are, and a pure-pursuit follower that makes them.
#include "wheelpi/stops.hpp"
#include <cmath>

namespace rv {
namespace apps {

using namespace cv;
using namespace cv::omnisim;

StopRoute addStops(const std::vector<Vec2d>& waypoints, double everyMetres, double seconds) {
    if (waypoints.size() < 2)
        CV_Error_(Error::StsBadArg, ("addStops: need at least 2 waypoints, got %zu", waypoints.size()));
    if (!std::isfinite(everyMetres) || !(seconds >= 0) || !std::isfinite(seconds))
        CV_Error_(Error::StsBadArg,
                  ("addStops: everyMetres %g must be finite and seconds %g >= 0", everyMetres, seconds));
    StopRoute r;
    r.waypoints.push_back(waypoints[0]);
    r.holds.push_back(0);
    const bool stops = everyMetres > 0 && seconds > 0;
    double arc = 0, next = everyMetres;  // distance along the route so far, and of the next stop
    for (size_t i = 1; i < waypoints.size(); ++i) {
        const Vec2d a = waypoints[i - 1], d = waypoints[i] - a;
        const double len = cv::norm(d);
        for (; stops && next < arc + len - 0.01; next += everyMetres)
            if (next > arc + 0.01) {
                r.waypoints.push_back(a + d * ((next - arc) / len));
                r.holds.push_back(seconds);
            } else {
                r.holds.back() = seconds;  // on the previous waypoint
            }
        arc += len;
        r.waypoints.push_back(waypoints[i]);
        const bool onThis = stops && std::abs(next - arc) <= 0.01 && i + 1 < waypoints.size();
        r.holds.push_back(onThis ? seconds : 0);
        if (onThis) next += everyMetres;
    }
    r.holds.back() = 0;
    return r;
}

StopAndGoFollower::StopAndGoFollower(const StopRoute& route, const RouteFollowerOptions& options) {
    if (route.holds.size() != route.waypoints.size())
        CV_Error_(Error::StsBadArg,
                  ("StopAndGoFollower: %zu holds for %zu waypoints", route.holds.size(), route.waypoints.size()));
    for (double h : route.holds)
        if (!(h >= 0) || !std::isfinite(h)) CV_Error_(Error::StsBadArg, ("StopAndGoFollower: hold %g s", h));
    std::vector<Vec2d> leg{route.waypoints.empty() ? Vec2d() : route.waypoints[0]};
    for (size_t i = 1; i < route.waypoints.size(); ++i) {
        leg.push_back(route.waypoints[i]);
        if (route.holds[i] > 0 && i + 1 < route.waypoints.size()) {
            legs_.emplace_back(leg, options);
            legHolds_.push_back(route.holds[i]);
            leg = {route.waypoints[i]};
        }
    }
    legs_.emplace_back(leg, options);  // RouteFollower rejects fewer than two waypoints
    legHolds_.push_back(0);
}

GroundCommand StopAndGoFollower::command(const Vec2d& position, double yaw, double t) {
    if (finished_) return GroundCommand();
    if (holding_) {
        if (t < holdUntil_) return GroundCommand();
        holding_ = false;
        ++leg_;
    }
    const GroundCommand c = legs_[leg_].command(position, yaw);
    if (!legs_[leg_].finished()) return c;
    if (leg_ + 1 == legs_.size()) {
        finished_ = true;
    } else {
        holding_ = true;
        holdUntil_ = t + legHolds_[leg_];
        ++stops_;
    }
    return GroundCommand();
}

double StopAndGoFollower::crossTrackError(const Vec2d& position) const { return legs_[leg_].crossTrackError(position); }

double StopAndGoFollower::startYaw() const {
    const std::vector<Vec2d>& r = legs_.front().route();
    const Vec2d d = r[1] - r[0];
    return std::atan2(d[1], d[0]);
}

GroundVehicle driveRouteWithStops(const StopRoute& route, const GroundVehicleOptions& vehicleOptions,
                                  const RouteFollowerOptions& followerOptions, double controlRate, double startPause,
                                  double maxDuration) {
    if (!(controlRate > 0) || !std::isfinite(controlRate))
        CV_Error_(Error::StsBadArg, ("driveRouteWithStops: controlRate must be > 0, got %g", controlRate));
    if (!(startPause >= 0 && maxDuration > startPause) || !std::isfinite(maxDuration))
        CV_Error_(Error::StsBadArg,
                  ("driveRouteWithStops: need 0 <= startPause (%g) < maxDuration (%g)", startPause, maxDuration));
    StopAndGoFollower follower(route, followerOptions);
    GroundVehicle vehicle(vehicleOptions, route.waypoints[0], follower.startYaw());
    if (startPause > 0) vehicle.drive(GroundCommand(), startPause);
    const double dt = 1 / controlRate;
    while (!follower.finished()) {
        if (vehicle.time() > maxDuration)
            CV_Error_(Error::StsError, ("driveRouteWithStops: route not finished after %.0f s", maxDuration));
        const Vec3d pose = vehicle.planarPose(vehicle.time());
        vehicle.drive(follower.command(Vec2d(pose[0], pose[1]), pose[2], vehicle.time()), dt);
    }
    vehicle.drive(GroundCommand(), 2.0);
    return vehicle;
}

}  // namespace apps
}  // namespace rv
