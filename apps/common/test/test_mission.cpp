// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Mission files: defaults and per-waypoint values; every bad input (empty, NaN, outside the bounds) names the key.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

WorldBounds room() {
    WorldBounds b;
    b.lo = cv::Vec3d(-5, -5, 0);
    b.hi = cv::Vec3d(5, 5, 3);
    return b;
}

std::string missionText(const std::string& waypoints) {
    return "%YAML:1.0\n---\nname: test\nspeed: 0.5\nhover: 1.5\ntolerance: 0.2\nwaypoints:\n" + waypoints;
}

TEST(AppsCommon_Mission, reads_waypoints_with_defaults) {
    const std::string file = writeTempFile(
        "_mission.yaml", missionText("  - { x: 0, y: 0, z: 1 }\n"
                                     "  - { x: 1.5, y: -2, z: 2.5, yaw: 90, hover: 3, tolerance: 0.05 }\n"));
    const Mission m = loadMission(file, room());
    EXPECT_EQ(m.name, "test");
    EXPECT_DOUBLE_EQ(m.speed, 0.5);
    ASSERT_EQ(m.waypoints.size(), 2u);
    EXPECT_EQ(m.waypoints[0].position, cv::Vec3d(0, 0, 1));
    EXPECT_DOUBLE_EQ(m.waypoints[0].hoverSeconds, 1.5);
    EXPECT_DOUBLE_EQ(m.waypoints[0].tolerance, 0.2);
    EXPECT_DOUBLE_EQ(m.waypoints[0].yawDeg, 0);
    EXPECT_EQ(m.waypoints[1].position, cv::Vec3d(1.5, -2, 2.5));
    EXPECT_DOUBLE_EQ(m.waypoints[1].yawDeg, 90);
    EXPECT_DOUBLE_EQ(m.waypoints[1].hoverSeconds, 3);
    EXPECT_DOUBLE_EQ(m.waypoints[1].tolerance, 0.05);
}

TEST(AppsCommon_Mission, rejects_bad_missions) {
    const WorldBounds b = room();
    auto error = [&](const std::string& text) {
        const std::string file = writeTempFile("_mission.yaml", text);
        return cvErrorMessage([&] { loadMission(file, b); });
    };
    std::string m = error("%YAML:1.0\n---\nname: none\n");
    EXPECT_NE(m.find("'waypoints': missing"), std::string::npos) << m;
    m = error("%YAML:1.0\n---\nwaypoints: []\n");
    EXPECT_NE(m.find("'waypoints'"), std::string::npos) << m;
    m = error(missionText("  - { x: 0, y: .nan, z: 1 }\n"));
    EXPECT_NE(m.find("'waypoints[0].y'"), std::string::npos) << m;
    m = error(missionText("  - { x: 0, y: 0, z: 1 }\n  - { x: 0, y: 0 }\n"));
    EXPECT_NE(m.find("'waypoints[1].z': missing"), std::string::npos) << m;
    m = error(missionText("  - { x: 0, y: 0, z: 1 }\n  - { x: 9, y: 0, z: 1 }\n"));
    EXPECT_NE(m.find("waypoints[1]"), std::string::npos) << m;
    EXPECT_NE(m.find("unreachable"), std::string::npos) << m;
    m = error(missionText("  - { x: 0, y: 0, z: -0.5 }\n"));  // below the floor
    EXPECT_NE(m.find("unreachable"), std::string::npos) << m;
    m = error(missionText("  - { x: 0, y: 0, z: 1, hover: -1 }\n"));
    EXPECT_NE(m.find("'waypoints[0].hover'"), std::string::npos) << m;
    m = error(missionText("  - [0, 0, 1]\n"));
    EXPECT_NE(m.find("expected a map"), std::string::npos) << m;
}

TEST(AppsCommon_Mission, bounds_read_and_checked) {
    const std::string ok = writeTempFile("_b.yaml", "%YAML:1.0\n---\nbounds:\n  min: [-1, -2, 0]\n  max: [1, 2, 3]\n");
    const WorldBounds b = WorldBounds::read(ConfigReader::open(ok).section("bounds"));
    EXPECT_TRUE(b.contains(cv::Vec3d(1, 2, 3)));
    EXPECT_FALSE(b.contains(cv::Vec3d(1.01, 0, 1)));
    EXPECT_FALSE(b.contains(cv::Vec3d(0, 0, std::numeric_limits<double>::quiet_NaN())));
    const std::string bad = writeTempFile("_b.yaml", "%YAML:1.0\n---\nbounds:\n  min: [-1, 2, 0]\n  max: [1, 2, 3]\n");
    EXPECT_NE(
        cvErrorMessage([&] { WorldBounds::read(ConfigReader::open(bad).section("bounds")); }).find("must exceed min"),
        std::string::npos);
}

}  // namespace
}  // namespace opencv_test
