// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// MissionPath: starts and ends at rest, passes the waypoints at the planned times, is smooth (velocity is the
// derivative of position), holds during hovers; bad input.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

Mission squareMission() {
    Mission m;
    m.speed = 0.5;
    const double pts[][4] = {{0, 0, 1, 2}, {1, 0, 1, 0}, {1, 1, 1, 0}, {0, 1, 1, 1}, {0, 0, 0, 0}};
    for (const auto& p : pts) {
        Waypoint w;
        w.position = cv::Vec3d(p[0], p[1], p[2]);
        w.hoverSeconds = p[3];
        w.yawDeg = 90 * p[0];
        m.waypoints.push_back(w);
    }
    return m;
}

TEST(FlyPi_MissionPath, passes_the_waypoints_smoothly) {
    const Mission m = squareMission();
    const MissionPath path(m, cv::Vec3d(0, 0, 0), 0.0, 1.0);
    EXPECT_LT(cv::norm(path.at(-1).position), 1e-12);
    EXPECT_LT(cv::norm(path.at(0).velocity), 1e-12);
    for (size_t i = 0; i < m.waypoints.size(); ++i) {
        double arrive, leave;
        path.waypointWindow(i, arrive, leave);
        EXPECT_NEAR(leave - arrive, m.waypoints[i].hoverSeconds, 1e-12);
        EXPECT_LT(cv::norm(path.at(arrive).position - m.waypoints[i].position), 1e-9) << i;
        EXPECT_NEAR(path.at(arrive).yaw, m.waypoints[i].yawDeg * CV_PI / 180, 1e-9) << i;
    }
    // the first waypoint is a hover: at rest there
    double arrive, leave;
    path.waypointWindow(0, arrive, leave);
    EXPECT_LT(cv::norm(path.at(arrive + 1).velocity), 1e-12);
    EXPECT_LT(cv::norm(path.at(arrive + 1).position - m.waypoints[0].position), 1e-12);
    // the second is passed at speed
    path.waypointWindow(1, arrive, leave);
    EXPECT_GT(cv::norm(path.at(arrive).velocity), 0.1);
    // velocity and acceleration are the derivatives (central differences), everywhere, across leg joints
    double maxSpeed = 0;
    for (double t = 0.01; t < path.duration(); t += 0.05) {
        const double h = 1e-5;
        const cv::Vec3d dp = (path.at(t + h).position - path.at(t - h).position) * (0.5 / h);
        const cv::Vec3d dv = (path.at(t + h).velocity - path.at(t - h).velocity) * (0.5 / h);
        EXPECT_LT(cv::norm(dp - path.at(t).velocity), 1e-5) << t;
        EXPECT_LT(cv::norm(dv - path.at(t).acceleration), 1e-3) << t;
        maxSpeed = std::max(maxSpeed, cv::norm(path.at(t).velocity));
    }
    // the mission's cruise speed (0.5 m/s; quintic legs and Catmull-Rom corners peak at about 1.5 times it), not the
    // 1 m/s default
    EXPECT_GT(maxSpeed, 0.4);
    EXPECT_LT(maxSpeed, 0.8);
    EXPECT_LT(cv::norm(path.at(path.duration() + 5).position - cv::Vec3d(0, 0, 0)), 1e-12);
}

TEST(FlyPi_MissionPath, bad_input) {
    Mission empty;
    EXPECT_THROW(MissionPath(empty, cv::Vec3d(), 0, 1), cv::Exception);
    const Mission m = squareMission();
    EXPECT_THROW(MissionPath(m, cv::Vec3d(0, std::nan(""), 0), 0, 1), cv::Exception);
    Mission noSpeed = m;
    noSpeed.speed = 0;
    EXPECT_THROW(MissionPath(noSpeed, cv::Vec3d(), 0, 0), cv::Exception);
    EXPECT_NO_THROW(MissionPath(noSpeed, cv::Vec3d(), 0, 0.3));
}

}  // namespace
}  // namespace opencv_test
