// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// QuadrotorModel against analytic cases: hover, free fall, first-order attitude response, drag terminal
// velocity, the floor, limits; bad input. ImuSynthesizer on the model's state.
#include "test_precomp.hpp"
#include "opencv2/omnisim/quadrotor.hpp"
#include "opencv2/omnisim/imu_synthesizer.hpp"

namespace opencv_test {
namespace {

FlightState startAt(const Vec3d& p) {
    FlightState s;
    s.R = Matx33d::eye();
    s.position = p;
    return s;
}

Matx33d rotZ(double a) { return Matx33d(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1); }
Matx33d rotX(double a) { return Matx33d(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)); }

TEST(Omnisim_Quadrotor, hover_holds) {
    QuadrotorModel q(QuadrotorParams(), startAt(Vec3d(1, 2, 1.5)));
    QuadrotorCommand hover;  // thrust g, level
    for (int i = 0; i < 1000; ++i) q.step(hover, 0.005);
    EXPECT_NEAR(q.state().t, 5.0, 1e-9);
    EXPECT_LT(cv::norm(q.state().position - Vec3d(1, 2, 1.5)), 1e-9);
    EXPECT_LT(cv::norm(q.state().velocity), 1e-9);
    EXPECT_FALSE(q.onGround());
}

TEST(Omnisim_Quadrotor, free_fall_is_ballistic) {
    QuadrotorParams p;
    p.drag = 0;
    QuadrotorModel q(p, startAt(Vec3d(0, 0, 10)));
    QuadrotorCommand off;
    off.thrust = 0;
    q.step(off, 1.0);
    // semi-implicit Euler with 1 ms steps: z = 10 - g t^2 / 2 up to g t dt / 2
    EXPECT_NEAR(q.state().position[2], 10 - 0.5 * 9.81, 9.81 * 1e-3);
    EXPECT_NEAR(q.state().velocity[2], -9.81, 1e-9);
    EXPECT_NEAR(q.state().acceleration[2], -9.81, 1e-12);
}

TEST(Omnisim_Quadrotor, attitude_follows_with_the_time_constant) {
    QuadrotorParams p;
    p.attitudeTimeConstant = 0.1;
    p.maxBodyRate = 100;  // no rate limit in this test
    QuadrotorModel q(p, startAt(Vec3d(0, 0, 2)));
    QuadrotorCommand c;
    c.attitude = rotZ(0.5);  // yaw step: thrust axis unchanged
    q.step(c, 0.1);          // one time constant
    const double yaw = std::atan2(q.state().R(1, 0), q.state().R(0, 0));
    EXPECT_NEAR(yaw, 0.5 * (1 - std::exp(-1.0)), 2e-3);
    q.step(c, 0.4);
    EXPECT_NEAR(std::atan2(q.state().R(1, 0), q.state().R(0, 0)), 0.5 * (1 - std::exp(-5.0)), 2e-3);
    EXPECT_NEAR(q.state().omegaBody[2], 0.5 * std::exp(-5.0) / 0.1, 2e-2);
}

TEST(Omnisim_Quadrotor, drag_gives_the_terminal_velocity) {
    QuadrotorParams p;
    p.drag = 0.5;
    QuadrotorModel q(p, startAt(Vec3d(0, 0, 5)));
    QuadrotorCommand c;
    const double tilt = 0.2;
    c.attitude = rotX(-tilt);                         // body z tilted towards +y
    c.thrust = 9.81 / std::cos(tilt);                 // vertical component carries the weight
    for (int i = 0; i < 4000; ++i) q.step(c, 0.005);  // 20 s >> 1 / drag
    EXPECT_NEAR(q.state().velocity[1], 9.81 * std::tan(tilt) / p.drag, 1e-3);
    EXPECT_NEAR(q.state().velocity[2], 0, 1e-3);
}

TEST(Omnisim_Quadrotor, wind_pushes_downwind) {
    QuadrotorParams p;
    p.wind = Vec3d(1, 0, 0);
    QuadrotorModel q(p, startAt(Vec3d(0, 0, 2)));
    for (int i = 0; i < 8000; ++i) q.step(QuadrotorCommand(), 0.005);  // 40 s >> 1 / drag
    EXPECT_NEAR(q.state().velocity[0], 1.0, 1e-3);                     // drifts with the air
}

TEST(Omnisim_Quadrotor, floor_and_limits) {
    QuadrotorModel q(QuadrotorParams(), startAt(Vec3d(0, 0, 0)));
    EXPECT_TRUE(q.onGround());
    QuadrotorCommand idle;
    idle.thrust = 5;  // less than the weight: stays on the floor
    q.step(idle, 1.0);
    EXPECT_EQ(q.state().position, Vec3d(0, 0, 0));
    EXPECT_TRUE(q.onGround());
    QuadrotorCommand up;
    up.thrust = 1e3;  // clamped to maxThrust = 2 g
    EXPECT_DOUBLE_EQ(q.limited(up).thrust, 2 * 9.81);
    q.step(up, 0.5);
    EXPECT_FALSE(q.onGround());
    EXPECT_GT(q.state().position[2], 0.5);
    QuadrotorCommand steep;
    steep.attitude = rotX(1.2);
    const Matx33d R = q.limited(steep).attitude;
    EXPECT_NEAR(std::acos(R(2, 2)), 35 * CV_PI / 180, 1e-9);
    QuadrotorCommand off;
    off.thrust = 0;
    for (int i = 0; i < 3; ++i) q.step(off, 1.0);  // falls back onto the floor and stops there
    EXPECT_TRUE(q.onGround());
    EXPECT_EQ(q.state().position[2], 0.0);
    EXPECT_EQ(q.state().velocity, Vec3d());
}

TEST(Omnisim_Quadrotor, imu_on_the_model_state) {
    QuadrotorModel q(QuadrotorParams(), startAt(Vec3d(0, 0, 1)));
    ImuSynthesizer imu(200, ImuNoise::preset("ideal"));
    q.step(QuadrotorCommand(), 0.005);
    const ImuSample s = imu.sample(q.state());
    EXPECT_NEAR(s.t, 0.005, 1e-12);
    EXPECT_LT(cv::norm(s.acc - Vec3d(0, 0, 9.81)), 1e-9);  // hover: the accelerometer reads the thrust
    EXPECT_LT(cv::norm(s.gyro), 1e-12);
    // the streaming synthesizer is what synthesizeImu runs: same noise sequence
    const Flight f(SceneType::INDOOR);
    const std::vector<ImuSample> batch = synthesizeImu(f, 200, ImuNoise::preset("cheap"), 5);
    ImuSynthesizer stream(200, ImuNoise::preset("cheap"), 5);
    for (int i = 0; i < 10; ++i) {
        const ImuSample a = stream.sample(f.state(i / 200.0));
        EXPECT_EQ(a.acc, batch[i].acc);
        EXPECT_EQ(a.gyro, batch[i].gyro);
    }
}

TEST(Omnisim_Quadrotor, bad_input) {
    QuadrotorParams p;
    p.attitudeTimeConstant = 0;
    EXPECT_THROW(QuadrotorModel(p, startAt(Vec3d(0, 0, 1))), cv::Exception);
    p = QuadrotorParams();
    p.maxTiltDeg = 95;
    EXPECT_THROW(QuadrotorModel(p, startAt(Vec3d(0, 0, 1))), cv::Exception);
    p = QuadrotorParams();
    p.drag = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(QuadrotorModel(p, startAt(Vec3d(0, 0, 1))), cv::Exception);
    EXPECT_THROW(QuadrotorModel(QuadrotorParams(), startAt(Vec3d(0, 0, -1))), cv::Exception);  // below the floor
    EXPECT_THROW(QuadrotorModel(QuadrotorParams(), startAt(Vec3d(0, std::nan(""), 1))), cv::Exception);
    QuadrotorModel q(QuadrotorParams(), startAt(Vec3d(0, 0, 1)));
    EXPECT_THROW(q.step(QuadrotorCommand(), 0), cv::Exception);
    EXPECT_THROW(q.step(QuadrotorCommand(), -0.1), cv::Exception);
    EXPECT_THROW(q.step(QuadrotorCommand(), std::nan("")), cv::Exception);
    QuadrotorCommand bad;
    bad.thrust = std::numeric_limits<double>::infinity();
    EXPECT_THROW(q.step(bad, 0.01), cv::Exception);
    EXPECT_THROW(ImuSynthesizer(0, ImuNoise::preset("good")), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
