// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// EuRoC / Kalibr sensor.yaml: the published EuRoC file, round trips and every malformed entry.
#include "test_precomp.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"

#include <fstream>

namespace opencv_test {
namespace {

std::string writeText(const std::string& text) {
    const std::string path = cv::tempfile("_sensor.yaml");
    std::ofstream(path) << text;
    return path;
}

/** readSensorYaml refuses @p text with a cv::Exception naming the file and @p what. */
void expectParseErrorNaming(const std::string& text, const std::string& what) {
    const std::string path = writeText(text);
    EXPECT_TRUE(throwsCvErrorNaming([&] { readSensorYaml(path); }, path)) << text;
    EXPECT_TRUE(throwsCvErrorNaming([&] { readSensorYaml(path); }, what)) << text;
    std::remove(path.c_str());
}

// imu0/sensor.yaml as published with the EuRoC MAV data set (no %YAML line, comments, multi-line data).
const char* kEurocImu = R"(# General sensor definitions.
sensor_type: imu
comment: VI-Sensor IMU (ADIS16448)

# Sensor extrinsics wrt. the body-frame.
T_BS:
  cols: 4
  rows: 4
  data: [1.0, 0.0, 0.0, 0.0,
         0.0, 1.0, 0.0, 0.0,
         0.0, 0.0, 1.0, 0.0,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 200

# inertial sensor noise model parameters (static)
gyroscope_noise_density: 1.6968e-04     # [ rad / s / sqrt(Hz) ]   ( gyro "white noise" )
gyroscope_random_walk: 1.9393e-05       # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )
accelerometer_noise_density: 2.0000e-3  # [ m / s^2 / sqrt(Hz) ]   ( accel "white noise" )
accelerometer_random_walk: 3.0000e-3    # [ m / s^3 / sqrt(Hz) ].  ( accel bias diffusion )
)";

TEST(Omnidata_SensorYaml, reads_the_euroc_imu_file) {
    const std::string path = writeText(kEurocImu);
    const SensorYaml s = readSensorYaml(path);
    std::remove(path.c_str());
    EXPECT_EQ("imu", s.sensorType);
    EXPECT_EQ(200.0, s.rateHz);
    EXPECT_LT(cv::norm(s.R_BS - Matx33d::eye(), NORM_INF), 1e-15);
    EXPECT_EQ(0.0, cv::norm(s.t_BS));
    // The densities are the ones our "good" preset copies from the same data set.
    const ImuNoise good = ImuNoise::preset("good");
    EXPECT_DOUBLE_EQ(good.gyroNoise, s.noise.gyroNoise);
    EXPECT_DOUBLE_EQ(good.gyroBiasWalk, s.noise.gyroBiasWalk);
    EXPECT_DOUBLE_EQ(good.accNoise, s.noise.accNoise);
    EXPECT_DOUBLE_EQ(good.accBiasWalk, s.noise.accBiasWalk);
}

TEST(Omnidata_SensorYaml, camera_round_trip) {
    SensorYaml cam;
    cam.sensorType = "camera";
    cam.rateHz = 30;
    cam.resolution = Size(480, 480);
    const double a = 0.3;  // a rotation about z and an offset
    cam.R_BS = Matx33d(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
    cam.t_BS = Vec3d(0.01, -0.02, 0.08);
    const std::string path = cv::tempfile("_cam.yaml");
    writeSensorYaml(path, cam);
    const SensorYaml back = readSensorYaml(path);
    std::remove(path.c_str());
    EXPECT_EQ("camera", back.sensorType);
    EXPECT_EQ(30.0, back.rateHz);
    EXPECT_EQ(Size(480, 480), back.resolution);
    EXPECT_LT(cv::norm(back.R_BS - cam.R_BS, NORM_INF), 1e-11);
    EXPECT_LT(cv::norm(back.t_BS - cam.t_BS), 1e-12);
    EXPECT_EQ(0.0, back.noise.gyroNoise);  // cameras carry no IMU densities
}

TEST(Omnidata_SensorYaml, imu_round_trip) {
    SensorYaml imu;
    imu.sensorType = "imu";
    imu.rateHz = 400;
    imu.noise = ImuNoise::preset("cheap");
    const std::string path = cv::tempfile("_imu.yaml");
    writeSensorYaml(path, imu);
    const SensorYaml back = readSensorYaml(path);
    std::remove(path.c_str());
    EXPECT_EQ(400.0, back.rateHz);
    EXPECT_DOUBLE_EQ(imu.noise.gyroNoise, back.noise.gyroNoise);
    EXPECT_DOUBLE_EQ(imu.noise.gyroBiasWalk, back.noise.gyroBiasWalk);
    EXPECT_DOUBLE_EQ(imu.noise.accNoise, back.noise.accNoise);
    EXPECT_DOUBLE_EQ(imu.noise.accBiasWalk, back.noise.accBiasWalk);
}

TEST(Omnidata_SensorYaml, rejects_malformed_files_naming_file_and_key) {
    EXPECT_THROW(readSensorYaml("/nonexistent/sensor.yaml"), cv::Exception);
    const std::string good = kEurocImu;
    auto replace = [&good](const std::string& from, const std::string& to) {
        std::string s = good;
        const size_t at = s.find(from);
        CV_Assert(at != std::string::npos);
        return s.replace(at, from.size(), to);
    };
    const std::pair<std::string, std::string> cases[] = {
        {replace("sensor_type: imu\n", ""), "sensor_type"},
        {replace("rate_hz: 200", "rate_hz: 0"), "rate_hz"},
        {replace("rate_hz: 200", "rate_hz: fast"), "rate_hz"},
        {replace("rows: 4", "rows: 3"), "T_BS"},
        {replace("0.0, 0.0, 0.0, 1.0]", "0.0, 0.0, 1.0]"), "T_BS.data"},
        {replace("0.0, 0.0, 0.0, 1.0]", "0.0, 0.0, 0.5, 1.0]"), "T_BS"},
        {replace("data: [1.0, 0.0", "data: [2.0, 0.0"), "T_BS"},
        {replace("data: [1.0, 0.0", "data: [x, 0.0"), "T_BS.data"},
        {replace("gyroscope_noise_density: 1.6968e-04", "gyroscope_noise_density: -1.0"), "gyroscope_noise_density"},
        {replace("accelerometer_random_walk: 3.0000e-3", "accelerometer_walk: 3.0000e-3"), "accelerometer_random_walk"},
        {good + "resolution: [480]\n", "resolution"},
        {"T_BS: [unclosed\n", "file"},
    };
    for (const auto& c : cases) {
        expectParseErrorNaming(c.first, c.second);
    }
}

// readSensorYaml reads its subset itself: OpenCV 4.6's YAML parser hangs or terminates the program on some of
// these (fuzz/fuzz_omnidata_sensor_yaml.cpp; fuzz/regressions/omnidata_sensor_yaml/).
TEST(Omnidata_SensorYaml, malformed_yaml_is_a_parse_error_naming_the_line) {
    const std::pair<std::string, std::string> cases[] = {
        {" x: 0\n- a-\n \n", "line 1"},  // indentation without a block
        {std::string("sensor_type: imu\n\0\xff", 19), "control character"},
        {"T_BS:\n  data:\n    cols: 4\n", "line 2"},  // nested blocks
        {"rate_hz: 1\nrate_hz: 2\n", "line 2"},       // duplicate key
        {"T_BS: [1, 2\n", "unclosed '['"},
        {std::string(kEurocImu) + "resolution: [1e300, 480]\n", "resolution"},  // would not fit an int
    };
    for (const auto& c : cases) {
        expectParseErrorNaming(c.first, c.second);
    }
}

}  // namespace
}  // namespace opencv_test
