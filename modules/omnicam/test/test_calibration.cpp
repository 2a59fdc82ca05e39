// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Polynomial calibration from planar target views: exact correspondences recover the mirror; rendered views
// through the exact mirror, with corners detected in the images, calibrate it as OCamCalib would.
#include "test_precomp.hpp"
#include <opencv2/imgproc.hpp>

namespace opencv_test {
namespace {

using namespace cv::omnivo;

const double kSquare = 0.06;
const Size kCorners(6, 4);  // inner corners of a 9 x 7 square board with a white border ring

SyntheticScene targetScene() {
    SyntheticScene s;
    s.addBox(SceneBox::make(Vec3d(-3, -3, -3), Vec3d(3, 3, 3), Texture::CONSTANT, 0.35f, 0, 0, true));
    // vertical board 0.5 m ahead, below the horizon (the mirror sees up to +4 degrees)
    SceneBox target = SceneBox::make(Vec3d(0.5, -4.5 * kSquare, -0.27 - 3.5 * kSquare),
                                     Vec3d(0.51, 4.5 * kSquare, -0.27 + 3.5 * kSquare), Texture::CHECKER, 0.5f, 0.5f);
    target.checkerSize = kSquare;
    s.addBox(target);
    return s;
}

StampedPose viewPose(int k) {
    Matx33d R;
    Rodrigues(Vec3d(0.25 * std::sin(2.1 * k), 0.25 * std::cos(1.3 * k), 0.52 * k), R);
    return StampedPose::fromRotation(0, Vec3d(0.1 * std::cos(k), 0.05 * k - 0.3, 0.15 * std::sin(1.7 * k)), R.t());
}

Vec3d cornerWorld(const SyntheticScene& s, int i, int j) {
    const SceneBox& t = s.boxes()[1];
    return Vec3d(t.lo[0], t.lo[1] + kSquare * (i + 2), t.lo[2] + kSquare * (j + 2));
}

std::vector<Point3f> boardPoints() {
    std::vector<Point3f> p;
    for (int j = 0; j < kCorners.height; ++j)
        for (int i = 0; i < kCorners.width; ++i) p.push_back(Point3f((float)(i * kSquare), (float)(j * kSquare), 0.f));
    return p;
}

/** Largest and mean reprojection difference between the calibrated model and the exact mirror. */
void compareWithMirror(const PolynomialCamera& cam, const HyperbolicCamera& mirror, double& worst, double& mean) {
    worst = mean = 0;
    int n = 0;
    for (int y = 0; y < 480; y += 4)
        for (int x = 0; x < 480; x += 4) {
            const Point2d px(x, y);
            if (!mirror.isValidPixel(px)) continue;
            Vec3d b;
            mirror.unproject(px, b);
            Point2d q;
            cam.project(b, q);
            worst = std::max(worst, norm(q - px));
            mean += norm(q - px);
            ++n;
        }
    mean /= n;
}

TEST(Omnivo_Calibration, exactCorrespondencesRecoverTheMirror) {
    const HyperbolicCamera mirror;
    const SyntheticScene scene = targetScene();
    std::vector<std::vector<Point3f> > obj;
    std::vector<std::vector<Point2f> > img;
    for (int k = 0; k < 10; ++k) {
        const StampedPose pose = viewPose(k);
        std::vector<Point2f> corners;
        for (int j = 0; j < kCorners.height; ++j)
            for (int i = 0; i < kCorners.width; ++i) {
                Point2d px;
                ASSERT_TRUE(mirror.worldToImage(cornerWorld(scene, i, j), pose.position, pose.rotation(), px));
                corners.push_back(Point2f(px));
            }
        std::vector<Point3f> board = boardPoints();
        if (k % 3 == 1)  // a detector may list the rows in the other order: the target appears mirrored
            for (Point3f& p : board) p.y = (float)((kCorners.height - 1) * kSquare) - p.y;
        obj.push_back(board);
        img.push_back(corners);
    }
    const Vec2d range(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1);
    const PolynomialCalibration c = calibratePolynomialCamera(obj, img, Size(480, 480), Point2d(240, 240), 4, range);
    EXPECT_LT(c.rmsPx, 0.02);
    EXPECT_LT(norm(c.camera->center() - mirror.params().center), 0.02);
    double worst, mean;
    compareWithMirror(*c.camera, mirror, worst, mean);
    EXPECT_LT(worst, 0.06);  // measured 0.034 px: the degree-4 model's own limit (fitToModel: 0.027 px)
    ASSERT_EQ(c.R.size(), obj.size());
}

TEST(Omnivo_Calibration, renderedTargetViewsCalibrateTheMirror) {
    const HyperbolicCamera mirror;
    TargetCalibrationOptions o;
    const PolynomialCalibration c = calibrateFromRenderedTarget(mirror, o);
    EXPECT_GE(c.views, 10);
    ASSERT_EQ(c.viewRmsPx.size(), (size_t)c.views);
    EXPECT_LT(c.rmsPx, 0.3);
    double worst, mean;
    compareWithMirror(*c.camera, mirror, worst, mean);
    // Corner detection on the distorted image is biased by ~0.1 px; the radial function amplifies it
    // (measured: 15 of 16 boards found, rms 0.097 px, mean 0.67 px and max 1.27 px against the exact mirror).
    EXPECT_LT(mean, 1.0);
    EXPECT_LT(worst, 2.5);
    std::cout << "rendered-view calibration: " << c.views << " views, rms " << c.rmsPx << " px, vs exact mirror mean "
              << mean << " px, max " << worst << " px, centre " << c.camera->center() << std::endl;
    o.views = 1;
    EXPECT_THROW(calibrateFromRenderedTarget(mirror, o), cv::Exception);
}

TEST(Omnivo_Calibration, badInputIsRejected) {
    const std::vector<Point3f> board = boardPoints();
    std::vector<Point2f> pixels(board.size(), Point2f(100, 100));
    EXPECT_THROW(calibratePolynomialCamera({board}, {pixels}, Size(480, 480), Point2d(240, 240)), cv::Exception);
    EXPECT_THROW(calibratePolynomialCamera({board, board}, {pixels}, Size(480, 480), Point2d(240, 240)), cv::Exception);
    std::vector<Point3f> lifted = board;
    lifted[3].z = 0.1f;
    EXPECT_THROW(calibratePolynomialCamera({board, lifted}, {pixels, pixels}, Size(480, 480), Point2d(240, 240)),
                 cv::Exception);
    EXPECT_THROW(calibratePolynomialCamera({board, board}, {pixels, pixels}, Size(480, 480), Point2d(240, 240), 9),
                 cv::Exception);
    std::vector<Point2f> few(pixels.begin(), pixels.begin() + 4);
    std::vector<Point3f> fewBoard(board.begin(), board.begin() + 4);
    EXPECT_THROW(calibratePolynomialCamera({fewBoard, fewBoard}, {few, few}, Size(480, 480), Point2d(240, 240)),
                 cv::Exception);
}

}  // namespace
}  // namespace opencv_test
