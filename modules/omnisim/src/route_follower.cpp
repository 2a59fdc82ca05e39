// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Pure-pursuit route following for the ground vehicle, and omni_sim's standard ground routes.
#include "precomp.hpp"
#include "option_check.hpp"

namespace cv {
namespace omnisim {

namespace {
const double kSpacing = 0.05;     // route resampling (m)
const double kSearchBack = 1.0;   // the nearest route point is searched this far behind the progress (m) ...
const double kSearchAhead = 3.0;  // ... and this far ahead

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

void appendArc(std::vector<Vec2d>& pts, const Vec2d& centre, double radius, double from, double sweep, int n) {
    for (int i = 1; i <= n; ++i) {
        const double a = from + sweep * i / n;
        pts.push_back(centre + radius * Vec2d(std::cos(a), std::sin(a)));
    }
}
}  // namespace

void RouteFollowerOptions::validate() const {
    const detail::OptionCheck check("RouteFollowerOptions");
    check.positive("lookahead", lookahead);
    check.positive("cruiseSpeed", cruiseSpeed);
    check.positive("maxLateralAcceleration", maxLateralAcceleration);
    check.positive("deceleration", deceleration);
    check.positive("goalTolerance", goalTolerance);
}

RouteFollower::RouteFollower(const std::vector<Vec2d>& waypoints, const RouteFollowerOptions& options)
    : options_(options) {
    options_.validate();
    if (waypoints.size() < 2)
        CV_Error_(Error::StsBadArg, ("RouteFollower: needs at least 2 waypoints, got %d", (int)waypoints.size()));
    for (size_t i = 0; i < waypoints.size(); ++i) {
        if (!std::isfinite(waypoints[i][0]) || !std::isfinite(waypoints[i][1]))
            CV_Error_(Error::StsBadArg, ("RouteFollower: waypoint %d is not finite", (int)i));
        if (i > 0 && cv::norm(waypoints[i] - waypoints[i - 1]) < 0.01)
            CV_Error_(Error::StsBadArg,
                      ("RouteFollower: waypoints %d and %d are less than 1 cm apart", (int)i - 1, (int)i));
    }
    route_.push_back(waypoints[0]);
    for (size_t i = 1; i < waypoints.size(); ++i) {
        const Vec2d a = waypoints[i - 1], d = waypoints[i] - a;
        const int n = std::max(1, (int)std::ceil(cv::norm(d) / kSpacing));
        for (int k = 1; k <= n; ++k) route_.push_back(a + d * ((double)k / n));
    }
    arc_.assign(route_.size(), 0.0);
    for (size_t i = 1; i < route_.size(); ++i) arc_[i] = arc_[i - 1] + cv::norm(route_[i] - route_[i - 1]);
    // |curvature| from the turn of the chords, smoothed over the look-ahead so corners slow the vehicle early.
    std::vector<double> raw(route_.size(), 0.0);
    for (size_t i = 1; i + 1 < route_.size(); ++i) {
        const Vec2d a = route_[i] - route_[i - 1], b = route_[i + 1] - route_[i];
        const double turn = std::abs(wrapAngle(std::atan2(b[1], b[0]) - std::atan2(a[1], a[0])));
        raw[i] = turn / (0.5 * (cv::norm(a) + cv::norm(b)));
    }
    const int window = std::max(1, (int)std::round(options_.lookahead / kSpacing));
    curvature_.assign(route_.size(), 0.0);
    for (size_t i = 0; i < route_.size(); ++i)
        for (int k = -window; k <= 2 * window; ++k) {
            const long j = (long)i + k;
            if (j >= 0 && j < (long)route_.size()) curvature_[i] = std::max(curvature_[i], raw[j]);
        }
}

double RouteFollower::length() const { return arc_.back(); }
double RouteFollower::progress() const { return arc_[nearest_]; }

size_t RouteFollower::nearestAround(const Vec2d& p) const {
    const long lo = std::max(0L, (long)nearest_ - (long)(kSearchBack / kSpacing));
    const long hi = std::min((long)route_.size() - 1, (long)nearest_ + (long)(kSearchAhead / kSpacing));
    size_t best = nearest_;
    double bestD = std::numeric_limits<double>::infinity();
    for (long i = lo; i <= hi; ++i) {
        const double d = cv::norm(route_[i] - p);
        if (d < bestD) {
            bestD = d;
            best = (size_t)i;
        }
    }
    return best;
}

double RouteFollower::crossTrackError(const Vec2d& p) const { return cv::norm(route_[nearestAround(p)] - p); }

GroundCommand RouteFollower::command(const Vec2d& p, double yaw) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(yaw))
        CV_Error_(Error::StsBadArg, ("RouteFollower::command: pose (%g, %g, %g) must be finite", p[0], p[1], yaw));
    nearest_ = std::max(nearest_, nearestAround(p));  // progress only grows: a loop is followed to its end
    const Vec2d goal = route_.back();
    const double toGoal = cv::norm(goal - p);
    const bool nearEnd = nearest_ + 1 >= route_.size() - (size_t)(options_.lookahead / kSpacing);
    if (finished_ || (nearEnd && toGoal < options_.goalTolerance)) {
        finished_ = true;
        return GroundCommand();
    }
    const size_t target = std::min(route_.size() - 1, nearest_ + (size_t)std::round(options_.lookahead / kSpacing));
    const Vec2d d = route_[target] - p;
    const double ld = std::max(cv::norm(d), 1e-3);
    const double alpha = wrapAngle(std::atan2(d[1], d[0]) - yaw);
    const double kappa = 2 * std::sin(alpha) / ld;  // pure pursuit: the arc through the target point
    const double remaining = length() - progress() + (nearEnd ? toGoal : 0.0);
    double v = options_.cruiseSpeed;
    const double curve = std::max(curvature_[nearest_], std::abs(kappa));
    if (curve > 1e-9) v = std::min(v, std::sqrt(options_.maxLateralAcceleration / curve));
    v = std::min(v, std::sqrt(2 * options_.deceleration * std::max(0.0, remaining)));
    v = std::max(v, std::min(0.05, remaining));  // creep onto the goal instead of stalling short of it
    if (std::abs(alpha) > CV_PI / 2) v = 0.05;   // pointing away: turn nearly on the spot
    return GroundCommand{v, v * kappa};
}

