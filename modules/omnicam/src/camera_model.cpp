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

namespace {

/** An (N, k) array as N x k CV_64F: N x k one-channel or N x 1 (1 x N) k-channel input, CV_32F or CV_64F; an
 *  empty input is N = 0. Throws StsBadArg naming the argument otherwise. */
Mat pointRows(InputArray input, int k, const char* name) {
    Mat m = input.getMat();
    if (m.empty()) return Mat(0, k, CV_64F);
    if (m.dims == 2 && m.channels() == k && (m.cols == 1 || m.rows == 1)) m = m.reshape(1, (int)m.total());
    if (m.dims != 2 || m.channels() != 1 || m.cols != k || (m.depth() != CV_32F && m.depth() != CV_64F))
        CV_Error_(Error::StsBadArg, ("%s must be an (N, %d) array of CV_32F or CV_64F, got %s of %d x %d", name, k,
                                     typeToString(m.type()).c_str(), m.rows, m.cols));
    Mat rows;
    m.convertTo(rows, CV_64F);
    return rows;
}

/** Applies fn(const double* inRow, double* outRow) -> bool to every row of an (N, kIn) input, giving the N x kOut
 *  CV_64F output and the N x 1 CV_8U validity: the one loop behind both array forms. */
template <int kIn, int kOut, typename Fn>
void mapRows(InputArray input, const char* name, OutputArray output, OutputArray valid, Fn fn) {
    const Mat in = pointRows(input, kIn, name);
    Mat out(in.rows, kOut, CV_64F), ok(in.rows, 1, CV_8U);
    for (int i = 0; i < in.rows; ++i) ok.at<uchar>(i) = fn(in.ptr<double>(i), out.ptr<double>(i)) ? 1 : 0;
    out.copyTo(output);
    ok.copyTo(valid);
}

}  // namespace

void CameraModel::projectPoints(InputArray points, OutputArray pixels, OutputArray valid) const {
    mapRows<3, 2>(points, "points", pixels, valid, [this](const double* p, double* px) {
        Point2d uv;
        const bool ok = project(Vec3d(p[0], p[1], p[2]), uv);
        px[0] = uv.x;
        px[1] = uv.y;
        return ok;
    });
}

void CameraModel::unprojectPoints(InputArray pixels, OutputArray bearings, OutputArray valid) const {
    mapRows<2, 3>(pixels, "pixels", bearings, valid, [this](const double* px, double* b) {
        Vec3d bearing;
        const bool ok = unproject(Point2d(px[0], px[1]), bearing);
        std::copy(bearing.val, bearing.val + 3, b);
        return ok;
    });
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
