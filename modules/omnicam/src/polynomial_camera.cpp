// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Scaramuzza's polynomial model, thesis Eq. 2.11, and the OCamCalib calib_results.txt format.
#include "precomp.hpp"

namespace cv {
namespace omnicam {

PolynomialCamera::PolynomialCamera(const std::vector<double>& pol, const std::vector<double>& invpol, Point2d center,
                                   Vec3d affine, Size size, Vec2d validRadius)
    : pol_(pol), invpol_(invpol), center_(center), affine_(affine), size_(size), validRadius_(validRadius) {
    if (pol.size() < 2 || pol[0] == 0)
        CV_Error_(Error::StsBadArg, ("PolynomialCamera: pol needs >= 2 coefficients and a0 != 0, got %d "
                                     "coefficients, a0=%g",
                                     (int)pol.size(), pol.empty() ? 0.0 : pol[0]));
    if (size.width <= 0 || size.height <= 0)
        CV_Error_(Error::StsBadArg, ("PolynomialCamera: size must be positive, got %dx%d", size.width, size.height));
    const double det = affine[0] - affine[1] * affine[2];
    if (std::abs(det) < 1e-12)
        CV_Error_(Error::StsBadArg, ("PolynomialCamera: affine (c, d, e)=(%g, %g, %g) is singular (c - d e = 0)",
                                     affine[0], affine[1], affine[2]));
    if (validRadius_[1] <= 0)
        validRadius_[1] =
            std::min(std::min(center.x, center.y), std::min(size.width - 1 - center.x, size.height - 1 - center.y));
    if (!(validRadius_[0] >= 0 && validRadius_[0] < validRadius_[1]))
        CV_Error_(Error::StsBadArg, ("PolynomialCamera: validRadius [%g, %g] must satisfy 0 <= min < max",
                                     validRadius_[0], validRadius_[1]));
}

// OCamCalib's affine part maps the un-skewed (row, column) offsets to the image: [v; u] = A [v'; u'].
void PolynomialCamera::toCentred(const Point2d& pixel, double& up, double& vp) const {
    const double c = affine_[0], d = affine_[1], e = affine_[2];
    const double dv = pixel.y - center_.y, du = pixel.x - center_.x;
    const double inv = 1.0 / (c - d * e);
    vp = inv * (dv - d * du);
    up = inv * (-e * dv + c * du);
}

bool PolynomialCamera::isValidPixel(const Point2d& pixel) const {
    if (!(pixel.x >= -0.5 && pixel.y >= -0.5 && pixel.x <= size_.width - 0.5 && pixel.y <= size_.height - 0.5))
        return false;
    double up, vp;
    toCentred(pixel, up, vp);
    const double rho = std::hypot(up, vp);
    return rho >= validRadius_[0] && rho <= validRadius_[1];
}

bool PolynomialCamera::unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* J) const {
    double up, vp;
    toCentred(pixel, up, vp);
    const double rho = std::hypot(up, vp);
    double slope = 0;
    const Vec3d ray(up, vp, detail::polyval(pol_, rho, &slope));
    bearing = ray / norm(ray);
    if (J) {
        const double c = affine_[0], d = affine_[1], e = affine_[2], inv = 1.0 / (c - d * e);
        // d(u', v') / d(u, v) from toCentred().
        const Matx22d dCentred(inv * c, -inv * e, -inv * d, inv);
        const double gu = rho > 1e-12 ? slope * up / rho : 0, gv = rho > 1e-12 ? slope * vp / rho : 0;
        const Matx32d dRay(1, 0, 0, 1, gu, gv);
        *J = detail::normalizationJacobian(ray) * dRay * dCentred;
    }
    return rho <= validRadius_[1] && rho >= validRadius_[0];
}

bool PolynomialCamera::project(const Vec3d& p, Point2d& pixel, Matx23d* J) const {
    CV_Assert(!invpol_.empty() && "PolynomialCamera::project needs an inverse polynomial (fitInversePolynomial)");
    const double r2 = p[0] * p[0] + p[1] * p[1], r = std::sqrt(r2);
    const double c = affine_[0], d = affine_[1], e = affine_[2];
    if (r < 1e-12 * std::abs(p[2]) || r == 0) {
        pixel = center_;
        if (J) *J = Matx23d::zeros();
        return p[2] != 0 && validRadius_[0] == 0;
    }
    const double theta = std::atan2(p[2], r);
    double drho = 0;
    const double rho = detail::polyval(invpol_, theta, &drho);
    const double nx = p[0] / r, ny = p[1] / r;
    const double up = rho * nx, vp = rho * ny;
    pixel = Point2d(up + e * vp + center_.x, d * up + c * vp + center_.y);
    if (J) {
        // J = A (n drho dTheta + rho dN) with A = [1 e; d c], n = (nx, ny), dTheta = d(theta)/dp and dN = d(n)/dp,
        // written out (the solvers call this ~10^4 times a frame): the same products and sums in the same order
        // as the Matx expression it replaced, so the values are bit-identical.
        const double s = r2 + p[2] * p[2], rs = r * s, r3 = r2 * r;
        const double t0 = drho * (-p[2] * p[0] / rs), t1 = drho * (-p[2] * p[1] / rs), t2 = drho * (r / s);
        const double nxy = -p[0] * p[1] / r3;
        const double c00 = nx * t0 + rho * (p[1] * p[1] / r3), c01 = nx * t1 + rho * nxy, c02 = nx * t2 + rho * 0.0;
        const double c10 = ny * t0 + rho * nxy, c11 = ny * t1 + rho * (p[0] * p[0] / r3), c12 = ny * t2 + rho * 0.0;
        *J = Matx23d(1 * c00 + e * c10, 1 * c01 + e * c11, 1 * c02 + e * c12, d * c00 + c * c10, d * c01 + c * c11,
                     d * c02 + c * c12);
    }
    return rho >= validRadius_[0] && rho <= validRadius_[1];
}

Ptr<CameraModel> PolynomialCamera::clone() const { return makePtr<PolynomialCamera>(*this); }

double PolynomialCamera::fitInversePolynomial(int degree) {
    if (degree < 1 || degree > 20)
        CV_Error_(Error::StsBadArg, ("fitInversePolynomial: degree must be in [1, 20], got %d", degree));
    // Radii sampled every 0.25 px over the valid annulus; elevation of each radius from Eq. 2.11.
    const int n = std::max(4 * degree, (int)std::ceil(4 * (validRadius_[1] - validRadius_[0])) + 1);
    std::vector<double> rho(n), theta(n);
    for (int i = 0; i < n; ++i) {
        rho[i] = validRadius_[0] + (validRadius_[1] - validRadius_[0]) * i / (n - 1);
        theta[i] = std::atan2(detail::polyval(pol_, rho[i]), rho[i]);
    }
    Mat A(n, degree + 1, CV_64F), bvec(n, 1, CV_64F, rho.data()), x;
    for (int i = 0; i < n; ++i) {
        double t = 1;
        for (int j = 0; j <= degree; ++j, t *= theta[i]) A.at<double>(i, j) = t;
    }
    solve(A, bvec, x, DECOMP_SVD);
    invpol_.assign(x.begin<double>(), x.end<double>());
    double worst = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(detail::polyval(invpol_, theta[i]) - rho[i]));
    return worst;
}

