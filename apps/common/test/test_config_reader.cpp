// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ConfigReader: typed values, fallbacks, and errors that name file, key path and value.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

const char* kConfig =
    "%YAML:1.0\n"
    "---\n"
    "name: flypi\n"
    "calibration: calib/calib_results.txt\n"
    "rate: 30\n"
    "controller:\n"
    "   kp: 2.5\n"
    "   gains: [1.0, 2.0, 3.0]\n"
    "   short: [1.0, 2.0]\n"
    "   word: fast\n"
    "   bad: .nan\n"
    "   on: true\n"
    "   off: 0\n";

TEST(AppsCommon_ConfigReader, reads_typed_values) {
    const std::string file = writeTempFile("_cfg.yaml", kConfig);
    const ConfigReader cfg = ConfigReader::open(file);
    EXPECT_EQ(cfg.text("name"), "flypi");
    EXPECT_EQ(cfg.integer("rate", 1, 100), 30);
    EXPECT_EQ(cfg.real("rate", 1, 100), 30.0);  // an integer is a valid real
    const ConfigReader c = cfg.section("controller");
    EXPECT_DOUBLE_EQ(c.real("kp", 0, 10), 2.5);
    EXPECT_EQ(c.vec3("gains", 0, 5), cv::Vec3d(1, 2, 3));
    EXPECT_TRUE(c.flagOr("on", false));
    EXPECT_FALSE(c.flagOr("off", true));
    EXPECT_TRUE(c.has("word"));
    EXPECT_FALSE(c.has("absent"));
}

TEST(AppsCommon_ConfigReader, fallbacks_only_when_absent) {
    const ConfigReader c = ConfigReader::open(writeTempFile("_cfg.yaml", kConfig)).section("controller");
    EXPECT_EQ(c.realOr("absent", 7.0, 0, 10), 7.0);
    EXPECT_EQ(c.integerOr("absent", 3, 0, 10), 3);
    EXPECT_EQ(c.textOr("absent", "x"), "x");
    EXPECT_EQ(c.vec3Or("absent", cv::Vec3d(4, 5, 6), 0, 10), cv::Vec3d(4, 5, 6));
    // present but bad: still an error
    EXPECT_NE(cvErrorMessage([&] { c.realOr("kp", 1.0, 0, 1); }), "");
    EXPECT_NE(cvErrorMessage([&] { c.realOr("bad", 1.0, 0, 1); }), "");
}

TEST(AppsCommon_ConfigReader, resolves_paths_next_to_the_file) {
    const std::string file = writeTempFile("_cfg.yaml", kConfig);
    const std::string expected =
        (std::filesystem::path(file).parent_path() / "calib" / "calib_results.txt").lexically_normal().string();
    EXPECT_EQ(ConfigReader::open(file).path("calibration"), expected);
}

TEST(AppsCommon_ConfigReader, errors_name_file_key_and_value) {
    const std::string file = writeTempFile("_cfg.yaml", kConfig);
    const ConfigReader cfg = ConfigReader::open(file);
    const ConfigReader c = cfg.section("controller");
    std::string m = cvErrorMessage([&] { cfg.real("missing_key", 0, 1); });
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("'missing_key': missing"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.real("kp", 0, 1); });
    EXPECT_NE(m.find("'controller.kp': 2.5 is outside [0, 1]"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.real("word", 0, 1); });
    EXPECT_NE(m.find("expected a number, got 'fast'"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.real("bad", 0, 1); });
    EXPECT_NE(m.find("'controller.bad'"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.vec3("short", 0, 5); });
    EXPECT_NE(m.find("a list of 2"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.vec3("gains", 0, 2.5); });
    EXPECT_NE(m.find("'controller.gains[2]': 3 is outside"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.integer("kp", 0, 10); });
    EXPECT_NE(m.find("expected an integer"), std::string::npos) << m;
    m = cvErrorMessage([&] { c.flagOr("word", false); });
    EXPECT_NE(m.find("expected true or false"), std::string::npos) << m;
    m = cvErrorMessage([&] { cfg.section("name"); });
    EXPECT_NE(m.find("expected a map"), std::string::npos) << m;
    EXPECT_NE(cvErrorMessage([&] { cfg.section("nothing"); }).find("'nothing': missing"), std::string::npos);
}

TEST(AppsCommon_ConfigReader, bad_files) {
    EXPECT_NE(cvErrorMessage([] { ConfigReader::open("/nonexistent/flypi.yaml"); }).find("not found"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([] { ConfigReader::open(""); }), "");
    const std::string broken = writeTempFile("_broken.yaml", "%YAML:1.0\n---\nkey: [1, 2\nother: {\n");
    const std::string m = cvErrorMessage([&] { ConfigReader::open(broken); });
    EXPECT_NE(m.find(broken), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;  // one line
}

}  // namespace
}  // namespace opencv_test
