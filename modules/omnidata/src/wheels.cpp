// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The wheels0/data.csv layout: wheel rim speeds of a differential-drive robot (EuRoC-like CSV).
#include "precomp.hpp"
#include "csv_numbers.hpp"
#include <iomanip>

namespace cv {
namespace omnidata {

void writeWheelCsv(const std::string& path, const std::vector<WheelSample>& samples) {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeWheelCsv: cannot write '%s'", path.c_str()));
    out << "#timestamp [ns],v_left [m s^-1],v_right [m s^-1]\n" << std::setprecision(10);
    for (const WheelSample& s : samples)
        out << (long long)std::llround(s.t * 1e9) << ',' << s.left << ',' << s.right << "\n";
    if (!out) CV_Error_(Error::StsError, ("writeWheelCsv: write to '%s' failed", path.c_str()));
}

std::vector<WheelSample> readWheelCsv(const std::string& path) {
    std::vector<WheelSample> out;
    detail::forEachDataLine(path, "readWheelCsv", [&](int lineNo, const std::string& line) {
        const std::vector<double> v = internal::parseCsvNumbers(line, path, lineNo);
        if (v.size() != 3)
            CV_Error_(Error::StsParseError, ("%s:%d: expected 3 columns (timestamp, v_left, v_right), got %d",
                                             path.c_str(), lineNo, (int)v.size()));
        WheelSample s;
        s.t = v[0] * 1e-9;
        s.left = v[1];
        s.right = v[2];
        if (!out.empty() && !(s.t > out.back().t))
            CV_Error_(Error::StsParseError, ("%s:%d: timestamp %.0f ns does not increase", path.c_str(), lineNo, v[0]));
        out.push_back(s);
    });
    if (out.empty()) CV_Error_(Error::StsParseError, ("%s: no wheel samples found", path.c_str()));
    return out;
}

}  // namespace omnidata
}  // namespace cv
