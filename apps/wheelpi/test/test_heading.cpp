// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPi's heading on the 200 m loop without images: the gyro bias prior of the static initialisation.
#include "test_precomp.hpp"
#include "opencv2/omnisim.hpp"

namespace opencv_test {
namespace {

using namespace cv::omnisim;

/** Mean over IMU / encoder seeds of the final heading error (rad) and position error (m) of IMU + wheels on the
200 m urban loop (two U-turns of 3 m radius), the encoders over-reading by `slip`. */
cv::Vec2d meanFinalErrors(const GroundVehicle& car, bool gyroBiasFromRest, double slip) {
    const cv::omnicam::HyperbolicCamera mirror(cv::omnicam::HyperbolicMirrorParams::standardForSize(96));
    const cv::omnicam::PolynomialCamera camera = cv::omnicam::PolynomialCamera::fitToModel(
        mirror, mirror.params().center, cv::Vec2d(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1), 4);
    const cv::Vec3d start = car.planarPose(0), end = car.planarPose(car.time());
    cv::Vec2d sum;
    const int seeds = 5;
    for (int seed = 40; seed < 40 + seeds; ++seed) {  // not the seeds of the README's diagnosis (20-27)
        WheelPiOptions o;
        o.sensors = WheelPiSensors::WHEELS_IMU;
        o.vo.ekf.noise = cv::omnidata::ImuNoise::preset("good");
        o.gyroBiasFromRest = gyroBiasFromRest;
        o.standstill.enabled = false;  // the prior alone (the zero-rate rows of the final stop also pull the heading)
        WheelPiPipeline p(camera, o);
        const std::vector<cv::omnidata::ImuSample> imu = synthesizeImu(car, 200, o.vo.ekf.noise, seed + 1);
        const std::vector<cv::omnidata::WheelSample> wheels =
            synthesizeWheels(car, WheelEncoderOptions(), seed * 31 + 7);
        size_t wi = 0;
        for (const cv::omnidata::ImuSample& s : imu) {
            p.feedImu(s);
            for (; wi < wheels.size() && wheels[wi].t <= s.t + 1e-9; ++wi)
                p.feedWheels(wheels[wi].t, (1 + slip) * wheels[wi].left, (1 + slip) * wheels[wi].right);
        }
        bool valid = false;
        const cv::omnieval::StampedPose b = p.bodyPoseNow(valid);
        EXPECT_TRUE(valid);
        const cv::Matx33d R = b.rotation();
        sum[0] += std::abs(std::remainder(std::atan2(R(1, 0), R(0, 0)) - (end[2] - start[2]), 2 * CV_PI));
        // The odometry frame is the start pose: rotate the truth's displacement into it.
        const double c = std::cos(start[2]), sn = std::sin(start[2]), dx = end[0] - start[0], dy = end[1] - start[1];
        sum[1] += std::hypot(b.position[0] - (c * dx + sn * dy), b.position[1] - (-sn * dx + c * dy));
    }
    return sum * (1.0 / seeds);
}

TEST(WheelPi_Heading, rest_gyro_bias_sigma_is_that_of_the_window_mean) {
    cv::omnidata::ImuNoise n;
    n.gyroNoise = 2e-4;
    n.gyroBiasWalk = 1e-5;
    EXPECT_NEAR(restGyroBiasSigma(n, 0.5), std::sqrt(4e-8 / 0.5 + 1e-10 * 0.5), 1e-12);
    EXPECT_DOUBLE_EQ(restGyroBiasSigma(cv::omnidata::ImuNoise(), 1.0), 1e-6);  // an ideal gyro: the floor
    EXPECT_NE(cvErrorMessage([&] { restGyroBiasSigma(n, 0); }).find("seconds 0"), std::string::npos);
    n.gyroNoise = -1;
    EXPECT_NE(cvErrorMessage([&] { restGyroBiasSigma(n, 1); }).find("restGyroBiasSigma"), std::string::npos);
    // The pipeline uses it unless told otherwise.
    WheelPiOptions o;
    EXPECT_TRUE(o.gyroBiasFromRest);
}

TEST(WheelPi_Heading, imu_and_wheels_keep_the_heading_through_the_u_turns_of_the_loop) {
    const GroundVehicle car = driveRoute(groundRoute(SceneType::URBAN_CANYON));
    // Measured (seeds 40-44): 21.1 mrad / 0.96 m without slip, 21.2 mrad / 1.01 m with 5 % slip; with the old
    // fixed prior of 1e-3 rad/s the U-turns pulled the bias and the heading: 48.8 mrad / 2.07 m and
    // 83.8 mrad / 3.80 m.
    for (double slip : {0.0, 0.05}) {
        const cv::Vec2d e = meanFinalErrors(car, true, slip);
        EXPECT_LT(e[0], 0.030) << "slip " << slip;
        EXPECT_LT(e[1], 1.3) << "slip " << slip;
    }
    const cv::Vec2d old = meanFinalErrors(car, false, 0.05);
    EXPECT_GT(old[0], 0.060);
}

}  // namespace
}  // namespace opencv_test
