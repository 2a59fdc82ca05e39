// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The ground vehicle (analytic step response, circle, skid, derivatives), its IMU, the route follower on the
// standard routes, and the wheel encoders (quantisation, slip), with bad input.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

GroundVehicleOptions unlimited() {
    GroundVehicleOptions o;
    o.maxAcceleration = 1e3;  // the pure second-order response, so it is analytic
    return o;
}

TEST(Omnisim_GroundVehicle, straight_line_follows_the_critically_damped_response) {
    GroundVehicle car(unlimited());
    car.drive(GroundCommand{1.0, 0.0}, 2.0);
    const double wn = 1 / 0.15;
    for (double t : {0.1, 0.3, 2.0}) {
        const FlightState st = car.state(t);
        const double e = std::exp(-wn * t);
        EXPECT_NEAR(st.velocity[0], 1 - (1 + wn * t) * e, 2e-3) << t;           // step response (Euler, 1 ms)
        EXPECT_NEAR(st.position[0], t - 2 / wn + (2 / wn + t) * e, 2e-3) << t;  // its integral
        EXPECT_NEAR(st.acceleration[0], wn * wn * t * e, 2e-2) << t;            // its derivative
    }
    const double t = 2.0;
    const FlightState st = car.state(t);
    EXPECT_NEAR(st.position[1], 0, 1e-12);
    EXPECT_NEAR(st.position[2], car.options().bodyHeight, 1e-12);
    EXPECT_NEAR(car.pathLength(), st.position[0], 1e-9);
    const Vec2d wheels = car.wheelDistances(t);
    EXPECT_NEAR(wheels[0], st.position[0], 1e-9);
    EXPECT_NEAR(wheels[1], st.position[0], 1e-9);
}

TEST(Omnisim_GroundVehicle, steady_turn_is_a_circle_and_the_wheels_differ_by_the_track) {
    GroundVehicle car(unlimited());
    car.drive(GroundCommand{1.0, 0.5}, 3.0);  // settles to radius v / omega = 2 m
    const Vec3d a = car.planarPose(3.0);
    // The centre of the steady circle is 2 m to the left of the heading.
    const Vec2d centre(a[0] - 2 * std::sin(a[2]), a[1] + 2 * std::cos(a[2]));
    car.drive(GroundCommand{1.0, 0.5}, 10.0);
    for (double t = 3.0; t <= 13.0; t += 0.7) {
        const Vec3d p = car.planarPose(t);
        EXPECT_NEAR(cv::norm(Vec2d(p[0], p[1]) - centre), 2.0, 1e-4) << "t=" << t;
    }
    const Vec2d w = car.wheelDistances(13.0);
    EXPECT_NEAR(w[1] - w[0], car.options().trackWidth * car.planarPose(13.0)[2], 1e-9);
}

TEST(Omnisim_GroundVehicle, velocity_and_acceleration_are_the_derivatives_and_the_skid_is_lateral) {
    GroundVehicleOptions o;
    o.lateralSlip = 0.05;
    GroundVehicle car(o);
    car.drive(GroundCommand{1.2, 0.0}, 2.0);
    car.drive(GroundCommand{1.2, 0.6}, 4.0);
    const double h = 1e-3;
    for (double t : {1.0, 2.5, 3.3, 5.5}) {
        const FlightState a = car.state(t - h), b = car.state(t), c = car.state(t + h);
        EXPECT_LT(cv::norm((c.position - a.position) / (2 * h) - b.velocity), 2e-3) << "t=" << t;
        EXPECT_LT(cv::norm((c.velocity - a.velocity) / (2 * h) - b.acceleration), 2e-3) << "t=" << t;
        const Vec3d vBody = b.R.t() * b.velocity;
        EXPECT_NEAR(vBody[1], -o.lateralSlip * vBody[0] * b.omegaBody[2], 1e-9);  // skid to the outside
        EXPECT_NEAR(vBody[2], 0, 1e-12);
    }
    const Vec3d vTurn = car.state(5.5).R.t() * car.state(5.5).velocity;
    EXPECT_LT(vTurn[1], -0.02);  // a left turn skids to the right
}

TEST(Omnisim_GroundVehicle, ideal_imu_measures_the_yaw_rate_and_the_specific_force) {
    GroundVehicle car;
    car.drive(GroundCommand{1.0, 0.3}, 5.0);
    const std::vector<ImuSample> imu = synthesizeImu(car, 200, ImuNoise::preset("ideal"));
    ASSERT_EQ(imu.size(), 1001u);
    for (size_t i = 0; i < imu.size(); i += 97) {
        const FlightState st = car.state(imu[i].t);
        EXPECT_NEAR(imu[i].gyro[2], st.omegaBody[2], 1e-12);
        EXPECT_LT(cv::norm(imu[i].acc - st.R.t() * (st.acceleration + Vec3d(0, 0, 9.81))), 1e-12);
    }
    EXPECT_NEAR(imu.front().acc[2], 9.81, 1e-12);  // at rest
}

