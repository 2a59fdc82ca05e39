// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// flypi.yaml -> FlyPiConfig, over the defaults; every value range-checked with file and key in the message.
#include "flypi/config.hpp"
#include "opencv2/omnisim/flight.hpp"
#include "robovision/apps/config_reader.hpp"

namespace rv {
namespace apps {

namespace {

void readImu(const ConfigReader& c, FlyPiConfig& cfg) {
    cv::omnidata::ImuNoise& n = cfg.vo.ekf.noise;
    if (c.has("preset")) {
        const std::string preset = c.text("preset");
        if (preset != "ideal" && preset != "good" && preset != "cheap")
            c.fail("preset", "'" + preset + "' is not one of ideal, good, cheap");
        n = cv::omnidata::ImuNoise::preset(preset);
    }
    n.gyroNoise = c.realOr("gyro_noise_density", n.gyroNoise, 0.0, 1.0);
    n.gyroBiasWalk = c.realOr("gyro_random_walk", n.gyroBiasWalk, 0.0, 1.0);
    n.accNoise = c.realOr("acc_noise_density", n.accNoise, 0.0, 10.0);
    n.accBiasWalk = c.realOr("acc_random_walk", n.accBiasWalk, 0.0, 10.0);
}

/** vo.revisit: the anchor maps relocalised against when the eight passes its crossing and start again. */
void readRevisit(const ConfigReader& c, cv::omnivio::RevisitOptions& r) {
    r.enabled = c.flagOr("enabled", r.enabled);
    r.maxAnchors = c.integerOr("max_anchors", r.maxAnchors, 1, 1000);
    r.anchorSpacing = c.realOr("anchor_spacing", r.anchorSpacing, 0.01, 100.0);
    r.anchorMaxPositionSigma = c.realOr("anchor_max_position_sigma", r.anchorMaxPositionSigma, 1e-4, 10.0);
    r.anchorMaxRotationSigma = c.realOr("anchor_max_rotation_sigma", r.anchorMaxRotationSigma, 1e-4, 1.0);
    r.anchorWindowSeconds = c.realOr("anchor_window_seconds", r.anchorWindowSeconds, 0.01, 1e4);
    r.nearDistance = c.realOr("near_distance", r.nearDistance, 0.01, 100.0);
    r.nearAngleDeg = c.realOr("near_angle_deg", r.nearAngleDeg, 0.1, 180.0);
    r.minAnchorAgeSeconds = c.realOr("min_anchor_age", r.minAnchorAgeSeconds, 0.0, 1e4);
    r.attemptInterval = c.integerOr("attempt_interval", r.attemptInterval, 1, 1000);
    r.minInliers = c.integerOr("min_inliers", r.minInliers, 6, 10000);
    r.covarianceScale = c.realOr("covariance_scale", r.covarianceScale, 1e-3, 1e3);
    r.chi2Gate = c.realOr("chi2_gate", r.chi2Gate, 0.1, 1e4);
}

void readVo(const ConfigReader& c, cv::omnivio::OmniVoOptions& vo) {
    vo.useImu = c.flagOr("use_imu", vo.useImu);
    vo.tracker.maxFeatures = c.integerOr("max_features", vo.tracker.maxFeatures, 10, 5000);
    vo.tracker.fastThreshold = c.integerOr("fast_threshold", vo.tracker.fastThreshold, 1, 255);
    vo.window.windowLength = c.integerOr("window", vo.window.windowLength, 2, 30);
    vo.window.minObservations = std::min(vo.window.minObservations, vo.window.windowLength);
    vo.keyframeParallaxDeg = c.realOr("keyframe_parallax_deg", vo.keyframeParallaxDeg, 0.01, 30.0);
    vo.initParallaxDeg = c.realOr("init_parallax_deg", vo.initParallaxDeg, 0.1, 30.0);
    vo.imuInitSeconds = c.realOr("imu_init_seconds", vo.imuInitSeconds, 0.005, 10.0);
    vo.maxFrameGap = c.realOr("max_frame_gap", vo.maxFrameGap, 0.01, 10.0);
    vo.ekf.initialScaleSigma = c.realOr("initial_scale_sigma", vo.ekf.initialScaleSigma, 1e-3, 10.0);
    if (c.has("t_body_camera")) vo.ekf.t_BC = c.vec3("t_body_camera", -10.0, 10.0);
    if (c.has("revisit")) readRevisit(c.section("revisit"), vo.revisit);
}

void readEpf(const ConfigReader& c, ImuPrefilterOptions& e) {
    e.enabled = c.flagOr("enabled", e.enabled);
    e.window = c.integerOr("window", e.window, 3, 99);
    e.history = c.integerOr("history", e.history, 3, 1000);
    e.delaySamples = c.integerOr("delay_samples", e.delaySamples, 0, 999);
    e.gyroThreshold = c.realOr("gyro_threshold", e.gyroThreshold, 1e-9, 100.0);
    e.accThreshold = c.realOr("acc_threshold", e.accThreshold, 1e-9, 1000.0);
    if (e.window % 2 == 0) c.fail("window", "must be odd, got " + std::to_string(e.window));
    if (e.history < e.window) c.fail("history", "must be >= window (" + std::to_string(e.window) + ")");
    if (e.delaySamples >= e.history) c.fail("delay_samples", "must be < history (" + std::to_string(e.history) + ")");
}

void readController(const ConfigReader& c, FlyPiControllerGains& g) {
    g.kp = c.vec3Or("kp", g.kp, 0.0, 100.0);
    g.kd = c.vec3Or("kd", g.kd, 0.0, 100.0);
    g.ki = c.vec3Or("ki", g.ki, 0.0, 100.0);
    g.maxIntegral = c.realOr("max_integral", g.maxIntegral, 0.0, 100.0);
    g.maxTiltDeg = c.realOr("max_tilt_deg", g.maxTiltDeg, 1.0, 60.0);
    g.maxUpAcc = c.realOr("max_up_acc", g.maxUpAcc, 0.1, 50.0);
    g.maxDownAcc = c.realOr("max_down_acc", g.maxDownAcc, 0.1, 9.0);
}

void readSim(const ConfigReader& c, FlyPiSimConfig& s) {
    s.imageSize = c.integerOr("image_size", s.imageSize, 64, 2048);
    s.supersample = c.integerOr("supersample", s.supersample, 1, 4);
    s.cameraRate = c.realOr("camera_rate", s.cameraRate, 1.0, 200.0);
    s.imuRate = c.realOr("imu_rate", s.imuRate, 10.0, 2000.0);
    s.imuPreset = c.textOr("imu_preset", s.imuPreset);
    if (s.imuPreset != "ideal" && s.imuPreset != "good" && s.imuPreset != "cheap")
        c.fail("imu_preset", "'" + s.imuPreset + "' is not one of ideal, good, cheap");
    s.settleSeconds = c.realOr("settle_seconds", s.settleSeconds, 0.1, 10.0);
    s.visionHeight = c.realOr("vision_height", s.visionHeight, 0.0, 2.0);
    s.speed = c.realOr("speed", s.speed, 0.05, 5.0);
    s.timeoutSeconds = c.realOr("timeout_seconds", s.timeoutSeconds, 1.0, 600.0);
    s.readyScaleSigma = c.realOr("ready_scale_sigma", s.readyScaleSigma, 0.0, 1.0);
    s.readyTimeoutSeconds = c.realOr("ready_timeout_seconds", s.readyTimeoutSeconds, 0.0, 600.0);
    cv::omnisim::QuadrotorParams& q = s.quad;
    q.attitudeTimeConstant = c.realOr("attitude_time_constant", q.attitudeTimeConstant, 1e-3, 2.0);
    q.drag = c.realOr("drag", q.drag, 0.0, 10.0);
    q.wind = c.vec3Or("wind", q.wind, -20.0, 20.0);
    q.gustSigma = c.realOr("gust_sigma", q.gustSigma, 0.0, 10.0);
    if (c.has("bounds")) s.bounds = WorldBounds::read(c.section("bounds"));
}

}  // namespace

FlyPiConfig defaultFlyPiConfig() {
    FlyPiConfig cfg;
    cfg.vo.useImu = true;
    cv::omnisim::Flight::cameraToBody(cfg.vo.ekf.R_BC, cfg.vo.ekf.t_BC);
    // The segment's first scale is the EKF's metric displacement since the VO's reference frame (after the static
    // start and a take-off of about a metre: a few per cent off); the omnivio default 1.0 (unknown) let the first
    // VO updates swing it and leave a 0.1 m offset in the estimate (seed 0).
    cfg.vo.ekf.initialScaleSigma = 0.2;
    // The office room of omni_sim's office_eight scene (walls at x +-5.7 m, y +-4.1 m, ceiling 3 m), 0.5-0.7 m inside.
    cfg.sim.bounds.lo = cv::Vec3d(-5.0, -3.5, 0.0);
    cfg.sim.bounds.hi = cv::Vec3d(5.0, 3.5, 2.5);
    return cfg;
}

FlyPiConfig loadFlyPiConfig(const std::string& file) {
    const ConfigReader cfg = ConfigReader::open(file);
    FlyPiConfig c = defaultFlyPiConfig();
    if (cfg.has("calibration")) c.calibrationFile = cfg.path("calibration");
    if (cfg.has("imu")) readImu(cfg.section("imu"), c);
    if (cfg.has("vo")) readVo(cfg.section("vo"), c.vo);
    if (cfg.has("epf")) readEpf(cfg.section("epf"), c.epf);
    if (cfg.has("controller")) readController(cfg.section("controller"), c.controller);
    if (cfg.has("sim")) readSim(cfg.section("sim"), c.sim);
    try {
        c.vo.validate();
        c.controller.validate();
        c.epf.validate();
    } catch (const cv::Exception& e) {
        CV_Error(cv::Error::StsBadArg, file + ": " + e.err);
    }
    return c;
}

}  // namespace apps
}  // namespace rv
