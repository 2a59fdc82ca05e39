// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPi's heading on the 200 m loop without images: the gyro bias prior of the static initialisation.
#include "image_free_drive.hpp"

namespace opencv_test {
namespace {

using namespace cv::omnisim;

/** Mean final heading error (rad) and position error (m) of IMU + wheels on the 200 m urban loop (two U-turns of
3 m radius), the encoders over-reading by `slip`; the gyro bias prior alone (the zero-rate rows of the final stop
also pull the heading). */
cv::Vec2d meanFinalErrors(const GroundVehicle& car, bool gyroBiasFromRest, double slip) {
    const ImageFreeDriveErrors e = driveImageFree(
        car,
        [&](WheelPiOptions& o) {
            o.gyroBiasFromRest = gyroBiasFromRest;
            o.standstill.enabled = false;
        },
        slip);
    return cv::Vec2d(e.heading, e.position);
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