double PolynomialCamera::fitInversePolynomialAuto(double maxErrorPx) {
    if (!(maxErrorPx > 0))
        CV_Error_(Error::StsBadArg, ("fitInversePolynomialAuto: maxErrorPx must be > 0, got %g", maxErrorPx));
    double err = 0;
    for (int degree = 1; degree <= 20; ++degree)
        if ((err = fitInversePolynomial(degree)) < maxErrorPx) break;
    return err;
}

PolynomialCamera PolynomialCamera::fitToModel(const CameraModel& model, Point2d center, Vec2d validRadius, int degree) {
    if (degree < 2 || degree > 12)
        CV_Error_(Error::StsBadArg, ("fitToModel: degree must be in [2, 12], got %d", degree));
    if (!(validRadius[0] >= 0 && validRadius[0] < validRadius[1]))
        CV_Error_(Error::StsBadArg,
                  ("fitToModel: validRadius [%g, %g] must satisfy 0 <= min < max", validRadius[0], validRadius[1]));
    std::vector<double> rows;
    std::vector<double> rhs;
    const int radii = 200, azimuths = 16;
    for (int a = 0; a < azimuths; ++a) {
        const double phi = 2 * CV_PI * a / azimuths;
        for (int i = 0; i < radii; ++i) {
            const double rho = validRadius[0] + (validRadius[1] - validRadius[0]) * (i + 0.5) / radii;
            Vec3d b;
            if (!model.unproject(center + Point2d(rho * std::cos(phi), rho * std::sin(phi)), b))
                CV_Error_(Error::StsBadArg, ("fitToModel: pixel at radius %g, azimuth %g has no ray", rho, phi));
            rhs.push_back(rho * b[2] / std::hypot(b[0], b[1]));
            rows.push_back(1.0);  // a0
            for (int j = 2; j <= degree; ++j) rows.push_back(std::pow(rho, j));
        }
    }
    // Columns scaled by powers of the largest radius so the normal equations stay well conditioned.
    const int cols = degree;
    Mat A((int)rhs.size(), cols, CV_64F, rows.data()), b((int)rhs.size(), 1, CV_64F, rhs.data()), x;
    Mat As = A.clone();
    for (int j = 1; j < cols; ++j) As.col(j) /= std::pow(validRadius[1], j + 1);
    solve(As, b, x, DECOMP_SVD);
    std::vector<double> pol(degree + 1, 0.0);
    pol[0] = x.at<double>(0);
    for (int j = 1; j < cols; ++j) pol[j + 1] = x.at<double>(j) / std::pow(validRadius[1], j + 1);
    PolynomialCamera cam(pol, {}, center, Vec3d(1, 0, 0), model.imageSize(), validRadius);
    cam.fitInversePolynomialAuto(0.04);
    return cam;
}

