// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The exact hyperbolic catadioptric camera, thesis 2.2.1 and Eq. 2.12-2.13 (T_H and T_H^-1).
#include "precomp.hpp"

namespace cv {
namespace omnicam {

HyperbolicMirrorParams HyperbolicMirrorParams::standard() {
    // a = b = 2 cm and f = 622 px put the horizon on radius 219.9 px of the 480 x 480 image, so 5 px on the
    // horizon circle span 1.30 degrees (thesis 2.2.3, "Maximum angular resolution"); the rim at 2.22 cm
    // sees about 4 degrees above the horizon; the camera body covers the central 30 px.
    HyperbolicMirrorParams p;
    p.a = 0.02;
    p.b = 0.02;
    p.focal = 622.0;
    p.center = Point2d(239.5, 239.5);
    p.size = Size(480, 480);
    p.rimRadius = 0.0222;
    p.selfRadius = 30.0;
    return p;
}

HyperbolicMirrorParams HyperbolicMirrorParams::standardForSize(int size) {
    if (size <= 0) CV_Error_(Error::StsBadArg, ("HyperbolicMirrorParams::standardForSize: size=%d must be > 0", size));
    HyperbolicMirrorParams p = standard();
    const double k = size / 480.0;
    p.focal *= k;
    p.selfRadius *= k;
    p.center = Point2d((size - 1) / 2.0, (size - 1) / 2.0);
    p.size = Size(size, size);
    return p;
}

HyperbolicCamera::HyperbolicCamera(const HyperbolicMirrorParams& p) : params_(p) {
    if (!(p.a > 0) || !(p.b > 0))
        CV_Error_(Error::StsBadArg, ("HyperbolicCamera: mirror axes must be > 0, got a=%g b=%g", p.a, p.b));
    if (!(p.focal > 0)) CV_Error_(Error::StsBadArg, ("HyperbolicCamera: focal must be > 0, got %g", p.focal));
    if (!(p.rimRadius > 0) || !(p.selfRadius >= 0))
        CV_Error_(Error::StsBadArg, ("HyperbolicCamera: rimRadius must be > 0 and selfRadius >= 0, got %g, %g",
                                     p.rimRadius, p.selfRadius));
    if (p.size.width <= 0 || p.size.height <= 0)
        CV_Error_(Error::StsBadArg,
                  ("HyperbolicCamera: size must be positive, got %dx%d", p.size.width, p.size.height));
    eps_ = std::sqrt(p.a * p.a + p.b * p.b);
}

Ptr<CameraModel> HyperbolicCamera::clone() const { return makePtr<HyperbolicCamera>(*this); }

bool HyperbolicCamera::mirrorPoint(const Point2d& pixel, Vec3d& M) const {
    const Vec3d w((pixel.x - params_.center.x) / params_.focal, (pixel.y - params_.center.y) / params_.focal, 1.0);
    const Vec3d wn = w / norm(w);
    const double denom = eps_ * wn[2] - params_.a;
    if (!(denom > 0)) return false;  // the camera ray misses the upper sheet
    // Camera ray F2 + s wn meets the upper sheet at s = b^2 / (eps wz - a) (root of Eq. 2.12).
    const double s = params_.b * params_.b / denom;
    M = Vec3d(s * wn[0], s * wn[1], -2 * eps_ + s * wn[2]);
    return true;
}

double HyperbolicCamera::rimImageRadius() const {
    const double R = params_.rimRadius;
    const double z = -eps_ + params_.a * std::sqrt(1 + R * R / (params_.b * params_.b));
    return params_.focal * R / (z + 2 * eps_);
}

double HyperbolicCamera::imageRadiusOfElevation(double elevation) const {
    Point2d px;
    project(Vec3d(std::cos(elevation), 0, std::sin(elevation)), px);
    return px.x - params_.center.x;
}

bool HyperbolicCamera::isValidPixel(const Point2d& pixel) const {
    const Size s = params_.size;
    if (!(pixel.x >= -0.5 && pixel.y >= -0.5 && pixel.x <= s.width - 0.5 && pixel.y <= s.height - 0.5)) return false;
    const double r = std::hypot(pixel.x - params_.center.x, pixel.y - params_.center.y);
    return r >= params_.selfRadius && r <= rimImageRadius();
}

bool HyperbolicCamera::unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* J) const {
    const double f = params_.focal;
    const Vec3d w((pixel.x - params_.center.x) / f, (pixel.y - params_.center.y) / f, 1.0);
    const Vec3d wn = w / norm(w);
    const double denom = eps_ * wn[2] - params_.a;
    if (!(denom > 0)) return false;
    const double b2 = params_.b * params_.b, s = b2 / denom;
    const Vec3d M(s * wn[0], s * wn[1], -2 * eps_ + s * wn[2]);
    bearing = M / norm(M);
    if (J) {
        // M = F2 + s(wn) wn, ds/dwn = -b^2 eps / denom^2 e_z^T.
        const Matx13d ds(0, 0, -b2 * eps_ / (denom * denom));
        const Matx33d dM = s * Matx33d::eye() + Matx31d(wn[0], wn[1], wn[2]) * ds;
        const Matx32d dw(1 / f, 0, 0, 1 / f, 0, 0);
        *J = detail::normalizationJacobian(M) * dM * detail::normalizationJacobian(w) * dw;
    }
    return std::hypot(M[0], M[1]) <= params_.rimRadius &&
           std::hypot(pixel.x - params_.center.x, pixel.y - params_.center.y) >= params_.selfRadius;
}

bool HyperbolicCamera::project(const Vec3d& P, Point2d& pixel, Matx23d* J) const {
    const double n = norm(P);
    if (!(n > 0)) return false;
    const Vec3d d = P / n;
    const double denom = params_.a - eps_ * d[2];
    if (!(denom > 0)) return false;  // ray towards F1 does not meet the mirror (too far above the horizon)
    // Eq. 2.13 in closed form: the reflection point is t d with t = b^2 / (a - eps d_z).
    const double b2 = params_.b * params_.b, t = b2 / denom;
    const Vec3d M = t * d;
    const Vec3d q(M[0], M[1], M[2] + 2 * eps_);  // reflection point seen from the pinhole F2
    const double f = params_.focal;
    pixel = Point2d(params_.center.x + f * q[0] / q[2], params_.center.y + f * q[1] / q[2]);
    if (J) {
        const Matx13d dt(0, 0, b2 * eps_ / (denom * denom));
        const Matx33d dM = t * Matx33d::eye() + Matx31d(d[0], d[1], d[2]) * dt;
        const Matx23d dpix(f / q[2], 0, -f * q[0] / (q[2] * q[2]), 0, f / q[2], -f * q[1] / (q[2] * q[2]));
        *J = dpix * dM * detail::normalizationJacobian(P);
    }
    return std::hypot(M[0], M[1]) <= params_.rimRadius &&
           std::hypot(pixel.x - params_.center.x, pixel.y - params_.center.y) >= params_.selfRadius;
}

bool HyperbolicCamera::imageToWorld(const Point2d& pixel, double d, const Vec3d& c, const Matx33d& R,
                                    Vec3d& world) const {
    if (!(d >= 0)) CV_Error_(Error::StsBadArg, ("imageToWorld: distance d must be >= 0, got %g", d));
    Vec3d M, e;
    if (!mirrorPoint(pixel, M) || !unproject(pixel, e)) return false;
    world = c + R * (M + d * e);  // thesis: o = c + R (o-hat + d e_H)
    return true;
}

bool HyperbolicCamera::worldToImage(const Vec3d& world, const Vec3d& c, const Matx33d& R, Point2d& pixel) const {
    return project(R.t() * (world - c), pixel);
}

}  // namespace omnicam
}  // namespace cv
