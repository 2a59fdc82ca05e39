// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPi's standstill updates (zero angular rate at the stops) and the routes with stops.
#include "image_free_drive.hpp"
#include "wheelpi/standstill.hpp"
#include "wheelpi/stops.hpp"
#include "opencv2/omnisim.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

using namespace cv::omnisim;

TEST(WheelPi_Standstill, zero_rate_row_is_the_gyro_bias_with_the_window_mean_sigma) {
    cv::omnivio::ImuEkfState x;
    x.bg = cv::Vec3d(1e-3, -2e-3, 3e-4);
    x.v = cv::Vec3d(0.1, -0.2, 0.05);
    cv::Mat r, H, R;
    zeroRateMeasurement(x, cv::Vec3d(2e-3, -1e-3, 5e-4), 0.25, 2e-4, r, H, R);
    ASSERT_EQ(H.rows, 3);
    ASSERT_EQ(H.cols, cv::omnivio::ImuEkf::kErrorDim);
    EXPECT_LT(cv::norm(r, cv::Mat(cv::Vec3d(1e-3, 1e-3, 2e-4)), cv::NORM_INF), 1e-15);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < H.cols; ++j) EXPECT_EQ(H.at<double>(i, j), j == 9 + i ? 1.0 : 0.0) << i << "," << j;
    EXPECT_NEAR(R.at<double>(1, 1), 4e-8 / 0.25, 1e-20);  // (2e-4 / sqrt(0.25))^2
    EXPECT_EQ(R.at<double>(0, 1), 0.0);
    zeroVelocityMeasurement(x, 0.01, r, H, R);
    EXPECT_LT(cv::norm(r, cv::Mat(-x.v), cv::NORM_INF), 1e-15);
    EXPECT_EQ(H.at<double>(2, 5), 1.0);
    EXPECT_EQ(H.at<double>(2, 11), 0.0);
    EXPECT_NEAR(R.at<double>(2, 2), 1e-4, 1e-18);
    // Bad input names the parameter.
    EXPECT_NE(cvErrorMessage([&] { zeroRateMeasurement(x, cv::Vec3d(), 0, 2e-4, r, H, R); }).find("seconds 0"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { zeroRateMeasurement(x, cv::Vec3d(), 1, -1, r, H, R); }).find("gyroNoise"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { zeroVelocityMeasurement(x, 0, r, H, R); }).find("sigma"), std::string::npos);
    StandstillOptions o;
    o.window = 0;
    EXPECT_NE(cvErrorMessage([&] { o.validate(); }).find("window"), std::string::npos);
    o = StandstillOptions();
    o.velocitySigma = -1;
    EXPECT_NE(cvErrorMessage([&] { StandstillDetector d(o); }).find("velocitySigma"), std::string::npos);
}

/** Feeds the detector a 200 Hz gyro (bias + N(0, sigma)) and 50 Hz wheels that read `speed` for seconds s. */
struct Stream {
    StandstillDetector d;
    cv::RNG rng{7};
    long n = 0;  // IMU samples so far: t = n / 200 without a sum of rounded steps
    std::vector<cv::Vec3d> means;
    std::vector<double> lengths;
    void run(double seconds, double speed, const cv::Vec3d& bias, double sigma) {
        for (int k = 0; k < (int)std::lround(seconds * 50); ++k) {
            for (int i = 0; i < 4; ++i)
                d.addImu({(double)++n / 200, bias + rv::gaussianVec3(rng, sigma), cv::Vec3d(0, 0, 9.81)});
            const double t = (double)n / 200;
            cv::Vec3d m;
            double len = 0;
            if (d.addWheels({t, speed, speed}, m, len)) {
                means.push_back(m);
                lengths.push_back(len);
            }
        }
    }
};

TEST(WheelPi_Standstill, detector_finds_the_still_windows_and_their_mean_gyro) {
    const cv::Vec3d bias(2e-3, -1e-3, 4e-3);
    Stream s;
    s.run(1.0, 0.8, bias, 2e-3);  // driving: no window
    EXPECT_TRUE(s.means.empty());
    s.run(1.3, 0.0, bias, 2e-3);  // a stop of 1.3 s: two windows of 0.5 s, the 0.3 s left is dropped
    s.run(0.5, 0.8, bias, 2e-3);
    ASSERT_EQ(s.means.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(s.lengths[i], 0.5, 1e-9);
        // 100 samples of sigma 2e-3: the mean is within 4 sigma / sqrt(100) of the bias.
        EXPECT_LT(cv::norm(s.means[i] - bias, cv::NORM_INF), 4 * 2e-3 / 10) << i;
    }
    s.run(2.0, 0.0, bias, 0.1);  // wheels at rest but the body shakes (carried): not still
    EXPECT_EQ(s.means.size(), 2u);
    EXPECT_EQ(s.d.windows(), 2);
}