namespace {

/** Numbers of the next data line (comments '#' and blank lines skipped); throws naming file and line. */
std::vector<double> readDataLine(std::ifstream& in, const std::string& path, int& lineNo, const char* what) {
    std::string line;
    while (std::getline(in, line)) {
        ++lineNo;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream ss(line);
        std::vector<double> values;
        std::string token;
        while (ss >> token) {
            char* end = nullptr;
            const double v = std::strtod(token.c_str(), &end);
            if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
                CV_Error_(Error::StsParseError,
                          ("%s:%d: %s: '%s' is not a number", path.c_str(), lineNo, what, token.c_str()));
            values.push_back(v);
        }
        return values;
    }
    CV_Error_(Error::StsParseError, ("%s: missing %s after line %d", path.c_str(), what, lineNo));
}

std::vector<double> readCountedCoefficients(std::ifstream& in, const std::string& path, int& lineNo, const char* what) {
    std::vector<double> v = readDataLine(in, path, lineNo, what);
    // compared as doubles: casting a huge count to size_t first is undefined (found by fuzz_omnicam_ocamcalib)
    if (v.empty() || v[0] != std::floor(v[0]) || v[0] < 1 || v[0] != (double)(v.size() - 1))
        CV_Error_(Error::StsParseError,
                  ("%s:%d: %s: first entry must be the count of the %d coefficients that "
                   "follow, got %s",
                   path.c_str(), lineNo, what, (int)v.size() - 1, v.empty() ? "nothing" : format("%g", v[0]).c_str()));
    return std::vector<double>(v.begin() + 1, v.end());
}

std::vector<double> readFixed(std::ifstream& in, const std::string& path, int& lineNo, const char* what, size_t n) {
    std::vector<double> v = readDataLine(in, path, lineNo, what);
    if (v.size() != n)
        CV_Error_(Error::StsParseError,
                  ("%s:%d: %s: expected %d numbers, got %d", path.c_str(), lineNo, what, (int)n, (int)v.size()));
    return v;
}

}  // namespace