TEST(Omnisim_GroundVehicle, bad_input) {
    GroundVehicle car;
    EXPECT_THROW(car.drive(GroundCommand{std::nan(""), 0}, 0.1), cv::Exception);
    EXPECT_THROW(car.drive(GroundCommand{1, 0}, 0), cv::Exception);
    EXPECT_THROW(car.drive(GroundCommand{1, 0}, -1), cv::Exception);
    car.drive(GroundCommand{1, 0}, 1);
    EXPECT_THROW(car.state(1.5), cv::Exception);
    EXPECT_THROW(car.state(-0.1), cv::Exception);
    GroundVehicleOptions o;
    o.trackWidth = 0;
    EXPECT_THROW(GroundVehicle{o}, cv::Exception);
    o = GroundVehicleOptions();
    o.step = 0.1;
    EXPECT_THROW(GroundVehicle{o}, cv::Exception);
    EXPECT_THROW(GroundVehicle(GroundVehicleOptions(), Vec2d(std::nan(""), 0)), cv::Exception);
}

TEST(Omnisim_RouteFollower, urban_loop_is_200_metres_and_ends_at_the_start) {
    const std::vector<Vec2d> route = groundRoute(SceneType::URBAN_CANYON);
    RouteFollower probe(route);
    EXPECT_NEAR(probe.length(), 200.0, 0.05);  // chords of the 3 m half circles are 0.1 % short at most
    const GroundVehicle car = driveRoute(route);
    const Vec3d end = car.planarPose(car.time());
    EXPECT_LT(cv::norm(Vec2d(end[0], end[1]) - route.front()), 0.2);  // the response lags the braking command
    EXPECT_NEAR(car.pathLength(), 200.0, 1.0);
    EXPECT_LT(cv::norm(car.state().velocity), 1e-3);  // stopped
    // Tracking: the true path stays near the route.
    RouteFollower follower(route);
    double worst = 0;
    for (double t = 0; t <= car.time(); t += 0.5) {
        const Vec3d p = car.planarPose(t);
        follower.command(Vec2d(p[0], p[1]), p[2]);
        worst = std::max(worst, follower.crossTrackError(Vec2d(p[0], p[1])));
    }
    EXPECT_LT(worst, 0.25);
}

TEST(Omnisim_RouteFollower, indoor_circle_and_bad_input) {
    RouteFollowerOptions slow;
    slow.cruiseSpeed = 0.6;
    const GroundVehicle car = driveRoute(groundRoute(SceneType::INDOOR), GroundVehicleOptions(), slow);
    EXPECT_NEAR(car.pathLength(), 2 * CV_PI * 3.0, 0.3);
    EXPECT_THROW(groundRoute(SceneType::OFFICE_EIGHT), cv::Exception);
    EXPECT_THROW(RouteFollower({Vec2d(0, 0)}), cv::Exception);
    EXPECT_THROW(RouteFollower({Vec2d(0, 0), Vec2d(0, 0.001)}), cv::Exception);
    EXPECT_THROW(RouteFollower({Vec2d(0, 0), Vec2d(std::nan(""), 1)}), cv::Exception);
    RouteFollowerOptions bad;
    bad.lookahead = -1;
    EXPECT_THROW(RouteFollower({Vec2d(0, 0), Vec2d(1, 0)}, bad), cv::Exception);
    RouteFollower f({Vec2d(0, 0), Vec2d(5, 0)});
    EXPECT_THROW(f.command(Vec2d(0, std::nan("")), 0), cv::Exception);
    EXPECT_THROW(driveRoute({Vec2d(0, 0), Vec2d(50, 0)}, GroundVehicleOptions(), RouteFollowerOptions(), 50, 1, 5),
                 cv::Exception);  // 50 m cannot be driven in 5 s
}

TEST(Omnisim_WheelEncoder, quantised_speeds_integrate_to_the_slipped_distance) {
    GroundVehicle car;
    car.drive(GroundCommand{1.0, 0.2}, 10.0);
    WheelEncoderOptions o;
    o.speedNoise = 0;
    o.longitudinalSlip = 0.05;
    const std::vector<WheelSample> w = synthesizeWheels(car, o);
    ASSERT_EQ(w.size(), 500u);
    EXPECT_NEAR(w.front().t, 0.02, 1e-12);
    const double quantum = 2 * CV_PI * o.wheelRadius / o.ticksPerRevolution * o.rate;  // one tick per interval
    Vec2d sum;
    for (const WheelSample& s : w) {
        EXPECT_NEAR(s.left / quantum, std::round(s.left / quantum), 1e-6);
        sum += Vec2d(s.left, s.right) / o.rate;
    }
    const Vec2d truth = car.wheelDistances(10.0) * 1.05;
    EXPECT_NEAR(sum[0], truth[0], 2 * quantum / o.rate);  // never drifts: within a tick
    EXPECT_NEAR(sum[1], truth[1], 2 * quantum / o.rate);
    // Incremental reading gives the same samples.
    GroundVehicle stepwise;
    WheelEncoder enc(o);
    std::vector<WheelSample> inc;
    for (int i = 0; i < 100; ++i) {
        stepwise.drive(GroundCommand{1.0, 0.2}, 0.1);
        for (const WheelSample& s : enc.readUpTo(stepwise)) inc.push_back(s);
    }
    ASSERT_EQ(inc.size(), w.size());
    EXPECT_NEAR(inc[321].right, w[321].right, 1e-9);
}

TEST(Omnisim_WheelEncoder, bad_options) {
    WheelEncoderOptions o;
    o.rate = 0;
    EXPECT_THROW(WheelEncoder{o}, cv::Exception);
    o = WheelEncoderOptions();
    o.longitudinalSlip = 0.9;
    EXPECT_THROW(WheelEncoder{o}, cv::Exception);
    o = WheelEncoderOptions();
    o.ticksPerRevolution = 0;
    EXPECT_THROW(WheelEncoder{o}, cv::Exception);
}

}  // namespace
}  // namespace opencv_test
