// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "robovision/apps/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace rv {
namespace apps {

namespace {

std::string describe(const cv::FileNode& n) {
    if (n.isInt()) return std::to_string((int)n);
    if (n.isReal()) {
        std::ostringstream s;
        s << (double)n;
        return s.str();
    }
    if (n.isString()) return "'" + (std::string)n + "'";
    if (n.isSeq()) return "a list";
    if (n.isMap()) return "a map";
    return "an empty value";
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return (char)std::tolower(c); });
    return s;
}

}  // namespace

ConfigReader::ConfigReader(std::shared_ptr<cv::FileStorage> fs, cv::FileNode node, std::string file, std::string prefix)
    : fs_(std::move(fs)), node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {}

ConfigReader ConfigReader::open(const std::string& file) {
    std::error_code ec;
    if (file.empty() || !std::filesystem::is_regular_file(file, ec))
        CV_Error(cv::Error::StsBadArg, "config file '" + file + "' not found");
    auto fs = std::make_shared<cv::FileStorage>();
    try {
        fs->open(file, cv::FileStorage::READ);
    } catch (const cv::Exception& e) {
        // cv::FileStorage's parser message names its own source line; keep only its first line.
        std::string m = e.err.substr(0, e.err.find('\n'));
        CV_Error(cv::Error::StsBadArg, "config file '" + file + "' cannot be parsed: " + m);
    }
    if (!fs->isOpened())
        CV_Error(cv::Error::StsBadArg, "config file '" + file + "' cannot be read (not YAML/XML/JSON?)");
    const cv::FileNode root = fs->root();
    if (!root.isMap()) CV_Error(cv::Error::StsBadArg, "config file '" + file + "' is not a map of keys");
    return ConfigReader(fs, root, file, "");
}

std::string ConfigReader::keyPath(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

std::string ConfigReader::where(const std::string& key) const { return file_ + ": key '" + keyPath(key) + "'"; }

void ConfigReader::fail(const std::string& key, const std::string& what) const {
    CV_Error(cv::Error::StsBadArg, where(key) + ": " + what);
}

bool ConfigReader::has(const std::string& key) const { return !node_[key].empty(); }

cv::FileNode ConfigReader::required(const std::string& key) const {
    const cv::FileNode n = node_[key];
    if (n.empty()) fail(key, "missing");
    return n;
}

ConfigReader ConfigReader::section(const std::string& key) const {
    const cv::FileNode n = required(key);
    if (!n.isMap()) fail(key, "expected a map of keys, got " + describe(n));
    return ConfigReader(fs_, n, file_, keyPath(key));
}

ConfigReader ConfigReader::element(const std::string& listKey, int index) const {
    const cv::FileNode list = required(listKey);
    if (!list.isSeq()) fail(listKey, "expected a list, got " + describe(list));
    const std::string name = keyPath(listKey) + "[" + std::to_string(index) + "]";
    if (index < 0 || index >= (int)list.size()) CV_Error(cv::Error::StsBadArg, file_ + ": key '" + name + "': missing");
    const cv::FileNode n = list[index];
    if (!n.isMap())
        CV_Error(cv::Error::StsBadArg, file_ + ": key '" + name + "': expected a map of keys, got " + describe(n));
    return ConfigReader(fs_, n, file_, name);
}

double ConfigReader::number(const cv::FileNode& n, const std::string& key) const {
    if (n.isInt()) return (double)(int)n;
    if (n.isReal()) {
        const double v = (double)n;
        if (!std::isfinite(v)) fail(key, "not a finite number");
        return v;
    }
    // cv::FileStorage keeps ".nan"/".inf" and quoted numbers as text: say what it is.
    fail(key, "expected a number, got " + describe(n));
}

double ConfigReader::real(const std::string& key, double lo, double hi) const {
    const double v = number(required(key), key);
    if (v < lo || v > hi) {
        std::ostringstream s;
        s << v << " is outside [" << lo << ", " << hi << "]";
        fail(key, s.str());
    }
    return v;
}

double ConfigReader::realOr(const std::string& key, double fallback, double lo, double hi) const {
    return node_[key].empty() ? fallback : real(key, lo, hi);
}

int ConfigReader::integer(const std::string& key, int lo, int hi) const {
    const cv::FileNode n = required(key);
    if (!n.isInt()) fail(key, "expected an integer, got " + describe(n));
    const int v = (int)n;
    if (v < lo || v > hi)
        fail(key, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

int ConfigReader::integerOr(const std::string& key, int fallback, int lo, int hi) const {
    return node_[key].empty() ? fallback : integer(key, lo, hi);
}

std::string ConfigReader::text(const std::string& key) const {
    const cv::FileNode n = required(key);
    if (!n.isString()) fail(key, "expected text, got " + describe(n));
    const std::string v = (std::string)n;
    if (v.empty()) fail(key, "empty text");
    return v;
}

std::string ConfigReader::textOr(const std::string& key, const std::string& fallback) const {
    return node_[key].empty() ? fallback : text(key);
}

bool ConfigReader::flagOr(const std::string& key, bool fallback) const {
    const cv::FileNode n = node_[key];
    if (n.empty()) return fallback;
    if (n.isInt() && ((int)n == 0 || (int)n == 1)) return (int)n == 1;
    if (n.isString()) {
        const std::string v = lower((std::string)n);
        if (v == "true" || v == "yes" || v == "on") return true;
        if (v == "false" || v == "no" || v == "off") return false;
    }
    fail(key, "expected true or false, got " + describe(n));
}

cv::Vec3d ConfigReader::vec3(const std::string& key, double lo, double hi) const {
    const cv::FileNode n = required(key);
    if (!n.isSeq() || n.size() != 3)
        fail(key, "expected a list of 3 numbers, got " +
                      (n.isSeq() ? "a list of " + std::to_string(n.size()) : describe(n)));
    cv::Vec3d v;
    for (int i = 0; i < 3; ++i) {
        const std::string element = key + "[" + std::to_string(i) + "]";
        v[i] = number(n[i], element);
        if (v[i] < lo || v[i] > hi) {
            std::ostringstream s;
            s << v[i] << " is outside [" << lo << ", " << hi << "]";
            fail(element, s.str());
        }
    }
    return v;
}

cv::Vec3d ConfigReader::vec3Or(const std::string& key, const cv::Vec3d& fallback, double lo, double hi) const {
    return node_[key].empty() ? fallback : vec3(key, lo, hi);
}

std::string ConfigReader::path(const std::string& key) const {
    const std::filesystem::path p = text(key);
    if (p.is_absolute()) return p.string();
    return (std::filesystem::path(file_).parent_path() / p).lexically_normal().string();
}

}  // namespace apps
}  // namespace rv
