// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Polynomial calibration from planar target views: exact correspondences recover the mirror (the rendered
// views are tested in omnisim, test_calibration_target.cpp).
#include "test_precomp.hpp"
#include "mirror_comparison.hpp"
#include <opencv2/imgproc.hpp>

namespace opencv_test {
namespace {

using namespace cv::omnicam;

const double kSquare = 0.06;
const Size kCorners(6, 4);  // inner corners of a 9 x 7 square board with a white border ring

// Lowest corner of the vertical board 0.5 m ahead, below the horizon (the mirror sees up to +4 degrees);
// its inner corners start two squares in (a white ring of squares surrounds the checkerboard).
const Vec3d kBoardLo(0.5, -4.5 * kSquare, -0.27 - 3.5 * kSquare);

struct ViewPose {
    Vec3d position;  //!< camera position in the world
    Matx33d R;       //!< camera-to-world rotation
};

ViewPose viewPose(int k) {
    Matx33d R;
    Rodrigues(Vec3d(0.25 * std::sin(2.1 * k), 0.25 * std::cos(1.3 * k), 0.52 * k), R);
    return ViewPose{Vec3d(0.1 * std::cos(k), 0.05 * k - 0.3, 0.15 * std::sin(1.7 * k)), R.t()};
}

Vec3d cornerWorld(int i, int j) {
    return Vec3d(kBoardLo[0], kBoardLo[1] + kSquare * (i + 2), kBoardLo[2] + kSquare * (j + 2));
}

std::vector<Point3f> boardPoints() {
    std::vector<Point3f> p;
    for (int j = 0; j < kCorners.height; ++j)
        for (int i = 0; i < kCorners.width; ++i) p.push_back(Point3f((float)(i * kSquare), (float)(j * kSquare), 0.f));
    return p;
}

TEST(Omnicam_Calibration, exact_correspondences_recover_the_mirror) {
    const HyperbolicCamera mirror;
    std::vector<std::vector<Point3f>> obj;
    std::vector<std::vector<Point2f>> img;
    for (int k = 0; k < 10; ++k) {
        const ViewPose pose = viewPose(k);
        std::vector<Point2f> corners;
        for (int j = 0; j < kCorners.height; ++j)
            for (int i = 0; i < kCorners.width; ++i) {
                Point2d px;
                ASSERT_TRUE(mirror.worldToImage(cornerWorld(i, j), pose.position, pose.R, px));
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
    EXPECT_LT(cv::norm(c.camera->center() - mirror.params().center), 0.02);
    double worst, mean;
    compareWithMirror(*c.camera, mirror, worst, mean);
    EXPECT_LT(worst, 0.06);  // measured 0.034 px: the degree-4 model's own limit (fitToModel: 0.027 px)
    ASSERT_EQ(c.R.size(), obj.size());
}

TEST(Omnicam_Calibration, bad_input_is_rejected) {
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
