// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The omni info/intrinsics.txt of the Multi-FoV data set: width height, a0..a4, cx cy.
#include "precomp.hpp"
#include <iomanip>

namespace cv {
namespace omnidata {

namespace {

const int kCoefficients = 5;

struct NumberLine {
    int line;
    std::vector<double> numbers;
};

std::vector<NumberLine> numberLines(const std::string& path, const char* caller) {
    std::vector<NumberLine> lines;
    detail::forEachDataLine(path, caller, [&](int lineNo, const std::string& text) {
        std::istringstream ss(text);
        NumberLine l{lineNo, {}};
        std::string token;
        while (ss >> token) l.numbers.push_back(detail::parseNumber(token, path, lineNo, (int)l.numbers.size() + 1));
        lines.push_back(l);
    });
    if (lines.empty()) CV_Error_(Error::StsParseError, ("%s: no numbers found", path.c_str()));
    return lines;
}

void expectCount(const NumberLine& l, size_t count, const std::string& path, const char* what) {
    if (l.numbers.size() != count)
        CV_Error_(Error::StsParseError, ("%s:%d: expected %d numbers (%s), got %d", path.c_str(), l.line, (int)count,
                                         what, (int)l.numbers.size()));
}

}  // namespace

bool isMultiFovIntrinsics(const std::string& path) {
    return numberLines(path, "isMultiFovIntrinsics").front().numbers.size() == 2;
}

PolynomialCamera readMultiFovIntrinsics(const std::string& path) {
    const std::vector<NumberLine> lines = numberLines(path, "readMultiFovIntrinsics");
    if (lines.size() != 3)
        CV_Error_(Error::StsParseError, ("%s: expected 3 lines of numbers (width height; a0..a4; cx cy), got %d",
                                         path.c_str(), (int)lines.size()));
    expectCount(lines[0], 2, path, "width height");
    expectCount(lines[1], kCoefficients, path, "a0 a1 a2 a3 a4");
    expectCount(lines[2], 2, path, "cx cy");
    const double w = lines[0].numbers[0], h = lines[0].numbers[1];
    if (!(w >= 1 && h >= 1 && w == std::floor(w) && h == std::floor(h)))
        CV_Error_(Error::StsParseError,
                  ("%s:%d: image size %g x %g is not a positive integer size", path.c_str(), lines[0].line, w, h));
    const std::vector<double>& pol = lines[1].numbers;
    if (pol[0] == 0) CV_Error_(Error::StsParseError, ("%s:%d: a0 must not be 0", path.c_str(), lines[1].line));
    const Point2d centre(lines[2].numbers[0], lines[2].numbers[1]);
    if (!(centre.x >= 0 && centre.x <= w - 1 && centre.y >= 0 && centre.y <= h - 1))
        CV_Error_(Error::StsParseError, ("%s:%d: centre (%g, %g) is outside the %g x %g image", path.c_str(),
                                         lines[2].line, centre.x, centre.y, w, h));
    PolynomialCamera camera(pol, std::vector<double>(), centre, Vec3d(1, 0, 0), Size((int)w, (int)h));
    camera.fitInversePolynomialAuto(0.04);
    return camera;
}

void writeMultiFovIntrinsics(const std::string& path, const PolynomialCamera& camera) {
    std::vector<double> pol = camera.polynomial();
    if (pol.size() > (size_t)kCoefficients)
        CV_Error_(Error::StsBadArg, ("writeMultiFovIntrinsics: the Multi-FoV layout holds 5 polynomial coefficients, "
                                     "the camera has %d",
                                     (int)pol.size()));
    if (camera.affine() != Vec3d(1, 0, 0))
        CV_Error_(Error::StsBadArg, ("writeMultiFovIntrinsics: the Multi-FoV layout has no affine part, the camera's "
                                     "is (%g, %g, %g)",
                                     camera.affine()[0], camera.affine()[1], camera.affine()[2]));
    pol.resize(kCoefficients, 0.0);
    omnieval::detail::rejectFolder(path, "writeMultiFovIntrinsics");
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeMultiFovIntrinsics: cannot write '%s'", path.c_str()));
    out << std::setprecision(17) << camera.imageSize().width << ' ' << camera.imageSize().height << "\n";
    for (int i = 0; i < kCoefficients; ++i) out << pol[i] << (i + 1 < kCoefficients ? ' ' : '\n');
    out << camera.center().x << ' ' << camera.center().y << "\n";
    if (!out) CV_Error_(Error::StsError, ("writeMultiFovIntrinsics: write to '%s' failed", path.c_str()));
}

}  // namespace omnidata
}  // namespace cv
