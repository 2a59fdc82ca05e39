// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The WheelPi config: the bundled file holds the defaults; bad values name file and key.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

TEST(WheelPi_Config, bundled_file_holds_the_defaults) {
    const WheelPiConfig c = loadWheelPiConfig(wheelpiData("wheelpi.yaml"));
    const WheelPiConfig d;
    EXPECT_EQ(c.estimator.sensors, WheelPiSensors::ALL);
    EXPECT_DOUBLE_EQ(c.estimator.wheels.trackWidth, d.estimator.wheels.trackWidth);
    EXPECT_DOUBLE_EQ(c.estimator.wheels.forwardSlipSigma, d.estimator.wheels.forwardSlipSigma);
    EXPECT_EQ(c.estimator.vo.tracker.maxFeatures, d.estimator.vo.tracker.maxFeatures);
    EXPECT_EQ(c.estimator.vo.window.windowLength, d.estimator.vo.window.windowLength);
    EXPECT_DOUBLE_EQ(c.estimator.vo.imuInitSeconds, d.estimator.vo.imuInitSeconds);
    EXPECT_DOUBLE_EQ(c.estimator.vo.ekf.initialGyroBiasSigma, d.estimator.vo.ekf.initialGyroBiasSigma);
    EXPECT_EQ(c.estimator.gyroBiasFromRest, d.estimator.gyroBiasFromRest);
    EXPECT_DOUBLE_EQ(c.estimator.vo.visionCovarianceScale, d.estimator.vo.visionCovarianceScale);
    EXPECT_DOUBLE_EQ(c.estimator.vo.visionRotationDrift, d.estimator.vo.visionRotationDrift);
    const cv::omnivio::WheelCalibrationOptions &cc = c.estimator.calibration, &dc = d.estimator.calibration;
    EXPECT_EQ(cc.enabled, dc.enabled);
    EXPECT_DOUBLE_EQ(cc.scaleSigma, dc.scaleSigma);
    EXPECT_DOUBLE_EQ(cc.trackWidthSigma, dc.trackWidthSigma);
    EXPECT_DOUBLE_EQ(cc.scaleRandomWalk, dc.scaleRandomWalk);
    EXPECT_DOUBLE_EQ(cc.trackWidthRandomWalk, dc.trackWidthRandomWalk);
    EXPECT_EQ(cc.useYawRate, dc.useYawRate);
    EXPECT_DOUBLE_EQ(cc.yawRateSigma, dc.yawRateSigma);
    EXPECT_DOUBLE_EQ(cc.yawRateInterval, dc.yawRateInterval);
    EXPECT_EQ(c.simulation.scene, "urban_canyon");
    EXPECT_EQ(c.simulation.imageSize, d.simulation.imageSize);
    EXPECT_DOUBLE_EQ(c.simulation.cameraRate, d.simulation.cameraRate);
    EXPECT_DOUBLE_EQ(c.simulation.follower.cruiseSpeed, d.simulation.follower.cruiseSpeed);
    EXPECT_DOUBLE_EQ(c.simulation.encoder.longitudinalSlip, 0.0);
}

TEST(WheelPi_Config, bad_values_name_file_and_key) {
    const std::string track = wheelpiData("test/bad_track.yaml");
    const std::string e1 = cvErrorMessage([&] { loadWheelPiConfig(track); });
    EXPECT_NE(e1.find("wheels.track_width"), std::string::npos) << e1;
    EXPECT_NE(e1.find("bad_track.yaml"), std::string::npos) << e1;
    const std::string e2 = cvErrorMessage([&] { loadWheelPiConfig(wheelpiData("test/bad_sensors.yaml")); });
    EXPECT_NE(e2.find("'sensors'"), std::string::npos) << e2;
    EXPECT_NE(e2.find("lidar"), std::string::npos) << e2;
    EXPECT_NE(cvErrorMessage([&] { loadWheelPiConfig("/nonexistent/wheelpi.yaml"); }), "");
}

TEST(WheelPi_Config, a_gyro_bias_sigma_given_alone_is_used) {
    const WheelPiConfig c = loadWheelPiConfig(wheelpiData("test/gyro_bias_sigma.yaml"));
    EXPECT_FALSE(c.estimator.gyroBiasFromRest);
    EXPECT_DOUBLE_EQ(c.estimator.vo.ekf.initialGyroBiasSigma, 0.002);
    EXPECT_TRUE(WheelPiConfig().estimator.gyroBiasFromRest);
}

TEST(WheelPi_Config, standstill_section) {
    const StandstillOptions b = loadWheelPiConfig(wheelpiData("wheelpi.yaml")).estimator.standstill, d;
    EXPECT_EQ(b.enabled, d.enabled);
    EXPECT_DOUBLE_EQ(b.wheelSpeed, d.wheelSpeed);
    EXPECT_DOUBLE_EQ(b.window, d.window);
    EXPECT_DOUBLE_EQ(b.maxGyroScatter, d.maxGyroScatter);
    EXPECT_EQ(b.zeroRate, d.zeroRate);
    EXPECT_DOUBLE_EQ(b.velocitySigma, d.velocitySigma);
    const std::string f = writeTempFile(".yaml", "%YAML:1.0\n---\nstandstill:\n  enabled: false\n  window_s: 1.5\n");
    const StandstillOptions c = loadWheelPiConfig(f).estimator.standstill;
    EXPECT_FALSE(c.enabled);
    EXPECT_DOUBLE_EQ(c.window, 1.5);
    const std::string bad = writeTempFile(".yaml", "%YAML:1.0\n---\nstandstill:\n  velocity_sigma: -1\n");
    EXPECT_NE(cvErrorMessage([&] { loadWheelPiConfig(bad); }).find("standstill.velocity_sigma"), std::string::npos);
}

TEST(WheelPi_Config, sensor_names) {
    for (const char* name : {"wheels", "wheels+imu", "vo", "vo+imu", "all"})
        EXPECT_EQ(wheelPiSensorsName(parseWheelPiSensors(name)), name);
    EXPECT_NE(cvErrorMessage([] { parseWheelPiSensors("gps"); }).find("'gps'"), std::string::npos);
}

}  // namespace
}  // namespace opencv_test
