// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The closed loop on a short indoor mission (96 px images): the robot reaches the goal on its estimated pose.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

WheelPiConfig shortIndoor(WheelPiSensors sensors) {
    WheelPiConfig c;
    c.estimator.sensors = sensors;
    cv::omnisim::Flight::cameraToBody(c.estimator.vo.ekf.R_BC, c.estimator.vo.ekf.t_BC);
    c.simulation.scene = "indoor";
    c.simulation.imageSize = 96;
    c.simulation.cameraRate = 10;
    c.simulation.maxDuration = 40;
    c.simulation.follower.cruiseSpeed = 0.5;
    return c;
}

const std::vector<cv::Vec2d> kRoute = {cv::Vec2d(0, 0), cv::Vec2d(-1.5, 0), cv::Vec2d(-2.0, 0.8)};

TEST(WheelPi_ClosedLoop, reaches_the_goal_on_the_estimated_pose) {
    for (WheelPiSensors s : {WheelPiSensors::WHEELS, WheelPiSensors::WHEELS_IMU, WheelPiSensors::ALL}) {
        const ClosedLoopResult r = runClosedLoop(shortIndoor(s), kRoute);
        SCOPED_TRACE(wheelPiSensorsName(s));
        EXPECT_TRUE(r.finished);
        EXPECT_LT(r.goalError, 0.2);  // the goal tolerance plus the braking overshoot
        EXPECT_LT(r.crossTrackMax, 0.3);
        EXPECT_GE(r.estimateFinalError, 0.0);
        EXPECT_LT(r.estimateFinalError, 0.1);  // 2.5 m of driving
        EXPECT_NEAR(r.pathLength, 2.44, 0.3);
        EXPECT_EQ(r.truth.size(), r.frames.size());
        EXPECT_GT(r.estimate.size(), r.frames.size() / 2);
        if (s != WheelPiSensors::WHEELS) EXPECT_GT(r.wheelUpdates, 100);  // 50 Hz while the EKF runs
    }
}

TEST(WheelPi_ClosedLoop, stops_at_a_waypoint_with_a_hold_and_fuses_the_stop) {
    const WheelPiConfig c = shortIndoor(WheelPiSensors::WHEELS_IMU);
    const std::vector<cv::Vec2d> line = {cv::Vec2d(0, 0), cv::Vec2d(-1, 0), cv::Vec2d(-2, 0)};
    const ClosedLoopResult through = runClosedLoop(c, line);
    const ClosedLoopResult stopping = runClosedLoop(c, line, {0, 2.0, 0});  // a mission's hover of 2 s
    EXPECT_TRUE(stopping.finished);
    EXPECT_EQ(stopping.stops, 1);
    EXPECT_EQ(through.stops, 0);
    EXPECT_GT(stopping.duration, through.duration + 2.0);  // the hold, plus braking and starting again
    EXPECT_LT(stopping.goalError, 0.2);
    // Measured: one 0.5 s still window in the 2 s stop (the robot brakes and settles to below one encoder tick per
    // sample in the first second or so), one in the 2 s at rest at the end.
    EXPECT_GE(stopping.standstillUpdates, through.standstillUpdates + 1);
}

TEST(WheelPi_ClosedLoop, rejects_vision_only_and_bad_routes) {
    EXPECT_NE(cvErrorMessage([] { runClosedLoop(shortIndoor(WheelPiSensors::VO), kRoute); }).find("unknown scale"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([] { runClosedLoop(shortIndoor(WheelPiSensors::WHEELS), {cv::Vec2d(0, 0)}); }), "");
    WheelPiConfig c = shortIndoor(WheelPiSensors::WHEELS);
    c.simulation.cameraRate = 0;
    EXPECT_NE(cvErrorMessage([&] { runClosedLoop(c, kRoute); }).find("camera_rate_hz"), std::string::npos);
    const std::vector<double> holds(kRoute.size() + 1, 1.0);  // one hold per waypoint, or none
    EXPECT_NE(
        cvErrorMessage([&] { runClosedLoop(shortIndoor(WheelPiSensors::WHEELS), kRoute, holds); }).find("holds for"),
        std::string::npos);
}

}  // namespace
}  // namespace opencv_test
