// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Calibration from checkerboard views rendered through the exact mirror, detected in the images.
#include "precomp.hpp"

namespace cv {
namespace omnivo {

namespace {

SyntheticScene targetScene(const TargetCalibrationOptions& o) {
    SyntheticScene s;
    SceneBox room;  // plain grey room: the board is the only texture
    room.lo = Vec3d(-3, -3, -3);
    room.hi = Vec3d(3, 3, 3);
    room.inside = true;
    room.texture = Texture::CONSTANT;
    room.brightness = 0.35f;
    room.contrast = 0;
    s.addBox(room);
    // Vertical board 0.5 m ahead with its centre 0.27 m below the viewpoint (the mirror sees up to +4 deg).
    const double w = 0.5 * (o.corners.width + 3) * o.squareSize, h = 0.5 * (o.corners.height + 3) * o.squareSize;
    SceneBox board;
    board.lo = Vec3d(0.5, -w, -0.27 - h);
    board.hi = Vec3d(0.51, w, -0.27 + h);
    board.texture = Texture::CHECKER;
    board.checkerSize = o.squareSize;
    board.brightness = 0.5f;
    board.contrast = 0.5f;
    s.addBox(board);
    return s;
}

// Camera turned in steps of 0.52 rad about the vertical, tilted by up to 0.25 rad, shifted by up to 0.3 m.
StampedPose viewPose(int k) {
    Matx33d R;
    Rodrigues(Vec3d(0.25 * std::sin(2.1 * k), 0.25 * std::cos(1.3 * k), 0.52 * k), R);
    return StampedPose::fromRotation(0, Vec3d(0.1 * std::cos(k), 0.05 * k - 0.3, 0.15 * std::sin(1.7 * k)), R.t());
}

}  // namespace

PolynomialCalibration calibrateFromRenderedTarget(const HyperbolicCamera& mirror, const TargetCalibrationOptions& o) {
    if (o.views < 2 || o.views > 100)
        CV_Error_(Error::StsBadArg, ("calibrateFromRenderedTarget: views must be in [2, 100], got %d", o.views));
    if (!(o.squareSize > 0 && o.squareSize < 0.2) || o.corners.width < 3 || o.corners.height < 3)
        CV_Error_(Error::StsBadArg, ("calibrateFromRenderedTarget: need squareSize in (0, 0.2) m and >= 3x3 corners, "
                                     "got %g m, %dx%d", o.squareSize, o.corners.width, o.corners.height));
    const OmniRenderer renderer(mirror);
    const SyntheticScene scene = targetScene(o);
    std::vector<Point3f> board;
    for (int j = 0; j < o.corners.height; ++j)
        for (int i = 0; i < o.corners.width; ++i)
            board.push_back(Point3f((float)(i * o.squareSize), (float)(j * o.squareSize), 0.f));
    std::vector<std::vector<Point3f> > obj;
    std::vector<std::vector<Point2f> > img;
    for (int k = 0; k < o.views; ++k) {
        Mat image;
        renderer.render(scene, viewPose(k), image, nullptr, (uint64)k);
        std::vector<Point2f> corners;
        if (!findChessboardCornersSB(image, o.corners, corners, CALIB_CB_EXHAUSTIVE | CALIB_CB_ACCURACY)) continue;
        cornerSubPix(image, corners, Size(3, 3), Size(-1, -1),
                     TermCriteria(TermCriteria::EPS + TermCriteria::COUNT, 50, 1e-4));
        obj.push_back(board);
        img.push_back(corners);
    }
    if ((int)obj.size() < o.minViews)
        CV_Error_(Error::StsError, ("calibrateFromRenderedTarget: board found in %d of %d views, need %d",
                                    (int)obj.size(), o.views, o.minViews));
    const Point2d centre((mirror.imageSize().width - 1) / 2.0, (mirror.imageSize().height - 1) / 2.0);
    const Vec2d range(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1);
    return calibratePolynomialCamera(obj, img, mirror.imageSize(), centre, o.degree, range);
}

}  // namespace omnivo
}  // namespace cv