std::vector<Vec2d> groundRoute(SceneType scene) {
    std::vector<Vec2d> pts;
    if (scene == SceneType::URBAN_CANYON) {
        // Two straights and two half circles of radius r: 2 L + 2 pi r = 200 m.
        const double r = 3, L = (200 - 2 * CV_PI * r) / 2;
        pts.push_back(Vec2d(0, -r));
        pts.push_back(Vec2d(L, -r));
        appendArc(pts, Vec2d(L, 0), r, -CV_PI / 2, CV_PI, 60);
        pts.push_back(Vec2d(0, r));
        appendArc(pts, Vec2d(0, 0), r, CV_PI / 2, CV_PI, 60);
        return pts;
    }
    if (scene == SceneType::INDOOR) {
        // The indoor flight's circle: centre (-1.5, 0), radius 1.5, from the origin, twice.
        pts.push_back(Vec2d(0, 0));
        appendArc(pts, Vec2d(-1.5, 0), 1.5, 0, 4 * CV_PI, 240);
        return pts;
    }
    CV_Error_(Error::StsBadArg,
              ("groundRoute: no ground route for scene '%s' (urban_canyon or indoor)", sceneName(scene).c_str()));
}

GroundVehicle driveRoute(const std::vector<Vec2d>& waypoints, const GroundVehicleOptions& vehicleOptions,
                         const RouteFollowerOptions& followerOptions, double controlRate, double startPause,
                         double maxDuration) {
    if (!(controlRate > 0) || !std::isfinite(controlRate))
        CV_Error_(Error::StsBadArg, ("driveRoute: controlRate must be > 0, got %g", controlRate));
    if (!(startPause >= 0 && maxDuration > startPause) || !std::isfinite(maxDuration))
        CV_Error_(Error::StsBadArg,
                  ("driveRoute: need 0 <= startPause (%g) < maxDuration (%g)", startPause, maxDuration));
    RouteFollower follower(waypoints, followerOptions);
    const Vec2d d = follower.route()[1] - follower.route()[0];
    GroundVehicle vehicle(vehicleOptions, waypoints[0], std::atan2(d[1], d[0]));
    if (startPause > 0) vehicle.drive(GroundCommand(), startPause);
    const double dt = 1 / controlRate;
    while (!follower.finished()) {
        if (vehicle.time() > maxDuration)
            CV_Error_(Error::StsError, ("driveRoute: route of %.1f m not finished after %.0f s (progress %.1f m)",
                                        follower.length(), maxDuration, follower.progress()));
        const Vec3d pose = vehicle.planarPose(vehicle.time());
        vehicle.drive(follower.command(Vec2d(pose[0], pose[1]), pose[2]), dt);
    }
    vehicle.drive(GroundCommand(), 2.0);
    return vehicle;
}

}  // namespace omnisim
}  // namespace cv