Ptr<PolynomialCamera> PolynomialCamera::loadOCamCalib(const std::string& path) {
    return makePtr<PolynomialCamera>(readOCamCalib(path));
}

PolynomialCamera PolynomialCamera::readOCamCalib(const std::string& path) {
    if (cv::utils::fs::isDirectory(path))  // an ifstream would open a folder and read nothing
        CV_Error_(Error::StsBadArg, ("readOCamCalib: '%s' is a folder, not a file", path.c_str()));
    std::ifstream in(path);
    if (!in) CV_Error_(Error::StsBadArg, ("readOCamCalib: cannot open '%s'", path.c_str()));
    int lineNo = 0;
    const std::vector<double> pol = readCountedCoefficients(in, path, lineNo, "polynomial (ss)");
    const std::vector<double> invpol = readCountedCoefficients(in, path, lineNo, "inverse polynomial (invpol)");
    const std::vector<double> center = readFixed(in, path, lineNo, "centre (row column)", 2);
    const std::vector<double> affine = readFixed(in, path, lineNo, "affine (c d e)", 3);
    const std::vector<double> size = readFixed(in, path, lineNo, "image size (height width)", 2);
    // bounded before the int cast (a fuzzed 4e15 was undefined behaviour); no camera has a side of a million pixels
    const double maxSide = 1 << 20;
    if (!(size[0] >= 1 && size[1] >= 1 && size[0] <= maxSide && size[1] <= maxSide) || size[0] != std::floor(size[0]) ||
        size[1] != std::floor(size[1]))
        CV_Error_(Error::StsParseError,
                  ("%s:%d: image size (height width): expected positive integers up to %g, got %g %g", path.c_str(),
                   lineNo, maxSide, size[0], size[1]));
    try {
        return PolynomialCamera(pol, invpol, Point2d(center[1], center[0]), Vec3d(affine[0], affine[1], affine[2]),
                                Size((int)size[1], (int)size[0]));
    } catch (const cv::Exception& e) {
        CV_Error_(Error::StsParseError, ("%s: invalid model: %s", path.c_str(), e.err.c_str()));
    }
}

void PolynomialCamera::writeOCamCalib(const std::string& path) const {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeOCamCalib: cannot write '%s'", path.c_str()));
    out.precision(17);
    out << "#polynomial coefficients for the DIRECT mapping function (ocam_model.ss in MATLAB). These are used by "
           "cam2world\n\n"
        << pol_.size();
    for (double a : pol_) out << ' ' << a;
    out << "\n\n#polynomial coefficients for the inverse mapping function (ocam_model.invpol in MATLAB). These are "
           "used by world2cam\n\n"
        << invpol_.size();
    for (double b : invpol_) out << ' ' << b;
    out << "\n\n#center: \"row\" and \"column\", starting from 0 (C convention)\n\n"
        << center_.y << ' ' << center_.x << "\n\n#affine parameters \"c\", \"d\", \"e\"\n\n"
        << affine_[0] << ' ' << affine_[1] << ' ' << affine_[2] << "\n\n#image size: \"height\" and \"width\"\n\n"
        << size_.height << ' ' << size_.width << "\n";
    if (!out) CV_Error_(Error::StsError, ("writeOCamCalib: write to '%s' failed", path.c_str()));
}

}  // namespace omnicam
}  // namespace cv