TEST(WheelPi_Stops, add_stops_puts_them_along_the_route) {
    const std::vector<cv::Vec2d> line{{0, 0}, {50, 0}, {100, 0}};
    const StopRoute r = addStops(line, 30, 2);
    ASSERT_EQ(r.waypoints.size(), 6u);  // 0, 30, 50, 60, 90, 100
    const double x[] = {0, 30, 50, 60, 90, 100}, h[] = {0, 2, 0, 2, 2, 0};
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(r.waypoints[i][0], x[i], 1e-9) << i;
        EXPECT_EQ(r.holds[i], h[i]) << i;
    }
    const StopRoute onWaypoint = addStops(line, 50, 3);  // the stop at 50 m falls on the middle waypoint
    ASSERT_EQ(onWaypoint.waypoints.size(), 3u);
    EXPECT_EQ(onWaypoint.holds[1], 3.0);
    EXPECT_EQ(onWaypoint.holds[2], 0.0);  // none at the end
    EXPECT_EQ(addStops(line, 0, 3).holds, std::vector<double>(3, 0.0));
    EXPECT_NE(cvErrorMessage([&] { addStops({{0, 0}}, 10, 1); }).find("2 waypoints"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { addStops(line, 10, -1); }).find("seconds -1"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] {
                  StopAndGoFollower f({line, {0, 1}}, RouteFollowerOptions());
              }).find("2 holds"),
              std::string::npos);
}

TEST(WheelPi_Stops, the_robot_stands_still_for_every_hold) {
    const std::vector<cv::Vec2d> line{{0, 0}, {20, 0}};
    const GroundVehicle through = driveRoute(line);
    const GroundVehicle stopping =
        driveRouteWithStops(addStops(line, 7, 4), GroundVehicleOptions(), RouteFollowerOptions());
    // Two stops of 4 s (at 7 and 14 m), plus braking and starting again.
    EXPECT_GT(stopping.time(), through.time() + 8);
    EXPECT_NEAR(stopping.pathLength(), through.pathLength(), 0.1);
    EXPECT_NEAR(stopping.planarPose(stopping.time())[0], through.planarPose(through.time())[0], 0.1);
    // Standing: the still stretches of more than 2.5 s (below 1 cm/s: the encoders count no tick) after the start.
    int stretches = 0;
    double stillSince = -1;
    for (double t = 1.5; t < stopping.time() - 2.5; t += 0.05) {
        const bool still = cv::norm(stopping.state(t).velocity) < 1e-2;
        if (still && stillSince < 0) stillSince = t;
        if (!still && stillSince >= 0) {
            stretches += t - stillSince > 2.5;
            stillSince = -1;
        }
    }
    EXPECT_EQ(stretches, 2);
}

TEST(WheelPi_Stops, the_bundled_mission_with_stops_is_the_bench_route) {
    WorldBounds ground;
    ground.lo = cv::Vec3d(-1e4, -1e4, 0);
    ground.hi = cv::Vec3d(1e4, 1e4, 0);
    const Mission m = loadMission(wheelpiData("missions/urban_loop_stops.yaml"), ground);
    const StopRoute r = addStops(groundRoute(SceneType::URBAN_CANYON), 50, 3);  // wheelpi_bench --stop-every 50
    std::vector<cv::Vec3d> fromMission, fromBench;                              // x, y, hold of every stop
    for (const Waypoint& w : m.waypoints)
        if (w.hoverSeconds > 0) fromMission.push_back(cv::Vec3d(w.position[0], w.position[1], w.hoverSeconds));
    for (size_t i = 0; i < r.waypoints.size(); ++i)
        if (r.holds[i] > 0) fromBench.push_back(cv::Vec3d(r.waypoints[i][0], r.waypoints[i][1], r.holds[i]));
    ASSERT_EQ(fromMission.size(), 3u);
    ASSERT_EQ(fromBench.size(), 3u);
    for (size_t i = 0; i < 3; ++i)  // 1 cm: the file has 4 decimals, addStops snaps to waypoints within 1 cm
        EXPECT_LT(cv::norm(fromMission[i] - fromBench[i]), 0.01) << i;
}

/** Mean |final heading error| (rad) and final position error (m) of IMU + wheels on the 200 m loop with stops,
with or without the standstill updates. */
cv::Vec2d loopWithStops(const GroundVehicle& car, bool standstill) {
    const ImageFreeDriveErrors e = driveImageFree(car, [&](WheelPiOptions& o) { o.standstill.enabled = standstill; });
    if (standstill)
        EXPECT_GT(e.fewestStandstillUpdates, 0);  // every seed
    else
        EXPECT_EQ(e.mostStandstillUpdates, 0);
    return cv::Vec2d(e.heading, e.position);
}

TEST(WheelPi_Standstill, stops_observe_the_gyro_bias_on_the_loop) {
    // Three stops of 3 s (at 50, 100 and 150 m) on the 200 m loop. Measured (seeds 40-44): 12.4 mrad / 0.65 m
    // with the standstill updates, 22.8 mrad / 1.07 m without (the gyro bias of the start window only).
    const GroundVehicle car = driveRouteWithStops(addStops(groundRoute(SceneType::URBAN_CANYON), 50, 3),
                                                  GroundVehicleOptions(), RouteFollowerOptions());
    const cv::Vec2d with = loopWithStops(car, true), without = loopWithStops(car, false);
    EXPECT_LT(with[0], 0.016);
    EXPECT_LT(with[1], 0.85);
    EXPECT_GT(without[0], 0.018);  // the stops alone (without the updates) do not do it
}

}  // namespace
}  // namespace opencv_test
