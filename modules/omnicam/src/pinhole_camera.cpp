// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"

namespace cv {
namespace omnicam {

PinholeCamera::PinholeCamera(double fx, double fy, double cx, double cy, Size size)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), size_(size) {
    if (!(fx > 0) || !(fy > 0))
        CV_Error_(Error::StsBadArg, ("PinholeCamera: focal lengths must be > 0, got fx=%g fy=%g", fx, fy));
    if (size.width <= 0 || size.height <= 0)
        CV_Error_(Error::StsBadArg, ("PinholeCamera: size must be positive, got %dx%d", size.width, size.height));
}

bool PinholeCamera::project(const Vec3d& p, Point2d& pixel, Matx23d* J) const {
    if (!(p[2] > 0)) return false;
    const double iz = 1.0 / p[2];
    pixel = Point2d(fx_ * p[0] * iz + cx_, fy_ * p[1] * iz + cy_);
    if (J) *J = Matx23d(fx_ * iz, 0, -fx_ * p[0] * iz * iz, 0, fy_ * iz, -fy_ * p[1] * iz * iz);
    return true;
}

bool PinholeCamera::unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* J) const {
    const Vec3d ray((pixel.x - cx_) / fx_, (pixel.y - cy_) / fy_, 1.0);
    bearing = ray / norm(ray);
    if (J) *J = detail::normalizationJacobian(ray) * Matx32d(1 / fx_, 0, 0, 1 / fy_, 0, 0);
    return true;
}

Ptr<CameraModel> PinholeCamera::clone() const { return makePtr<PinholeCamera>(*this); }

Matx33d PinholeCamera::cameraMatrix() const { return Matx33d(fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1); }

}  // namespace omnicam
}  // namespace cv
