// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Timed quintic legs through the mission's waypoints.
#include "flypi/mission_path.hpp"

#include <cmath>

namespace rv {
namespace apps {

namespace {

/** Quintic Hermite basis on s in [0, 1] for position (derivative order 0, 1, 2) with zero end accelerations:
value, first and second derivative of p(s) = h0 p0 + h1 v0 + h2 p1 + h3 v1 (v in units of d/ds). */
void hermite5(double s, int order, double& h0, double& h1, double& h2, double& h3) {
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    if (order == 0) {
        h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
        h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
        h3 = -4 * s3 + 7 * s4 - 3 * s5;
    } else if (order == 1) {
        h0 = -30 * s2 + 60 * s3 - 30 * s4;
        h1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
        h3 = -12 * s2 + 28 * s3 - 15 * s4;
    } else {
        h0 = -60 * s + 180 * s2 - 120 * s3;
        h1 = -36 * s + 96 * s2 - 60 * s3;
        h3 = -24 * s + 84 * s2 - 60 * s3;
    }
    h2 = order == 0 ? 1 - h0 : -h0;
}

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

MissionPath::MissionPath(const Mission& mission, const cv::Vec3d& start, double startYaw, double speed,
                         double minLegSeconds) {
    if (mission.waypoints.empty()) CV_Error(cv::Error::StsBadArg, "MissionPath: the mission has no waypoints");
    const double cruise = mission.speed > 0 ? mission.speed : speed;
    if (!(cruise > 0) || !std::isfinite(cruise))
        CV_Error_(cv::Error::StsBadArg, ("MissionPath: speed must be > 0, got %g", cruise));
    if (!(minLegSeconds > 0)) CV_Error(cv::Error::StsBadArg, "MissionPath: minLegSeconds must be > 0");
    if (!std::isfinite(start[0] + start[1] + start[2] + startYaw))
        CV_Error(cv::Error::StsBadArg, "MissionPath: start must be finite");
    const size_t n = mission.waypoints.size();
    std::vector<cv::Vec3d> pts = {start};
    std::vector<bool> rest = {true};
    for (size_t i = 0; i < n; ++i) {
        pts.push_back(mission.waypoints[i].position);
        rest.push_back(mission.waypoints[i].hoverSeconds > 0 || i + 1 == n);
    }
    std::vector<double> T(n);
    for (size_t i = 0; i < n; ++i) {
        const double factor = rest[i] && rest[i + 1] ? 1.875 : (rest[i] || rest[i + 1] ? 1.44 : 1.0);
        T[i] = std::max(minLegSeconds, factor * cv::norm(pts[i + 1] - pts[i]) / cruise);
    }
    std::vector<cv::Vec3d> vel(n + 1);
    for (size_t k = 1; k < n; ++k)
        if (!rest[k]) vel[k] = (pts[k + 1] - pts[k - 1]) * (1.0 / (T[k - 1] + T[k]));
    double t = 0, yaw = startYaw;
    for (size_t i = 0; i < n; ++i) {
        Leg leg;
        leg.begin = t;
        leg.end = t + T[i];
        leg.hold = mission.waypoints[i].hoverSeconds;
        leg.p0 = pts[i];
        leg.p1 = pts[i + 1];
        leg.v0 = vel[i] * T[i];  // d/ds units
        leg.v1 = vel[i + 1] * T[i];
        leg.yaw0 = yaw;
        leg.yaw1 = yaw + wrapAngle(mission.waypoints[i].yawDeg * CV_PI / 180 - yaw);
        yaw = leg.yaw1;
        legs_.push_back(leg);
        t = leg.end + leg.hold;
    }
}

void MissionPath::waypointWindow(size_t i, double& arrive, double& leave) const {
    CV_CheckLT(i, legs_.size(), "MissionPath::waypointWindow: waypoint index");
    arrive = legs_[i].end;
    leave = legs_[i].end + legs_[i].hold;
}

ControlReference MissionPath::at(double t) const {
    ControlReference r;
    const Leg* leg = &legs_.front();
    for (const Leg& l : legs_) {
        leg = &l;
        if (t < l.end + l.hold) break;
    }
    const double T = leg->end - leg->begin;
    const double s = std::min(std::max((t - leg->begin) / T, 0.0), 1.0);
    double h[4];
    for (int order = 0; order < 3; ++order) {
        hermite5(s, order, h[0], h[1], h[2], h[3]);
        const cv::Vec3d value = h[0] * leg->p0 + h[1] * leg->v0 + h[2] * leg->p1 + h[3] * leg->v1;
        const double scale = std::pow(1.0 / T, order);  // d/ds -> d/dt; s is clamped, so outside the leg the
        if (order == 0) {                               // rest ends give zero velocity and acceleration
            r.position = value;
            r.yaw = leg->yaw0 + (leg->yaw1 - leg->yaw0) * h[2];  // rest-to-rest quintic on the yaw
        } else if (order == 1) {
            r.velocity = value * scale;
        } else {
            r.acceleration = value * scale;
        }
    }
    return r;
}

}  // namespace apps
}  // namespace rv
