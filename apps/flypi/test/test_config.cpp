// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// flypi.yaml: the bundled file loads; bad keys name file and key.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

std::string bundledConfig() { return std::string(RV_FLYPI_DATA_DIR) + "/flypi.yaml"; }

TEST(FlyPi_Config, bundled_file_loads) {
    const FlyPiConfig c = loadFlyPiConfig(bundledConfig());
    const FlyPiConfig d = defaultFlyPiConfig();
    EXPECT_TRUE(c.vo.useImu);
    EXPECT_EQ(c.epf.window, 5);
    EXPECT_EQ(c.controller.kp, d.controller.kp);
    EXPECT_EQ(c.sim.bounds.lo, d.sim.bounds.lo);
    EXPECT_EQ(c.vo.ekf.t_BC, d.vo.ekf.t_BC);  // omni_sim's rig
    EXPECT_TRUE(c.calibrationFile.empty());
    EXPECT_EQ(c.vo.ekf.initialScaleSigma, d.vo.ekf.initialScaleSigma);  // the file lists the defaults
    EXPECT_EQ(c.sim.readyScaleSigma, d.sim.readyScaleSigma);
    EXPECT_EQ(c.sim.readyTimeoutSeconds, d.sim.readyTimeoutSeconds);
    EXPECT_FALSE(c.vo.revisit.enabled);  // map reuse is an option: it did not generalise (README)
    EXPECT_FALSE(cv::omnivio::OmniVoOptions().revisit.enabled);
    EXPECT_EQ(c.vo.revisit.nearDistance, d.vo.revisit.nearDistance);
    EXPECT_EQ(c.vo.revisit.chi2Gate, d.vo.revisit.chi2Gate);
}

TEST(FlyPi_Config, bad_values_name_file_and_key) {
    auto error = [](const std::string& body) {
        const std::string file = writeTempFile("_flypi.yaml", "%YAML:1.0\n---\n" + body);
        std::string m = cvErrorMessage([&] { loadFlyPiConfig(file); });
        return m.find(file) == std::string::npos ? "file not named: " + m : m;
    };
    std::string m = error("controller:\n   kp: [1.0, 2.0]\n");
    EXPECT_NE(m.find("'controller.kp'"), std::string::npos) << m;
    m = error("controller:\n   max_tilt_deg: 75\n");
    EXPECT_NE(m.find("'controller.max_tilt_deg': 75 is outside"), std::string::npos) << m;
    m = error("epf:\n   window: 4\n");
    EXPECT_NE(m.find("'epf.window': must be odd"), std::string::npos) << m;
    m = error("epf:\n   delay_samples: 20\n");
    EXPECT_NE(m.find("'epf.delay_samples'"), std::string::npos) << m;
    m = error("imu:\n   preset: perfect\n");
    EXPECT_NE(m.find("'imu.preset'"), std::string::npos) << m;
    m = error("vo:\n   use_imu: maybe\n");
    EXPECT_NE(m.find("'vo.use_imu'"), std::string::npos) << m;
    m = error("sim:\n   image_size: .nan\n");
    EXPECT_NE(m.find("'sim.image_size'"), std::string::npos) << m;
    m = error("sim:\n   bounds:\n      min: [0, 0, 0]\n");
    EXPECT_NE(m.find("'sim.bounds.max': missing"), std::string::npos) << m;
    m = error("vo:\n   initial_scale_sigma: 0\n");
    EXPECT_NE(m.find("'vo.initial_scale_sigma': 0 is outside"), std::string::npos) << m;
    m = error("sim:\n   ready_scale_sigma: 2\n");
    EXPECT_NE(m.find("'sim.ready_scale_sigma': 2 is outside"), std::string::npos) << m;
    m = error("sim:\n   ready_timeout_seconds: -1\n");
    EXPECT_NE(m.find("'sim.ready_timeout_seconds'"), std::string::npos) << m;
    m = error("vo:\n   revisit:\n      near_distance: -1\n");
    EXPECT_NE(m.find("'vo.revisit.near_distance': -1 is outside"), std::string::npos) << m;
    m = error("vo:\n   revisit:\n      min_inliers: 3\n");
    EXPECT_NE(m.find("'vo.revisit.min_inliers'"), std::string::npos) << m;
    m = error("vo:\n   revisit:\n      enabled: perhaps\n");
    EXPECT_NE(m.find("'vo.revisit.enabled'"), std::string::npos) << m;
    m = error("vo: 3\n");
    EXPECT_NE(m.find("'vo': expected a map"), std::string::npos) << m;
    EXPECT_NE(cvErrorMessage([] { loadFlyPiConfig("/nonexistent/flypi.yaml"); }).find("not found"), std::string::npos);
}

TEST(FlyPi_Config, bundled_missions_are_inside_the_room) {
    const FlyPiConfig c = defaultFlyPiConfig();
    for (const char* name : {"office_eight", "square", "takeoff_land"}) {
        const Mission m = loadMission(std::string(RV_FLYPI_DATA_DIR) + "/" + name + ".yaml", c.sim.bounds);
        EXPECT_GE(m.waypoints.size(), 2u) << name;
        EXPECT_LE(m.waypoints.back().position[2], 0.05) << name << ": ends with a landing";
    }
}

}  // namespace
}  // namespace opencv_test
