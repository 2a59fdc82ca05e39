// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Mei's unified model (Mei & Rives, ICRA 2007) with the parameters of cv::omnidir.
#include "precomp.hpp"

namespace cv {
namespace omnicam {

UnifiedCamera::UnifiedCamera(double xi, double fx, double fy, double cx, double cy, Size size, double skew,
                             Vec4d distortion)
    : xi_(xi), fx_(fx), fy_(fy), cx_(cx), cy_(cy), skew_(skew), dist_(distortion), size_(size) {
    if (!(xi >= 0)) CV_Error_(Error::StsBadArg, ("UnifiedCamera: xi must be >= 0, got %g", xi));
    if (!(fx > 0) || !(fy > 0))
        CV_Error_(Error::StsBadArg, ("UnifiedCamera: focal lengths must be > 0, got fx=%g fy=%g", fx, fy));
    if (size.width <= 0 || size.height <= 0)
        CV_Error_(Error::StsBadArg, ("UnifiedCamera: size must be positive, got %dx%d", size.width, size.height));
}

UnifiedCamera UnifiedCamera::fromOmnidir(InputArray K_, InputArray D_, InputArray xi_, Size size) {
    Mat K, D, xi;
    K_.getMat().convertTo(K, CV_64F);
    D_.getMat().convertTo(D, CV_64F);
    xi_.getMat().convertTo(xi, CV_64F);
    if (K.rows != 3 || K.cols != 3)
        CV_Error_(Error::StsBadArg, ("fromOmnidir: K must be 3x3, got %dx%d", K.rows, K.cols));
    if (D.total() != 4) CV_Error_(Error::StsBadArg, ("fromOmnidir: D must have 4 entries, got %d", (int)D.total()));
    if (xi.total() != 1) CV_Error_(Error::StsBadArg, ("fromOmnidir: xi must be 1 value, got %d", (int)xi.total()));
    const double* d = D.ptr<double>();
    return UnifiedCamera(xi.at<double>(0), K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
                         K.at<double>(1, 2), size, K.at<double>(0, 1), Vec4d(d[0], d[1], d[2], d[3]));
}

void UnifiedCamera::toOmnidir(OutputArray K, OutputArray D, OutputArray xi) const {
    Mat(Matx33d(fx_, skew_, cx_, 0, fy_, cy_, 0, 0, 1)).copyTo(K);
    Mat(1, 4, CV_64F, (void*)dist_.val).copyTo(D);
    Mat(1, 1, CV_64F, Scalar(xi_)).copyTo(xi);
}

Ptr<CameraModel> UnifiedCamera::clone() const { return makePtr<UnifiedCamera>(*this); }

// Radial-tangential distortion of cv::omnidir (k1, k2, p1, p2) and its Jacobian.
void UnifiedCamera::distort(const Vec2d& m, Vec2d& md, Matx22d* J) const {
    const double x = m[0], y = m[1], k1 = dist_[0], k2 = dist_[1], p1 = dist_[2], p2 = dist_[3];
    const double r2 = x * x + y * y, radial = 1 + k1 * r2 + k2 * r2 * r2;
    md =
        Vec2d(x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y);
    if (J) {
        const double dRadial = k1 + 2 * k2 * r2;  // d(radial)/d(r2)
        *J = Matx22d(radial + 2 * x * x * dRadial + 2 * p1 * y + 6 * p2 * x,
                     2 * x * y * dRadial + 2 * p1 * x + 2 * p2 * y, 2 * x * y * dRadial + 2 * p1 * x + 2 * p2 * y,
                     radial + 2 * y * y * dRadial + 6 * p1 * y + 2 * p2 * x);
    }
}

bool UnifiedCamera::project(const Vec3d& P, Point2d& pixel, Matx23d* J) const {
    const double n = norm(P);
    if (!(n > 0)) return false;
    const Vec3d s = P / n;
    const double den = s[2] + xi_;
    // The unified projection is one-to-one on z_s > -xi (xi <= 1) or z_s > -1/xi (xi > 1).
    const double zmin = xi_ <= 1 ? -xi_ : -1.0 / xi_;
    if (!(s[2] > zmin) || !(den > 0)) return false;
    const Vec2d m(s[0] / den, s[1] / den);
    Vec2d md;
    Matx22d dDist;
    distort(m, md, J ? &dDist : nullptr);
    pixel = Point2d(fx_ * md[0] + skew_ * md[1] + cx_, fy_ * md[1] + cy_);
    if (J) {
        const Matx23d dm(1 / den, 0, -s[0] / (den * den), 0, 1 / den, -s[1] / (den * den));
        *J = Matx22d(fx_, skew_, 0, fy_) * dDist * dm * detail::normalizationJacobian(P);
    }
    return true;
}

bool UnifiedCamera::unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* J) const {
    // Distorted normalised point, then Newton iterations for the undistorted one.
    const double yd = (pixel.y - cy_) / fy_, xd = (pixel.x - cx_ - skew_ * yd) / fx_;
    Vec2d m(xd, yd), md;
    Matx22d dDist;
    for (int it = 0; it < 20; ++it) {
        distort(m, md, &dDist);
        const Vec2d r = md - Vec2d(xd, yd);
        if (std::abs(r[0]) + std::abs(r[1]) < 1e-15) break;
        m -= dDist.inv() * r;
    }
    distort(m, md, &dDist);
    if (norm(md - Vec2d(xd, yd)) > 1e-9) return false;  // outside the region where distortion is invertible
    const double r2 = m[0] * m[0] + m[1] * m[1];
    const double disc = 1 + (1 - xi_ * xi_) * r2;
    if (!(disc >= 0)) return false;
    const double S = std::sqrt(disc), eta = (xi_ + S) / (1 + r2);
    bearing = Vec3d(eta * m[0], eta * m[1], eta - xi_);
    if (J) {
        const double dEta = ((1 - xi_ * xi_) / (2 * S) * (1 + r2) - (xi_ + S)) / ((1 + r2) * (1 + r2));
        const double ex = 2 * m[0] * dEta, ey = 2 * m[1] * dEta;
        const Matx32d dLift(eta + m[0] * ex, m[0] * ey, m[1] * ex, eta + m[1] * ey, ex, ey);
        // pixel = K2 distort(m): d(m)/d(pixel) = (K2 dDist)^-1.
        const Matx22d dPixel = Matx22d(fx_, skew_, 0, fy_) * dDist;
        *J = dLift * dPixel.inv();
    }
    return true;
}

}  // namespace omnicam
}  // namespace cv
