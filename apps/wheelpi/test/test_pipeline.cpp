// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPiPipeline without images: wheels-only dead reckoning against a simulated drive, and bad input.
#include "test_precomp.hpp"
#include "opencv2/omnisim.hpp"

namespace opencv_test {
namespace {

cv::omnicam::PolynomialCamera smallCamera() {
    const cv::omnicam::HyperbolicCamera mirror(cv::omnicam::HyperbolicMirrorParams::standardForSize(96));
    return cv::omnicam::PolynomialCamera::fitToModel(
        mirror, mirror.params().center, cv::Vec2d(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1), 4);
}

WheelPiOptions wheelsOnly() {
    WheelPiOptions o;
    o.sensors = WheelPiSensors::WHEELS;
    return o;
}

TEST(WheelPi_Pipeline, wheels_only_follows_a_simulated_drive) {
    using namespace cv::omnisim;
    const GroundVehicle car = driveRoute({cv::Vec2d(0, 0), cv::Vec2d(6, 0), cv::Vec2d(6, 4)});
    WheelEncoderOptions enc;
    enc.speedNoise = 0;
    WheelPiPipeline p(smallCamera(), wheelsOnly());
    for (const cv::omnidata::WheelSample& s : synthesizeWheels(car, enc)) p.feedWheels(s.t, s.left, s.right);
    const WheelPiEstimate& e = p.feedImage(car.time(), cv::Mat());  // the image is not used by the wheels
    ASSERT_TRUE(e.valid);
    EXPECT_EQ(e.state, "dead-reckoning");
    const cv::Vec3d truth = car.state().position;  // the start is the origin with yaw 0, as the odometry frame
    // Ticks and the interval means: centimetres over 10 m.
    EXPECT_LT(cv::norm(cv::Vec2d(e.body.position[0] - truth[0], e.body.position[1] - truth[1])), 0.05);
    bool valid = false;
    EXPECT_LT(cv::norm(p.bodyPoseNow(valid).position - e.body.position), 1e-9);
    EXPECT_TRUE(valid);
    EXPECT_EQ(p.visualOdometry(), nullptr);
    EXPECT_EQ(p.wheelGaps(), 0);
}

TEST(WheelPi_Pipeline, imu_and_wheels_calibrate_a_wrong_left_radius_online) {
    using namespace cv::omnisim;
    const GroundVehicle car = driveRoute(
        {cv::Vec2d(0, 0), cv::Vec2d(10, 0), cv::Vec2d(10, 8), cv::Vec2d(20, 8), cv::Vec2d(20, -4), cv::Vec2d(2, -4)});
    const std::vector<cv::omnidata::ImuSample> imu = synthesizeImu(car, 200, cv::omnidata::ImuNoise::preset("good"), 2);
    std::vector<cv::omnidata::WheelSample> wheels = synthesizeWheels(car, WheelEncoderOptions(), 3);
    WheelPiOptions o;
    o.sensors = WheelPiSensors::WHEELS_IMU;
    o.vo = groundVoOptions();
    o.calibration.enabled = true;
    WheelPiPipeline p(smallCamera(), o);
    cv::omnivio::WheelCalibration c;
    EXPECT_FALSE(p.wheelCalibration(c));  // the EKF is not initialised yet
    size_t wi = 0;
    for (const cv::omnidata::ImuSample& s : imu) {
        p.feedImu(s);
        for (; wi < wheels.size() && wheels[wi].t <= s.t + 1e-9; ++wi)
            p.feedWheels(wheels[wi].t, 1.03 * wheels[wi].left, wheels[wi].right);  // left radius 3 % too large
    }
    ASSERT_TRUE(p.wheelCalibration(c));
    // Measured on this 52 m drive: 0.968, 0.997, 0.297 m (truth 1/1.03 = 0.971, 1, 0.30 m); the per-sample
    // yaw-rate row instead pulled all three towards zero (0.82, 0.84, 0.25 m).
    EXPECT_NEAR(c.leftScale, 1 / 1.03, 0.01);
    EXPECT_NEAR(c.rightScale, 1.0, 0.01);
    EXPECT_NEAR(c.trackWidth, 0.30, 0.01);
    EXPECT_GT(p.wheelUpdates(), 1000);
    WheelPiOptions off = o;
    off.calibration.enabled = false;
    EXPECT_FALSE(WheelPiPipeline(smallCamera(), off).wheelCalibration(c));
}

TEST(WheelPi_Pipeline, bad_input_is_rejected) {
    WheelPiPipeline p(smallCamera(), wheelsOnly());
    p.feedWheels(1.0, 0.5, 0.5);
    EXPECT_NE(cvErrorMessage([&] { p.feedWheels(0.5, 0.5, 0.5); }).find("does not increase"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { p.feedWheels(2.0, std::nan(""), 0.5); }).find("finite"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { p.feedWheels(2.0, 0.5, HUGE_VAL); }).find("finite"), std::string::npos);
    p.feedWheels(3.0, 0.5, 0.5);  // a pause of 2 s: counted
    EXPECT_EQ(p.wheelGaps(), 1);
    cv::omnidata::ImuSample s;
    s.t = 1;
    p.feedImu(s);
    EXPECT_NE(cvErrorMessage([&] { p.feedImu(s); }).find("does not increase"), std::string::npos);
    WheelPiOptions bad = wheelsOnly();
    bad.maxWheelGap = 0;
    EXPECT_NE(cvErrorMessage([&] { WheelPiPipeline q(smallCamera(), bad); }).find("maxWheelGap"), std::string::npos);
    bad = wheelsOnly();
    bad.wheels.trackWidth = -1;
    EXPECT_NE(cvErrorMessage([&] { WheelPiPipeline q(smallCamera(), bad); }).find("trackWidth"), std::string::npos);
    bad = wheelsOnly();
    bad.calibration.yawRateSigma = -1;
    EXPECT_NE(cvErrorMessage([&] { WheelPiPipeline q(smallCamera(), bad); }).find("yawRateSigma"), std::string::npos);
}

}  // namespace
}  // namespace opencv_test
