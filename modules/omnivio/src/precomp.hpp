// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVO_PRECOMP_HPP
#define OPENCV_OMNIVO_PRECOMP_HPP

#include "opencv2/omnivo.hpp"
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utils/filesystem.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace omnivo {
namespace detail {

/** Throws StsBadArg naming the caller and path if path is a folder (an ifstream would open it and read nothing). */
inline void rejectFolder(const std::string& path, const char* caller) {
    if (cv::utils::fs::isDirectory(path))
        CV_Error_(Error::StsBadArg, ("%s: '%s' is a folder, not a file", caller, path.c_str()));
}

/** Calls fn(lineNumber, line) for every line of a text file that is not blank and not a '#' comment.
    Errors name the caller and the path. */
template <typename Fn>
void forEachDataLine(const std::string& path, const char* caller, Fn&& fn) {
    rejectFolder(path, caller);
    std::ifstream in(path);
    if (!in) CV_Error_(Error::StsBadArg, ("%s: cannot open '%s'", caller, path.c_str()));
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        fn(lineNo, line);
    }
}

/** The finite number a whole token spells (trailing blanks allowed); otherwise a parse error naming the
    file, line, column and token. */
inline double parseNumber(const std::string& token, const std::string& path, int lineNo, int column) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    while (end && (*end == ' ' || *end == '\r')) ++end;
    if (end == token.c_str() || *end != '\0' || !std::isfinite(x))
        CV_Error_(Error::StsParseError, ("%s:%d: column %d '%s' is not a finite number", path.c_str(), lineNo, column,
                                         token.c_str()));
    return x;
}

/** Jacobian of v / |v| with respect to v. */
inline Matx33d normalizationJacobian(const Vec3d& v) {
    const double n = norm(v);
    const Vec3d b = v / n;
    return (Matx33d::eye() - b * b.t()) * (1.0 / n);
}

/** Horner evaluation of c0 + c1 x + ... and its derivative. */
inline double polyval(const std::vector<double>& c, double x, double* derivative = nullptr) {
    double value = 0, slope = 0;
    for (size_t i = c.size(); i-- > 0;) {
        slope = slope * x + value;
        value = value * x + c[i];
    }
    if (derivative) *derivative = slope;
    return value;
}

/** True if every component of v is finite. */
inline bool isFinite(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/** Rotation vector of R (log map). cv::Rodrigues returns zero below 1e-5 rad, too coarse for rates. */
inline Vec3d logSO3(const Matx33d& R) {
    const Vec3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
    const double s = norm(v), c = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1);
    const double theta = std::atan2(s, c);
    if (s < 1e-12) return v;  // theta ~ s; (theta near pi does not occur for the small steps used here)
    return v * (theta / s);
}

}  // namespace detail
}  // namespace omnivo
}  // namespace cv

#endif
