// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The WheelPi config file (YAML through rv::apps::ConfigReader: errors name file, key and value).
#include "wheelpi/config.hpp"
#include "robovision/apps/config_reader.hpp"
#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnisim/flight.hpp"

namespace rv {
namespace apps {

namespace {

/** An optional section, or none (has() false for every key). */
bool sectionIf(const ConfigReader& cfg, const std::string& key, ConfigReader& out) {
    if (!cfg.has(key)) return false;
    out = cfg.section(key);
    return true;
}

std::string oneOf(const ConfigReader& cfg, const std::string& key, const std::string& fallback,
                  const std::vector<std::string>& words) {
    const std::string v = cfg.textOr(key, fallback);
    for (const std::string& w : words)
        if (v == w) return v;
    std::string all;
    for (const std::string& w : words) all += (all.empty() ? "" : ", ") + w;
    cfg.fail(key, "'" + v + "' is not one of " + all);
}

void readWheels(const ConfigReader& w, cv::omnivio::WheelFusionOptions& o) {
    o.trackWidth = w.realOr("track_width", o.trackWidth, 0.01, 10);
    o.forwardSigma = w.realOr("forward_sigma", o.forwardSigma, 1e-6, 10);
    o.forwardSlipSigma = w.realOr("forward_slip_sigma", o.forwardSlipSigma, 0, 1);
    o.lateralSigma = w.realOr("lateral_sigma", o.lateralSigma, 1e-6, 10);
    o.verticalSigma = w.realOr("vertical_sigma", o.verticalSigma, 1e-6, 10);
    o.planar = w.flagOr("planar", o.planar);
    o.heightSigma = w.realOr("height_sigma", o.heightSigma, 1e-6, 10);
}

void readCalibration(const ConfigReader& c, cv::omnivio::WheelCalibrationOptions& o) {
    o.enabled = c.flagOr("enabled", o.enabled);
    o.scaleSigma = c.realOr("scale_sigma", o.scaleSigma, 1e-6, 1);
    o.trackWidthSigma = c.realOr("track_width_sigma", o.trackWidthSigma, 1e-6, 1);
    o.scaleRandomWalk = c.realOr("scale_random_walk", o.scaleRandomWalk, 0, 1);
    o.trackWidthRandomWalk = c.realOr("track_width_random_walk", o.trackWidthRandomWalk, 0, 1);
    o.useYawRate = c.flagOr("use_yaw_rate", o.useYawRate);
    o.yawRateSigma = c.realOr("yaw_rate_sigma", o.yawRateSigma, 1e-6, 10);
    o.yawRateInterval = c.realOr("yaw_rate_interval_s", o.yawRateInterval, 1e-3, 60);
}

void readStandstill(const ConfigReader& c, StandstillOptions& o) {
    o.enabled = c.flagOr("enabled", o.enabled);
    o.wheelSpeed = c.realOr("wheel_speed", o.wheelSpeed, 0, 1);
    o.window = c.realOr("window_s", o.window, 0.02, 60);
    o.maxGyroScatter = c.realOr("max_gyro_scatter", o.maxGyroScatter, 1e-6, 10);
    o.zeroRate = c.flagOr("zero_rate", o.zeroRate);
    o.velocitySigma = c.realOr("velocity_sigma", o.velocitySigma, 0, 10);
}

void readVo(const ConfigReader& v, cv::omnivio::OmniVoOptions& o, bool& gyroBiasFromRest) {
    const std::string method = oneOf(v, "method", "inverse", {"inverse", "forward", "frame-to-frame"});
    if (method == "frame-to-frame")
        o.method = cv::omnivio::VoMethod::FRAME_TO_FRAME;
    else
        o.window.method = cv::omnivio::parseMotionMethod(method);
    o.tracker.maxFeatures = v.integerOr("max_features", o.tracker.maxFeatures, 10, 5000);
    o.window.windowLength = v.integerOr("window", o.window.windowLength, 2, cv::omnivio::kMaxWindow);
    o.window.minObservations = std::min(o.window.minObservations, o.window.windowLength);
    o.imuInitSeconds = v.realOr("imu_init_s", o.imuInitSeconds, 0.005, 10);
    o.ekf.initialGyroBiasSigma = v.realOr("initial_gyro_bias_sigma", o.ekf.initialGyroBiasSigma, 1e-6, 1);
    // A sigma given without gyro_bias_from_rest is meant to be used.
    gyroBiasFromRest = v.flagOr("gyro_bias_from_rest", gyroBiasFromRest && !v.has("initial_gyro_bias_sigma"));
    o.visionCovarianceScale = v.realOr("vision_covariance_scale", o.visionCovarianceScale, 1e-3, 1e6);
    o.visionRotationDrift = v.realOr("vision_rotation_drift", o.visionRotationDrift, 0, 1);
    o.visionDriftRate = v.realOr("vision_drift_rate", o.visionDriftRate, 0, 1);
}

void readSimulation(const ConfigReader& s, WheelPiSimulation& o) {
    o.scene = oneOf(s, "scene", o.scene, {"urban_canyon", "indoor"});
    o.seed = s.integerOr("seed", o.seed, 0, 1000000);
    o.imuPreset = oneOf(s, "imu_preset", o.imuPreset, {"ideal", "good", "cheap"});
    o.imageSize = s.integerOr("image_size", o.imageSize, 64, 2048);
    o.supersample = s.integerOr("supersample", o.supersample, 1, 4);
    o.cameraRate = s.realOr("camera_rate_hz", o.cameraRate, 1, 100);
    o.controlRate = s.realOr("control_rate_hz", o.controlRate, 1, 500);
    o.maxDuration = s.realOr("max_duration_s", o.maxDuration, 1, 36000);
    o.encoder.longitudinalSlip = s.realOr("slip", o.encoder.longitudinalSlip, 0, 0.5);
    o.vehicle.lateralSlip = s.realOr("lateral_slip", o.vehicle.lateralSlip, 0, 1);
    o.follower.cruiseSpeed = s.realOr("cruise_speed", o.follower.cruiseSpeed, 0.05, 3);
    o.follower.lookahead = s.realOr("lookahead", o.follower.lookahead, 0.05, 20);
    o.encoder.rate = s.realOr("wheel_rate_hz", o.encoder.rate, 1, 1000);
    o.encoder.ticksPerRevolution = s.integerOr("ticks_per_revolution", o.encoder.ticksPerRevolution, 1, 1 << 20);
    o.encoder.wheelRadius = s.realOr("wheel_radius", o.encoder.wheelRadius, 0.005, 2);
    o.encoder.speedNoise = s.realOr("wheel_speed_noise", o.encoder.speedNoise, 0, 1);
}

}  // namespace

WheelPiConfig loadWheelPiConfig(const std::string& file) {
    const ConfigReader cfg = ConfigReader::open(file);
    WheelPiConfig c;
    c.estimator.sensors =
        parseWheelPiSensors(oneOf(cfg, "sensors", "all", {"wheels", "wheels+imu", "vo", "vo+imu", "all"}));
    c.imuNoise = oneOf(cfg, "imu_noise", c.imuNoise, {"ideal", "good", "cheap"});
    c.estimator.maxWheelGap = cfg.realOr("max_wheel_gap_s", c.estimator.maxWheelGap, 1e-3, 10);
    ConfigReader section = cfg;
    if (sectionIf(cfg, "wheels", section)) readWheels(section, c.estimator.wheels);
    if (sectionIf(cfg, "calibration", section)) readCalibration(section, c.estimator.calibration);
    if (sectionIf(cfg, "standstill", section)) readStandstill(section, c.estimator.standstill);
    if (sectionIf(cfg, "vo", section)) readVo(section, c.estimator.vo, c.estimator.gyroBiasFromRest);
    if (sectionIf(cfg, "simulation", section)) readSimulation(section, c.simulation);
    c.estimator.vo.ekf.noise = cv::omnidata::ImuNoise::preset(c.imuNoise);
    cv::omnisim::Flight::cameraToBody(c.estimator.vo.ekf.R_BC, c.estimator.vo.ekf.t_BC);  // omni_sim's rig by default
    c.estimator.validate();
    return c;
}

}  // namespace apps
}  // namespace rv
