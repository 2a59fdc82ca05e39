// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"

namespace cv {
namespace omnicam {

CameraModel::~CameraModel() {}

bool CameraModel::isValidPixel(const Point2d& pixel) const {
    const Size s = imageSize();
    if (!(pixel.x >= -0.5 && pixel.y >= -0.5 && pixel.x <= s.width - 0.5 && pixel.y <= s.height - 0.5)) return false;
    Vec3d bearing;
    return unproject(pixel, bearing);
}

Mat CameraModel::validMask() const {
    const Size s = imageSize();
    Mat mask(s, CV_8U, Scalar(0));
    parallel_for_(Range(0, s.height), [&](const Range& rows) {
        for (int y = rows.start; y < rows.end; ++y)
            for (int x = 0; x < s.width; ++x) mask.at<uchar>(y, x) = isValidPixel(Point2d(x, y)) ? 255 : 0;
    });
    return mask;
}

double angleBetweenPixels(const CameraModel& camera, const Point2d& a, const Point2d& b) {
    Vec3d ra, rb;
    if (!camera.unproject(a, ra))
        CV_Error_(Error::StsBadArg, ("angleBetweenPixels: pixel a=(%g, %g) has no ray", a.x, a.y));
    if (!camera.unproject(b, rb))
        CV_Error_(Error::StsBadArg, ("angleBetweenPixels: pixel b=(%g, %g) has no ray", b.x, b.y));
    // atan2 of cross and dot products stays accurate for tiny angles, unlike acos.
    return std::atan2(norm(ra.cross(rb)), ra.dot(rb));
}

}  // namespace omnicam
}  // namespace cv
