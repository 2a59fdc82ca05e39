// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// EuRoC / Kalibr sensor.yaml: sensor-to-body transform, rate and IMU noise densities.
#include "precomp.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"

#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace cv {
namespace omnidata {

namespace {

[[noreturn]] void parseError(const std::string& path, const std::string& key, const std::string& what) {
    CV_Error_(Error::StsParseError, ("%s: %s %s", path.c_str(), key.c_str(), what.c_str()));
}

/** One value of the sensor.yaml subset: a scalar, a flow sequence "[a, b, ...]" or a block of "key: value" lines
indented under its key (T_BS). */
struct YamlEntry {
    int line = 0;
    std::string scalar;
    bool isSeq = false;
    std::vector<std::string> seq;
    std::map<std::string, YamlEntry> block;
};
typedef std::map<std::string, YamlEntry> YamlMap;

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

/** The line without its comment ('#' at the start or after a blank). */
std::string withoutComment(const std::string& line) {
    for (size_t i = 0; i < line.size(); ++i)
        if (line[i] == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) return line.substr(0, i);
    return line;
}

/** The sensor.yaml subset (EuRoC, Kalibr, writeSensorYaml): "key: value" lines, '#' comments, '%' directives and
"---", flow sequences over several lines, and one level of indented "key: value" blocks with an optional tag
(T_BS: !!opencv-matrix). Read line by line without recursion; OpenCV 4.6's YAML parser hangs or terminates on
some malformed text (found by fuzz/fuzz_omnidata_sensor_yaml.cpp), so it is not used on these files. */
class SensorYamlReader {
public:
    SensorYamlReader(const std::string& path, const std::string& text) : path_(path) {
        for (unsigned char c : text)
            if ((c < 0x20 && c != '\n' && c != '\t' && c != '\r') || c == 0x7f)
                parseError(path_, "file", "is not YAML text (control character)");
        std::istringstream in(text);
        std::string raw;
        while (std::getline(in, raw)) lines_.push_back(withoutComment(raw));
    }

    YamlMap read() {
        YamlMap top;
        YamlMap* block = nullptr;  // the block key's entries while its indented lines follow
        for (size_t i = 0; i < lines_.size(); ++i) {
            const std::string& line = lines_[i];
            const std::string body = trim(line);
            if (body.empty() || body[0] == '%' || body == "---") continue;
            const bool indented = line[0] == ' ' || line[0] == '\t';
            if (indented && !block) fail(i, "unexpected indentation");
            if (!indented) block = nullptr;
            const size_t colon = body.find(':');
            if (colon == std::string::npos || colon == 0) fail(i, "expected 'key: value'");
            const std::string key = trim(body.substr(0, colon));
            std::string value = trim(body.substr(colon + 1));
            YamlMap& target = block ? *block : top;
            if (target.count(key)) fail(i, "duplicate key '" + key + "'");
            YamlEntry& e = target[key];
            e.line = (int)i + 1;
            if (value.rfind("!!", 0) == 0)
                value = trim(value.substr(
                    value.find_first_of(" \t") == std::string::npos ? value.size() : value.find_first_of(" \t")));
            if (value.empty()) {
                if (block) fail(i, "blocks nest one level only");
                block = &e.block;
            } else if (value[0] == '[') {
                e.isSeq = true;
                e.seq = flowSequence(i, value);
            } else {
                e.scalar = unquoted(i, value);
            }
        }
        return top;
    }

private:
    [[noreturn]] void fail(size_t i, const std::string& what) const {
        parseError(path_, "file", format("is not valid YAML: line %d: %s", (int)i + 1, what.c_str()));
    }

    std::string unquoted(size_t i, const std::string& v) const {
        if (v[0] != '"' && v[0] != '\'') return v;
        if (v.size() < 2 || v.back() != v[0]) fail(i, "unclosed quote");
        return v.substr(1, v.size() - 2);
    }

    /** "[a, b, ...]" starting in @p value on line @p i and going on over the following lines until ']'. */
    std::vector<std::string> flowSequence(size_t& i, std::string value) const {
        const size_t first = i;
        std::string text = value.substr(1);
        while (text.find(']') == std::string::npos) {
            if (++i >= lines_.size()) fail(first, "unclosed '['");
            text += " " + lines_[i];
        }
        const size_t close = text.find(']');
        if (text.find('[') != std::string::npos) fail(first, "nested sequences are not supported");
        if (!trim(text.substr(close + 1)).empty()) fail(i, "text after ']'");
        std::vector<std::string> items;
        std::istringstream ss(text.substr(0, close));
        std::string item;
        while (std::getline(ss, item, ',')) items.push_back(trim(item));
        if (items.size() == 1 && items[0].empty()) items.clear();  // "[]"
        for (const std::string& it : items)
            if (it.empty()) fail(first, "empty entry in a sequence");
        return items;
    }

