// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_APPS_CONFIG_READER_HPP
#define ROBOVISION_APPS_CONFIG_READER_HPP

#include <opencv2/core.hpp>
#include <memory>
#include <string>

namespace rv {
namespace apps {

/** @brief Typed, range-checked reading of a YAML (or XML/JSON) file through cv::FileStorage.

A reader is one map of the file (the root or a nested section). Every error is a cv::Exception with code
StsBadArg whose message names the file, the full key path ("controller.kp_xy") and the offending value:
a file that cannot be opened or parsed, a missing required key, a wrong type (text where a number is
expected, a list of the wrong length), a non-finite number or a value outside its range. Getters with a
fallback return it when the key is absent but still reject a present key with a bad value.
@code
    const ConfigReader cfg = ConfigReader::open("flypi.yaml");
    const double kp = cfg.section("controller").real("kp", 0.0, 50.0);
    const std::string calib = cfg.path("calibration");   // relative to the config file's folder
@endcode */
class ConfigReader {
public:
    /** @brief Opens and parses the file; throws StsBadArg naming it if it is missing, unreadable or not a map. */
    static ConfigReader open(const std::string& file);

    /** @brief The nested map under key (required); StsBadArg if absent or not a map. */
    ConfigReader section(const std::string& key) const;
    /** @brief Whether the map holds key (with any value). */
    bool has(const std::string& key) const;

    /** @brief Required finite number in [lo, hi]. */
    double real(const std::string& key, double lo, double hi) const;
    /** @brief Optional finite number in [lo, hi]; fallback when absent. */
    double realOr(const std::string& key, double fallback, double lo, double hi) const;
    /** @brief Required integer in [lo, hi] (a number with a fraction is rejected). */
    int integer(const std::string& key, int lo, int hi) const;
    /** @brief Optional integer in [lo, hi]; fallback when absent. */
    int integerOr(const std::string& key, int fallback, int lo, int hi) const;
    /** @brief Required non-empty text. */
    std::string text(const std::string& key) const;
    /** @brief Optional text; fallback when absent. */
    std::string textOr(const std::string& key, const std::string& fallback) const;
    /** @brief Optional switch: true/false, yes/no, on/off or 1/0; fallback when absent. */
    bool flagOr(const std::string& key, bool fallback) const;
    /** @brief Required list of three finite numbers, each in [lo, hi]. */
    cv::Vec3d vec3(const std::string& key, double lo, double hi) const;
    /** @brief Optional list of three finite numbers; fallback when absent. */
    cv::Vec3d vec3Or(const std::string& key, const cv::Vec3d& fallback, double lo, double hi) const;
    /** @brief Required file path (text); a relative path is taken relative to the config file's folder.
    The file itself is not checked here (the caller opens it and reports it). */
    std::string path(const std::string& key) const;

    /** @brief The config file. */
    const std::string& file() const { return file_; }
    /** @brief "file: key 'a.b'" for messages of the caller about a value it rejects after reading. */
    std::string where(const std::string& key) const;
    /** @brief Throws StsBadArg "file: key 'a.b': <what>" (for checks across several keys). */
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;
    /** @brief The map's node (for lists the caller walks itself, e.g. the mission's waypoints). */
    cv::FileNode node() const { return node_; }
    /** @brief Reader of an element of a list (the key path becomes "waypoints[3]"). */
    ConfigReader element(const std::string& listKey, int index) const;

private:
    ConfigReader(std::shared_ptr<cv::FileStorage> fs, cv::FileNode node, std::string file, std::string prefix);
    cv::FileNode required(const std::string& key) const;
    std::string keyPath(const std::string& key) const;
    double number(const cv::FileNode& n, const std::string& key) const;

    std::shared_ptr<cv::FileStorage> fs_;  // keeps the parsed file alive for node_
    cv::FileNode node_;
    std::string file_, prefix_;
};

}  // namespace apps
}  // namespace rv

#endif
