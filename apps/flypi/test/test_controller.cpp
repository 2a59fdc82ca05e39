// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// FlyPiController on analytic cases: feed-forward, P/D/I terms, thrust + attitude, limits, anti-windup,
// a closed loop on a double integrator; bad input.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

ControlReference at(const cv::Vec3d& p, double yaw = 0) {
    ControlReference r;
    r.position = p;
    r.yaw = yaw;
    return r;
}

FlyPiControllerGains pdOnly() {
    FlyPiControllerGains g;
    g.ki = cv::Vec3d();
    return g;
}

TEST(FlyPi_Controller, hover_at_the_reference) {
    FlyPiController c;
    const ControlOutput u = c.update(at(cv::Vec3d(1, 2, 1), 0.3), cv::Vec3d(1, 2, 1), cv::Vec3d(), 0.01);
    EXPECT_LT(cv::norm(u.acceleration), 1e-12);
    EXPECT_NEAR(u.thrust, 9.81, 1e-12);
    // level, heading 0.3 rad
    EXPECT_NEAR(u.attitude(2, 2), 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(u.attitude(1, 0), u.attitude(0, 0)), 0.3, 1e-12);
    EXPECT_FALSE(u.saturated);
}

TEST(FlyPi_Controller, proportional_derivative_and_feed_forward) {
    FlyPiController c(pdOnly());
    const FlyPiControllerGains& g = c.gains();
    ControlReference r = at(cv::Vec3d(0.1, -0.2, 1.05));
    r.velocity = cv::Vec3d(0.3, 0, 0);
    r.acceleration = cv::Vec3d(0, 0.2, 0);
    const ControlOutput u = c.update(r, cv::Vec3d(0, 0, 1), cv::Vec3d(0.1, 0.1, 0), 0.01);
    const cv::Vec3d expected(g.kp[0] * 0.1 + g.kd[0] * 0.2, 0.2 + g.kp[1] * -0.2 + g.kd[1] * -0.1, g.kp[2] * 0.05);
    EXPECT_LT(cv::norm(u.acceleration - expected), 1e-12);
    // thrust axis along a + g
    const cv::Vec3d f = expected + cv::Vec3d(0, 0, 9.81);
    EXPECT_NEAR(u.thrust, cv::norm(f), 1e-12);
    const cv::Vec3d z(u.attitude(0, 2), u.attitude(1, 2), u.attitude(2, 2));
    EXPECT_LT(cv::norm(z - f / cv::norm(f)), 1e-12);
    // a proper rotation
    EXPECT_LT(cv::norm(cv::Mat(u.attitude.t() * u.attitude - cv::Matx33d::eye())), 1e-12);
    EXPECT_NEAR(cv::determinant(u.attitude), 1.0, 1e-12);
}

TEST(FlyPi_Controller, integral_and_anti_windup) {
    FlyPiControllerGains g;
    g.kp = g.kd = cv::Vec3d();
    g.ki = cv::Vec3d(1, 1, 1);
    g.maxIntegral = 0.25;
    FlyPiController c(g);
    ControlOutput u;
    for (int i = 0; i < 10; ++i) u = c.update(at(cv::Vec3d(0, 0, 1.1)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.1);
    // integral of 0.1 m over 1 s; the command uses the integral before this step's increment
    EXPECT_NEAR(u.integral[2], 0.1, 1e-12);
    EXPECT_NEAR(u.acceleration[2], 0.09, 1e-12);
    for (int i = 0; i < 100; ++i) u = c.update(at(cv::Vec3d(0, 0, 1.1)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.1);
    EXPECT_NEAR(u.integral[2], 0.25, 1e-12);  // clamped
    c.reset();
    // saturated: a huge error along x hits the tilt limit and the x integral must not grow
    g.kp = cv::Vec3d(100, 100, 100);
    FlyPiController s(g);
    for (int i = 0; i < 5; ++i) u = s.update(at(cv::Vec3d(10, 0, 1)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.1);
    EXPECT_TRUE(u.saturated);
    EXPECT_EQ(u.integral[0], 0.0);
}

TEST(FlyPi_Controller, limits) {
    FlyPiControllerGains g = pdOnly();
    g.maxTiltDeg = 20;
    FlyPiController c(g);
    ControlOutput u = c.update(at(cv::Vec3d(50, 0, 1)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.01);
    EXPECT_TRUE(u.saturated);
    EXPECT_NEAR(std::acos(u.attitude(2, 2)), 20 * CV_PI / 180, 1e-9);
    EXPECT_NEAR(u.acceleration[0], 9.81 * std::tan(20 * CV_PI / 180), 1e-9);
    u = c.update(at(cv::Vec3d(0, 0, 100)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.01);
    EXPECT_DOUBLE_EQ(u.acceleration[2], g.maxUpAcc);
    u = c.update(at(cv::Vec3d(0, 0, -100)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.01);
    EXPECT_DOUBLE_EQ(u.acceleration[2], -g.maxDownAcc);
    EXPECT_NEAR(u.thrust, 9.81 - g.maxDownAcc, 1e-9);  // never asks for negative thrust
}

TEST(FlyPi_Controller, closed_loop_on_a_double_integrator_converges) {
    FlyPiController c;
    cv::Vec3d p(0, 0, 0), v;
    const cv::Vec3d goal(1, -0.5, 1.5);
    for (int i = 0; i < 6000; ++i) {  // 60 s at 100 Hz (slowest pole of s^3 + 2.8 s^2 + 3 s + 0.4: -0.15/s), the
                                      // commanded acceleration applied exactly
        const ControlOutput u = c.update(at(goal), p, v, 0.01);
        v += u.acceleration * 0.01;
        p += v * 0.01;
    }
    EXPECT_LT(cv::norm(p - goal), 1e-3);
    EXPECT_LT(cv::norm(v), 1e-3);
}

TEST(FlyPi_Controller, bad_input) {
    FlyPiControllerGains g;
    g.kp[1] = -1;
    EXPECT_THROW(FlyPiController c(g), cv::Exception);
    g = FlyPiControllerGains();
    g.maxTiltDeg = 0;
    EXPECT_THROW(FlyPiController c(g), cv::Exception);
    g = FlyPiControllerGains();
    g.maxDownAcc = 10;  // more than gravity: negative thrust
    EXPECT_THROW(FlyPiController c(g), cv::Exception);
    FlyPiController c;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(c.update(at(cv::Vec3d(0, 0, 1)), cv::Vec3d(0, nan, 1), cv::Vec3d(), 0.01), cv::Exception);
    EXPECT_THROW(c.update(at(cv::Vec3d(0, 0, nan)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.01), cv::Exception);
    EXPECT_THROW(c.update(at(cv::Vec3d(0, 0, 1)), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0), cv::Exception);
    EXPECT_THROW(c.update(at(cv::Vec3d(0, 0, 1), nan), cv::Vec3d(0, 0, 1), cv::Vec3d(), 0.01), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
