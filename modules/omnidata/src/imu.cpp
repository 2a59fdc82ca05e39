// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The IMU noise presets and the EuRoC imu0/data.csv layout.
#include "precomp.hpp"
#include "csv_numbers.hpp"
#include <iomanip>

namespace cv {
namespace omnidata {

ImuNoise ImuNoise::preset(const std::string& name) {
    ImuNoise n;
    if (name == "ideal") return n;
    if (name == "good") {
        n.gyroNoise = 1.6968e-4;
        n.gyroBiasWalk = 1.9393e-5;
        n.accNoise = 2.0e-3;
        n.accBiasWalk = 3.0e-3;
        return n;
    }
    if (name == "cheap") {
        n.gyroNoise = 8.7e-4;
        n.gyroBiasWalk = 1e-4;
        n.accNoise = 3.9e-2;
        n.accBiasWalk = 1e-3;
        n.gyroBias0 = Vec3d(0.01, -0.01, 0.01);
        n.accBias0 = Vec3d(0.1, -0.1, 0.1);
        return n;
    }
    CV_Error_(Error::StsBadArg, ("IMU preset must be ideal, good or cheap, got '%s'", name.c_str()));
}

void writeImuCsv(const std::string& path, const std::vector<ImuSample>& samples) {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeImuCsv: cannot write '%s'", path.c_str()));
    out << "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
           "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n"
        << std::setprecision(12);
    for (const ImuSample& s : samples)
        out << (long long)std::llround(s.t * 1e9) << ',' << s.gyro[0] << ',' << s.gyro[1] << ',' << s.gyro[2] << ','
            << s.acc[0] << ',' << s.acc[1] << ',' << s.acc[2] << "\n";
    if (!out) CV_Error_(Error::StsError, ("writeImuCsv: write to '%s' failed", path.c_str()));
}

std::vector<ImuSample> readImuCsv(const std::string& path) {
    std::vector<ImuSample> out;
    detail::forEachDataLine(path, "readImuCsv", [&](int lineNo, const std::string& line) {
        const std::vector<double> v = internal::parseCsvNumbers(line, path, lineNo);
        if (v.size() != 7)
            CV_Error_(Error::StsParseError, ("%s:%d: expected 7 columns (timestamp, gyro xyz, acc xyz), got %d",
                                             path.c_str(), lineNo, (int)v.size()));
        ImuSample s;
        s.t = v[0] * 1e-9;
        s.gyro = Vec3d(v[1], v[2], v[3]);
        s.acc = Vec3d(v[4], v[5], v[6]);
        if (!out.empty() && !(s.t > out.back().t))
            CV_Error_(Error::StsParseError, ("%s:%d: timestamp %.0f ns does not increase", path.c_str(), lineNo, v[0]));
        out.push_back(s);
    });
    if (out.empty()) CV_Error_(Error::StsParseError, ("%s: no IMU samples found", path.c_str()));
    return out;
}

}  // namespace omnidata
}  // namespace cv
