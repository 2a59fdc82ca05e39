// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Calibration from checkerboard views rendered through the exact mirror, detected in the images.
#include "precomp.hpp"

namespace cv {
namespace omnisim {

namespace {

SyntheticScene targetScene(const TargetCalibrationOptions& o) {
    SyntheticScene s;
    s.addBox(
        SceneBox::make(Vec3d(-3, -3, -3), Vec3d(3, 3, 3), Texture::CONSTANT, 0.35f, 0, 0, true));  // plain grey room
    // Vertical board 0.5 m ahead with its centre 0.27 m below the viewpoint (the mirror sees up to +4 deg).
    const double w = 0.5 * (o.corners.width + 3) * o.squareSize, h = 0.5 * (o.corners.height + 3) * o.squareSize;
    SceneBox board = SceneBox::make(Vec3d(0.5, -w, -0.27 - h), Vec3d(0.51, w, -0.27 + h), Texture::CHECKER, 0.5f, 0.5f);
    board.checkerSize = o.squareSize;
    s.addBox(board);
    return s;
}

// Camera turned in steps of 0.52 rad about the vertical, tilted by up to 0.25 rad, shifted by up to 0.3 m.
StampedPose viewPose(int k) {
    Matx33d R;
    Rodrigues(Vec3d(0.25 * std::sin(2.1 * k), 0.25 * std::cos(1.3 * k), 0.52 * k), R);
    return StampedPose::fromRotation(0, Vec3d(0.1 * std::cos(k), 0.3 * std::sin(0.9 * k), 0.15 * std::sin(1.7 * k)),
                                     R.t());
}

/** Drops views whose RMS is far above the others (a false or mis-ordered detection); true if any dropped. */
bool dropOutlierViews(const PolynomialCalibration& c, std::vector<std::vector<Point3f>>& obj,
                      std::vector<std::vector<Point2f>>& img, std::vector<Mat>& images) {
    std::vector<double> sorted = c.viewRmsPx;
    std::sort(sorted.begin(), sorted.end());
    const double limit = std::max(0.5, 3 * sorted[sorted.size() / 2]);
    bool dropped = false;
    for (size_t k = obj.size(); k-- > 0;)
        if (c.viewRmsPx[k] > limit) {
            obj.erase(obj.begin() + k);
            img.erase(img.begin() + k);
            images.erase(images.begin() + k);
            dropped = true;
        }
    return dropped;
}

/** Refines a corner in a 17 x 17 perspective view centred on its ray (same angular resolution as the omni
image there), where the board's edges are straight, and maps the result back with the model. */
bool refineRectified(const Mat& image, const CameraModel& model, Point2f& corner) {
    const Point2d c(corner);
    Vec3d z;
    if (!model.unproject(c, z)) return false;
    const double pxPerRad = 1.0 / std::max(1e-9, angleBetweenPixels(model, c, c + Point2d(1, 0)));
    Vec3d x = Vec3d(0, 0, 1).cross(z);
    if (norm(x) < 1e-9) x = Vec3d(1, 0, 0);
    x /= norm(x);
    const Vec3d y = z.cross(x);
    const int half = 8, size = 2 * half + 1;
    Mat mapx(size, size, CV_32F), mapy(size, size, CV_32F);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const Vec3d ray = z + ((i - half) / pxPerRad) * x + ((j - half) / pxPerRad) * y;
            Point2d p;
            if (!model.project(ray, p)) return false;
            mapx.at<float>(j, i) = (float)p.x;
            mapy.at<float>(j, i) = (float)p.y;
        }
    Mat patch;
    remap(image, patch, mapx, mapy, INTER_CUBIC, BORDER_REPLICATE);
    std::vector<Point2f> pt(1, Point2f((float)half, (float)half));
    cornerSubPix(patch, pt, Size(4, 4), Size(-1, -1), TermCriteria(TermCriteria::EPS + TermCriteria::COUNT, 50, 1e-4));
    if (std::abs(pt[0].x - half) > 3 || std::abs(pt[0].y - half) > 3) return false;  // lost the corner
    const Vec3d ray = z + ((pt[0].x - half) / pxPerRad) * x + ((pt[0].y - half) / pxPerRad) * y;
    Point2d back;
    if (!model.project(ray, back)) return false;
    corner = Point2f(back);
    return true;
}

}  // namespace

PolynomialCalibration calibrateFromRenderedTarget(const HyperbolicCamera& mirror, const TargetCalibrationOptions& o) {
    if (o.views < 2 || o.views > 100)
        CV_Error_(Error::StsBadArg, ("calibrateFromRenderedTarget: views must be in [2, 100], got %d", o.views));
    if (!(o.squareSize > 0 && o.squareSize < 0.2) || o.corners.width < 3 || o.corners.height < 3)
        CV_Error_(Error::StsBadArg, ("calibrateFromRenderedTarget: need squareSize in (0, 0.2) m and >= 3x3 corners, "
                                     "got %g m, %dx%d",
                                     o.squareSize, o.corners.width, o.corners.height));
    const OmniRenderer renderer(mirror);
    const SyntheticScene scene = targetScene(o);
    std::vector<Point3f> board;
    for (int j = 0; j < o.corners.height; ++j)
        for (int i = 0; i < o.corners.width; ++i)
            board.push_back(Point3f((float)(i * o.squareSize), (float)(j * o.squareSize), 0.f));
    std::vector<std::vector<Point3f>> obj;
    std::vector<std::vector<Point2f>> img;
    std::vector<Mat> images;
    for (int k = 0; k < o.views; ++k) {
        Mat image;
        renderer.render(scene, viewPose(k), image, nullptr, (uint64)k);
        std::vector<Point2f> corners;
        if (!findChessboardCornersSB(image, o.corners, corners, CALIB_CB_EXHAUSTIVE | CALIB_CB_ACCURACY)) continue;
        cornerSubPix(image, corners, Size(3, 3), Size(-1, -1),
                     TermCriteria(TermCriteria::EPS + TermCriteria::COUNT, 50, 1e-4));
        obj.push_back(board);
        img.push_back(corners);
        images.push_back(image);
    }
    if ((int)obj.size() < o.minViews)
        CV_Error_(Error::StsError, ("calibrateFromRenderedTarget: board found in %d of %d views, need %d",
                                    (int)obj.size(), o.views, o.minViews));
    const Point2d centre((mirror.imageSize().width - 1) / 2.0, (mirror.imageSize().height - 1) / 2.0);
    const Vec2d range(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1);
    PolynomialCalibration result = calibratePolynomialCamera(obj, img, mirror.imageSize(), centre, o.degree, range);
    if (dropOutlierViews(result, obj, img, images)) {
        if ((int)obj.size() < o.minViews)
            CV_Error_(Error::StsError,
                      ("calibrateFromRenderedTarget: only %d consistent views, need %d", (int)obj.size(), o.minViews));
        result = calibratePolynomialCamera(obj, img, mirror.imageSize(), centre, o.degree, range);
    }
    for (int round = 0; round < o.refinements; ++round) {
        for (size_t k = 0; k < img.size(); ++k)
            for (Point2f& corner : img[k]) refineRectified(images[k], *result.camera, corner);
        result = calibratePolynomialCamera(obj, img, mirror.imageSize(), result.camera->center(), o.degree, range);
    }
    return result;
}

}  // namespace omnisim
}  // namespace cv