    std::string path_;
    std::vector<std::string> lines_;
};

bool parseDouble(const std::string& text, double& v) {
    if (text.empty()) return false;
    char* end = nullptr;
    v = std::strtod(text.c_str(), &end);
    return *end == '\0';
}

/** The number at @p key of @p m; errors name it @p name (the key with its block, e.g. T_BS.rows). */
double readNumber(const YamlMap& m, const std::string& path, const std::string& key, const std::string& name = "") {
    const std::string& label = name.empty() ? key : name;
    const auto it = m.find(key);
    if (it == m.end()) parseError(path, label, "is missing");
    double v = 0;
    if (it->second.isSeq || !it->second.block.empty() || !parseDouble(it->second.scalar, v))
        parseError(path, label, "is not a number");
    return v;
}

double readDensity(const YamlMap& m, const std::string& path, const std::string& key) {
    const double v = readNumber(m, path, key);
    if (!(std::isfinite(v) && v >= 0)) parseError(path, key, format("must be finite and >= 0, got %g", v));
    return v;
}

void readTransform(const YamlMap& top, const std::string& path, Matx33d& R, Vec3d& t) {
    const auto T = top.find("T_BS");
    if (T == top.end()) parseError(path, "T_BS", "is missing");
    const YamlMap& block = T->second.block;
    if (!block.count("rows") || !block.count("cols") || readNumber(block, path, "rows", "T_BS.rows") != 4 ||
        readNumber(block, path, "cols", "T_BS.cols") != 4)
        parseError(path, "T_BS", "must have rows: 4 and cols: 4");
    const auto data = block.find("data");
    if (data == block.end() || !data->second.isSeq || data->second.seq.size() != 16)
        parseError(path, "T_BS.data", "must hold 16 numbers");
    double m[16];
    for (int i = 0; i < 16; ++i) {
        if (!parseDouble(data->second.seq[i], m[i]))
            parseError(path, "T_BS.data", format("entry %d is not a number", i));
        if (!std::isfinite(m[i])) parseError(path, "T_BS.data", format("entry %d is not finite", i));
    }
    if (std::abs(m[12]) > 1e-9 || std::abs(m[13]) > 1e-9 || std::abs(m[14]) > 1e-9 || std::abs(m[15] - 1) > 1e-9)
        parseError(path, "T_BS", "bottom row must be 0 0 0 1");
    R = Matx33d(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
    t = Vec3d(m[3], m[7], m[11]);
    const double orthoError = norm(R.t() * R - Matx33d::eye(), NORM_INF);
    if (!(orthoError < 1e-6) || determinant(R) < 0)
        parseError(path, "T_BS",
                   format("rotation part is not a rotation (|R^T R - I| = %g, det = %g)", orthoError, determinant(R)));
}

/** resolution: [width, height], positive integers (at most 10^6, so they fit an int). */
Size readResolution(const YamlEntry& e, const std::string& path) {
    double w = 0, h = 0;
    if (!e.isSeq || e.seq.size() != 2 || !parseDouble(e.seq[0], w) || !parseDouble(e.seq[1], h) || !(w >= 1) ||
        !(h >= 1) || w > 1e6 || h > 1e6 || w != std::floor(w) || h != std::floor(h))
        parseError(path, "resolution", "must be [width, height] with positive integer entries up to 1000000");
    return Size((int)w, (int)h);
}

}  // namespace

SensorYaml readSensorYaml(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) CV_Error_(Error::StsBadArg, ("readSensorYaml: cannot open '%s'", path.c_str()));
    std::stringstream text;
    text << in.rdbuf();
    const YamlMap top = SensorYamlReader(path, text.str()).read();
    SensorYaml s;
    const auto type = top.find("sensor_type");
    if (type == top.end() || type->second.isSeq || !type->second.block.empty() || type->second.scalar.empty())
        parseError(path, "sensor_type", "is missing (imu or camera)");
    s.sensorType = type->second.scalar;
    readTransform(top, path, s.R_BS, s.t_BS);
    s.rateHz = readNumber(top, path, "rate_hz");
    if (!(s.rateHz > 0 && std::isfinite(s.rateHz)))
        parseError(path, "rate_hz", format("must be > 0, got %g", s.rateHz));
    if (s.sensorType == "imu") {
        s.noise.gyroNoise = readDensity(top, path, "gyroscope_noise_density");
        s.noise.gyroBiasWalk = readDensity(top, path, "gyroscope_random_walk");
        s.noise.accNoise = readDensity(top, path, "accelerometer_noise_density");
        s.noise.accBiasWalk = readDensity(top, path, "accelerometer_random_walk");
    }
    const auto res = top.find("resolution");
    if (res != top.end()) s.resolution = readResolution(res->second, path);
    return s;
}

void writeSensorYaml(const std::string& path, const SensorYaml& s) {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeSensorYaml: cannot write '%s'", path.c_str()));
    out << std::setprecision(12) << "# EuRoC / Kalibr sensor description (written by cv::omnidata::writeSensorYaml)\n"
        << "sensor_type: " << s.sensorType << "\n"
        << "# sensor-to-body transform\nT_BS:\n  cols: 4\n  rows: 4\n  data: [";
    for (int r = 0; r < 3; ++r)
        out << s.R_BS(r, 0) << ", " << s.R_BS(r, 1) << ", " << s.R_BS(r, 2) << ", " << s.t_BS[r] << ",\n         ";
    out << "0.0, 0.0, 0.0, 1.0]\nrate_hz: " << s.rateHz << "\n";
    if (s.resolution.area() > 0) out << "resolution: [" << s.resolution.width << ", " << s.resolution.height << "]\n";
    if (s.sensorType == "imu")
        out << "gyroscope_noise_density: " << s.noise.gyroNoise << "     # rad / s / sqrt(Hz)\n"
            << "gyroscope_random_walk: " << s.noise.gyroBiasWalk << "       # rad / s^2 / sqrt(Hz)\n"
            << "accelerometer_noise_density: " << s.noise.accNoise << "  # m / s^2 / sqrt(Hz)\n"
            << "accelerometer_random_walk: " << s.noise.accBiasWalk << "    # m / s^3 / sqrt(Hz)\n";
    if (!out) CV_Error_(Error::StsError, ("writeSensorYaml: write to '%s' failed", path.c_str()));
}

}  // namespace omnidata
}  // namespace cv
