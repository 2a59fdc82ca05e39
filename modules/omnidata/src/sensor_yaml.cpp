// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// EuRoC / Kalibr sensor.yaml: sensor-to-body transform, rate and IMU noise densities.
#include "precomp.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace cv {
namespace omnidata {

namespace {

[[noreturn]] void parseError(const std::string& path, const std::string& key, const std::string& what) {
    CV_Error_(Error::StsParseError, ("%s: %s %s", path.c_str(), key.c_str(), what.c_str()));
}

double readNumber(const FileStorage& fs, const std::string& path, const std::string& key) {
    const FileNode n = fs[key];
    if (n.empty()) parseError(path, key, "is missing");
    if (!n.isReal() && !n.isInt()) parseError(path, key, "is not a number");
    return (double)n;
}

double readDensity(const FileStorage& fs, const std::string& path, const std::string& key) {
    const double v = readNumber(fs, path, key);
    if (!(std::isfinite(v) && v >= 0)) parseError(path, key, format("must be finite and >= 0, got %g", v));
    return v;
}

void readTransform(const FileStorage& fs, const std::string& path, Matx33d& R, Vec3d& t) {
    const FileNode T = fs["T_BS"];
    if (T.empty()) parseError(path, "T_BS", "is missing");
    if ((int)T["rows"] != 4 || (int)T["cols"] != 4) parseError(path, "T_BS", "must have rows: 4 and cols: 4");
    const FileNode data = T["data"];
    if (!data.isSeq() || data.size() != 16) parseError(path, "T_BS.data", "must hold 16 numbers");
    double m[16];
    for (int i = 0; i < 16; ++i) {
        const FileNode e = data[i];
        if (!e.isReal() && !e.isInt()) parseError(path, "T_BS.data", format("entry %d is not a number", i));
        m[i] = (double)e;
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

}  // namespace

SensorYaml readSensorYaml(const std::string& path) {
    std::ifstream in(path);
    if (!in) CV_Error_(Error::StsBadArg, ("readSensorYaml: cannot open '%s'", path.c_str()));
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    // EuRoC's files have no "%YAML" line, which OpenCV's parser needs.
    if (yaml.compare(0, 5, "%YAML") != 0) yaml = "%YAML:1.0\n" + yaml;
    FileStorage fs;
    try {
        fs.open(yaml, FileStorage::READ | FileStorage::MEMORY | FileStorage::FORMAT_YAML);
    } catch (const cv::Exception& e) {
        parseError(path, "file", std::string("is not valid YAML: ") + e.err);
    }
    if (!fs.isOpened()) parseError(path, "file", "is not valid YAML");
    SensorYaml s;
    const FileNode type = fs["sensor_type"];
    if (type.empty() || !type.isString()) parseError(path, "sensor_type", "is missing (imu or camera)");
    s.sensorType = (std::string)type;
    readTransform(fs, path, s.R_BS, s.t_BS);
    s.rateHz = readNumber(fs, path, "rate_hz");
    if (!(s.rateHz > 0 && std::isfinite(s.rateHz)))
        parseError(path, "rate_hz", format("must be > 0, got %g", s.rateHz));
    if (s.sensorType == "imu") {
        s.noise.gyroNoise = readDensity(fs, path, "gyroscope_noise_density");
        s.noise.gyroBiasWalk = readDensity(fs, path, "gyroscope_random_walk");
        s.noise.accNoise = readDensity(fs, path, "accelerometer_noise_density");
        s.noise.accBiasWalk = readDensity(fs, path, "accelerometer_random_walk");
    }
    const FileNode res = fs["resolution"];
    if (!res.empty()) {
        if (!res.isSeq() || res.size() != 2 || (int)res[0] <= 0 || (int)res[1] <= 0)
            parseError(path, "resolution", "must be [width, height] with positive entries");
        s.resolution = Size((int)res[0], (int)res[1]);
    }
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
