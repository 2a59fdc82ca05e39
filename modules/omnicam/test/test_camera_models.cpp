// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Camera models: round trips over the whole valid image, analytic vs numeric Jacobians, rays beyond
// 90 degrees, cv::omnidir agreement, OCamCalib files, thesis angular resolution (2.2.3).
#include "test_precomp.hpp"
#include <opencv2/ccalib/omnidir.hpp>
#include <cstdio>
#include <fstream>
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

// A catadioptric-like OCamCalib polynomial (a0 < 0; the rim sees above the horizon).
PolynomialCamera makePolynomial() {
    std::vector<double> pol = {-120.7284, 0.0, 3.047436e-03, -3.064551e-06, 1.096428e-08};
    PolynomialCamera cam(pol, {}, Point2d(241.3, 238.2), Vec3d(1.0003, 0.0002, -0.0004), Size(480, 480),
                         Vec2d(20, 235));
    cam.fitInversePolynomial(10);
    return cam;
}

UnifiedCamera makeUnified() {
    return UnifiedCamera(1.2, 300.0, 302.0, 240.5, 238.0, Size(480, 480), 0.3, Vec4d(-0.05, 0.01, 0.001, -0.002));
}

std::vector<Ptr<CameraModel>> allModels() {
    return {makePtr<PinholeCamera>(400.0, 410.0, 320.0, 240.0, Size(640, 480)), makePtr<UnifiedCamera>(makeUnified()),
            makePtr<HyperbolicCamera>(), makePtr<PolynomialCamera>(makePolynomial())};
}

double roundTripTolerance(const CameraModel& cam) { return cam.name() == "polynomial" ? 0.04 : 1e-6; }

TEST(Omnicam_CameraModel, round_trip_over_whole_valid_image) {
    for (const Ptr<CameraModel>& cam : allModels()) {
        const Size s = cam->imageSize();
        int tested = 0;
        double worst = 0;
        for (int y = 0; y < s.height; y += 3)
            for (int x = 0; x < s.width; x += 3) {
                const Point2d px(x + 0.25, y + 0.5);
                if (!cam->isValidPixel(px)) continue;
                Vec3d b;
                ASSERT_TRUE(cam->unproject(px, b)) << cam->name();
                EXPECT_NEAR(cv::norm(b), 1.0, 1e-12);
                Point2d back;
                ASSERT_TRUE(cam->project(b * 3.7, back)) << cam->name() << " at " << px;
                worst = std::max(worst, cv::norm(back - px));
                ++tested;
            }
        EXPECT_GT(tested, s.area() / 9 / 3) << cam->name();
        EXPECT_LE(worst, roundTripTolerance(*cam)) << cam->name();
    }
}

TEST(Omnicam_CameraModel, jacobians_match_numeric_differentiation) {
    const double h = 1e-6;
    for (const Ptr<CameraModel>& cam : allModels()) {
        const Size s = cam->imageSize();
        RNG rng(7);
        int tested = 0;
        while (tested < 200) {
            const Vec2d xy = rv::uniformVec(rng, Vec2d(0, 0), Vec2d(s.width - 1, s.height - 1));
            const Point2d px(xy[0], xy[1]);
            if (!cam->isValidPixel(px)) continue;
            ++tested;
            Vec3d b;
            Matx32d Ju;
            ASSERT_TRUE(cam->unproject(px, b, &Ju));
            for (int k = 0; k < 2; ++k) {
                const Point2d d = k == 0 ? Point2d(h, 0) : Point2d(0, h);
                Vec3d bp, bm;
                cam->unproject(px + d, bp);
                cam->unproject(px - d, bm);
                const Vec3d numeric = (bp - bm) / (2 * h);
                for (int r = 0; r < 3; ++r) EXPECT_NEAR(Ju(r, k), numeric[r], 1e-6) << cam->name();
            }
            const Vec3d P = b * rng.uniform(0.5, 20.0);
            Matx23d Jp;
            Point2d p0;
            cam->project(P, p0, &Jp);
            for (int k = 0; k < 3; ++k) {
                Vec3d d(0, 0, 0);
                d[k] = h * cv::norm(P);
                Point2d pp, pm;
                cam->project(P + d, pp);
                cam->project(P - d, pm);
                const Point2d numeric = (pp - pm) / (2 * h * cv::norm(P));
                EXPECT_NEAR(Jp(0, k), numeric.x, 1e-4 * (1 + std::abs(numeric.x))) << cam->name();
                EXPECT_NEAR(Jp(1, k), numeric.y, 1e-4 * (1 + std::abs(numeric.y))) << cam->name();
            }
        }
    }
}

TEST(Omnicam_CameraModel, omni_models_see_rays_beyond_ninety_degrees) {
    HyperbolicCamera mirror;
    const Point2d c = mirror.params().center;
    Vec3d inner, rim;
    ASSERT_TRUE(mirror.unproject(c + Point2d(mirror.params().selfRadius + 1, 0), inner));
    ASSERT_TRUE(mirror.unproject(c + Point2d(0, mirror.rimImageRadius() - 1), rim));
    // Image centre sees down towards the camera (z < 0, ~165 deg off the axis), the rim just above horizon.
    EXPECT_LT(inner[2], -0.9);
    EXPECT_GT(inner[0], 0);
    EXPECT_GT(rim[2], 0.0);
    EXPECT_GT(rim[1], 0.9);
    // Directly computed: horizontal point in +x projects right of the centre on the horizon circle.
    Point2d px;
    ASSERT_TRUE(mirror.project(Vec3d(5, 0, 0), px));
    EXPECT_NEAR(px.y, c.y, 1e-9);
    EXPECT_NEAR(px.x - c.x, 622.0 * 0.02 / (2 * std::sqrt(0.0008)), 1e-9);  // f (b^2/a) / (2 eps)

    Vec3d back;
    UnifiedCamera mei = makeUnified();
    const Vec3d ray120(std::sin(CV_PI * 2 / 3), 0, std::cos(CV_PI * 2 / 3));
    ASSERT_TRUE(mei.project(ray120, px));
    ASSERT_TRUE(mei.unproject(px, back));
    EXPECT_LT(cv::norm(back - ray120), 1e-9);
}

TEST(Omnicam_CameraModel, hyperbolic_pixels_reflect_on_the_mirror_surface) {
    HyperbolicCamera mirror;
    const HyperbolicMirrorParams& p = mirror.params();
    const double eps = std::sqrt(p.a * p.a + p.b * p.b);
    for (double r = p.selfRadius + 1; r < mirror.rimImageRadius(); r += 10) {
        const Point2d px = p.center + Point2d(r * 0.6, r * 0.8);
        Vec3d M, e;
        ASSERT_TRUE(mirror.mirrorPoint(px, M));
        ASSERT_TRUE(mirror.unproject(px, e));
        // On the hyperboloid of Eq. 2.12 (centre at -eps), and reflecting the ray from F2 to F1:
        const double rr = M[0] * M[0] + M[1] * M[1];
        EXPECT_NEAR((M[2] + eps) * (M[2] + eps) / (p.a * p.a) - rr / (p.b * p.b), 1.0, 1e-9);
        const Vec3d toF2 = (Vec3d(0, 0, -2 * eps) - M) / cv::norm(Vec3d(0, 0, -2 * eps) - M);
        const Vec3d normal = Vec3d(-2 * M[0] / (p.b * p.b), -2 * M[1] / (p.b * p.b), 2 * (M[2] + eps) / (p.a * p.a));
        const Vec3d nrm = normal / cv::norm(normal);
        // Law of reflection: the incoming ray -e leaves towards F2, so reflecting toF2 gives -e.
        const Vec3d reflected = toF2 - 2 * toF2.dot(nrm) * nrm;
        EXPECT_LT(cv::norm(reflected + e), 1e-9);
        // T_H then T_H^-1 with a pose: back to the same pixel.
        const Matx33d R = Matx33d(0, -1, 0, 1, 0, 0, 0, 0, 1);
        Vec3d world;
        ASSERT_TRUE(mirror.imageToWorld(px, 2.0, Vec3d(1, 2, 3), R, world));
        Point2d back;
        ASSERT_TRUE(mirror.worldToImage(world, Vec3d(1, 2, 3), R, back));
        EXPECT_LT(cv::norm(back - px), 1e-8);
    }
}

TEST(Omnicam_CameraModel, thesis_angular_resolution_example) {
    // Thesis 2.2.3: 480 x 480 px, object at 2 m, 5 px needed to separate it -> about 1.3 degrees.
    HyperbolicCamera mirror;
    const double horizon = mirror.imageRadiusOfElevation(0.0);
    const Point2d c = mirror.params().center;
    const double dphi = 5.0 / horizon;
    const double angle = angleBetweenPixels(mirror, c + Point2d(horizon, 0),
                                            c + Point2d(horizon * std::cos(dphi), horizon * std::sin(dphi)));
    EXPECT_NEAR(angle * 180 / CV_PI, 1.3, 0.05);
    // The same from the scene side: two points 2 m away, 1.3 degrees apart, land ~5 px apart.
    const double half = 0.5 * 1.3 * CV_PI / 180;
    Point2d p1, p2;
    ASSERT_TRUE(mirror.project(Vec3d(2 * std::cos(half), 2 * std::sin(half), 0), p1));
    ASSERT_TRUE(mirror.project(Vec3d(2 * std::cos(half), -2 * std::sin(half), 0), p2));
    EXPECT_NEAR(cv::norm(p1 - p2), 5.0, 0.1);
}

TEST(Omnicam_CameraModel, unified_agrees_with_omnidir) {
    UnifiedCamera mei = makeUnified();
    Mat K, D, xi;
    mei.toOmnidir(K, D, xi);
    UnifiedCamera again = UnifiedCamera::fromOmnidir(K, D, xi, Size(480, 480));
    RNG rng(3);
    std::vector<Vec3d> points;
    while (points.size() < 100) {
        Vec3d p = rv::uniformVec(rng, Vec3d(-1.0, -1.0, -0.3), Vec3d(1.0, 1.0, 1.0));
        if (cv::norm(p) > 0.2 && p[2] / cv::norm(p) > -0.6) points.push_back(p * 4);
    }
    Mat projected;
    cv::omnidir::projectPoints(Mat(points).reshape(3, 1), projected, Vec3d(0, 0, 0), Vec3d(0, 0, 0), K,
                               xi.at<double>(0), D);
    for (size_t i = 0; i < points.size(); ++i) {
        Point2d ours;
        ASSERT_TRUE(again.project(points[i], ours));
        EXPECT_LT(cv::norm(ours - Point2d(projected.at<Vec2d>(0, (int)i))), 1e-6);
    }
    // omnidir::undistortPoints returns x/z, y/z: right below 90 degrees, flipped beyond.
    const Vec3d rays[2] = {Vec3d(0.5, 0.2, 0.8), Vec3d(0.8, 0.3, -0.3)};
    for (const Vec3d& ray : rays) {
        const Vec3d unit = ray / cv::norm(ray);
        Point2d px;
        ASSERT_TRUE(mei.project(unit, px));
        Mat undist;
        cv::omnidir::undistortPoints(Mat(1, 1, CV_64FC2, Scalar(px.x, px.y)), undist, K, D, xi, Mat::eye(3, 3, CV_64F));
        const Vec2d xy = undist.at<Vec2d>(0);
        Vec3d lifted(xy[0], xy[1], 1.0);
        lifted /= cv::norm(lifted);
        Vec3d ours;
        ASSERT_TRUE(mei.unproject(px, ours));
        EXPECT_LT(cv::norm(ours - unit), 1e-7);
        if (unit[2] > 0)
            EXPECT_LT(cv::norm(lifted - unit), 1e-5);
        else
            EXPECT_LT(cv::norm(lifted + unit), 1e-5);  // the flip documented in DESIGN.md
    }
}

TEST(Omnicam_PolynomialCamera, inverse_degree_eight_keeps_error_small) {
    PolynomialCamera cam = makePolynomial();
    EXPECT_LT(cam.fitInversePolynomial(8), 0.04);
    EXPECT_GT(cam.fitInversePolynomial(3), 0.04);  // too low a degree is visibly worse
    const double reached = cam.fitInversePolynomialAuto(0.04);
    EXPECT_LT(reached, 0.04);
    EXPECT_LE(cam.inversePolynomial().size(), 9u);
    // Eq. 2.11 by hand for one pixel: bearing proportional to (u', v', f(p)).
    PolynomialCamera plain({-100.0, 0.0, 0.002}, {}, Point2d(240, 240), Vec3d(1, 0, 0), Size(480, 480));
    Vec3d b;
    plain.unproject(Point2d(240 + 30, 240 - 40), b);
    const Vec3d expected = Vec3d(30, -40, -100 + 0.002 * 2500) / cv::norm(Vec3d(30, -40, -100 + 0.002 * 2500));
    EXPECT_LT(cv::norm(b - expected), 1e-12);
    EXPECT_THROW(cam.fitInversePolynomial(0), cv::Exception);
    EXPECT_THROW(PolynomialCamera({0.0, 1.0}, {}, Point2d(1, 1), Vec3d(1, 0, 0), Size(4, 4)), cv::Exception);
    EXPECT_THROW(PolynomialCamera({-1.0, 1.0}, {}, Point2d(1, 1), Vec3d(0, 1, 0), Size(4, 4)), cv::Exception);
}

TEST(Omnicam_PolynomialCamera, fit_to_the_exact_mirror_reprojects_its_rays) {
    // The odometry sees a fitted Eq. 2.11 model, not the mirror: degree 4 must follow the exact geometry.
    const HyperbolicCamera mirror;
    const Vec2d range(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1);
    const PolynomialCamera fitted = PolynomialCamera::fitToModel(mirror, mirror.params().center, range, 4);
    EXPECT_LT(fitted.polynomial()[0], 0);  // image centre sees the camera (z < 0)
    EXPECT_EQ(fitted.polynomial()[1], 0);  // a1 = 0 as in OCamCalib
    auto worstError = [&mirror](const PolynomialCamera& fitted) {
        double worst = 0;
        for (int y = 0; y < 480; y += 4)
            for (int x = 0; x < 480; x += 4) {
                const Point2d px(x, y);
                if (!fitted.isValidPixel(px)) continue;
                Vec3d b;
                if (!mirror.unproject(px, b)) continue;
                Point2d q;
                fitted.project(b, q);
                worst = std::max(worst, cv::norm(q - px));
            }
        return worst;
    };
    EXPECT_LT(worstError(fitted), 0.05);  // measured 0.027 px
    // Too low a degree is visibly off (measured 0.88 px for degree 2).
    EXPECT_GT(worstError(PolynomialCamera::fitToModel(mirror, mirror.params().center, range, 2)), 0.3);
    EXPECT_THROW(PolynomialCamera::fitToModel(mirror, mirror.params().center, range, 1), cv::Exception);
    EXPECT_THROW(PolynomialCamera::fitToModel(mirror, mirror.params().center, Vec2d(0, 100), 4), cv::Exception);
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = cv::tempfile(name.c_str());
    std::ofstream(path) << text;
    return path;
}

TEST(Omnicam_PolynomialCamera, ocam_calib_file_round_trip_and_row_column_centre) {
    const std::string path = writeTemp(
        "_calib.txt",
        "#polynomial coefficients for the DIRECT mapping function\n\n5 -1.207284e+02 0.0 3.047436e-03 -3.064551e-06 "
        "1.096428e-08\n\n"
        "#inverse\n\n3 100 50 10\n\n#center: \"row\" and \"column\"\n\n230.5 250.25\n\n#affine\n\n1.0 0.001 -0.002\n\n"
        "#image size: \"height\" and \"width\"\n\n470 490\n");
    PolynomialCamera cam = PolynomialCamera::readOCamCalib(path);
    EXPECT_DOUBLE_EQ(cam.center().x, 250.25);  // column
    EXPECT_DOUBLE_EQ(cam.center().y, 230.5);   // row
    EXPECT_EQ(cam.imageSize(), Size(490, 470));
    EXPECT_EQ(cam.polynomial().size(), 5u);
    EXPECT_EQ(cam.inversePolynomial().size(), 3u);
    EXPECT_DOUBLE_EQ(cam.affine()[2], -0.002);
    const std::string out = cv::tempfile("_calib_out.txt");
    cam.writeOCamCalib(out);
    PolynomialCamera again = PolynomialCamera::readOCamCalib(out);
    EXPECT_EQ(again.polynomial(), cam.polynomial());
    EXPECT_EQ(again.inversePolynomial(), cam.inversePolynomial());
    EXPECT_EQ(again.center(), cam.center());
    EXPECT_EQ(again.imageSize(), cam.imageSize());
    std::remove(path.c_str());
    std::remove(out.c_str());
}

TEST(Omnicam_PolynomialCamera, bad_ocam_calib_files_give_clear_errors) {
    EXPECT_THROW(PolynomialCamera::readOCamCalib("/nonexistent/calib_results.txt"), cv::Exception);
    const char* bad[] = {"5 -120 0 0.003\n3 1 2 3\n240 240\n1 0 0\n480 480\n",    // count says 5, 4 given
                         "3 -120 0 0.003\n3 1 2 3\n240 240\n1 0 0\n",             // image size missing
                         "3 -120 0 0.003\n3 1 2 3\n240 x240\n1 0 0\n480 480\n",   // not a number
                         "3 -120 0 0.003\n3 1 2 3\n240 240\n1 0 0\n480.5 480\n",  // fractional size
                         "3 -120 0 0.003\n3 1 2 3\n240 240\n1 0 0\n4e15 480\n",   // beyond int (fuzz finding)
                         "3 -120 0 0.003\n3 1 2 3\n240 240\n0 1 0\n480 480\n"};   // singular affine
    for (const char* text : bad) {
        const std::string path = writeTemp("_bad_calib.txt", text);
        EXPECT_TRUE(throwsCvErrorNaming([&] { PolynomialCamera::readOCamCalib(path); }, path))
            << text;  // names the file
        std::remove(path.c_str());
    }
}

TEST(Omnicam_CameraModel, array_forms_equal_the_point_calls) {
    for (const Ptr<CameraModel>& cam : allModels()) {
        const Size s = cam->imageSize();
        // pixels on a grid over the whole image, corners included (some have no ray)
        Mat pixels(0, 2, CV_64F);
        for (int y = 0; y < s.height; y += 37)
            for (int x = 0; x < s.width; x += 41) pixels.push_back(Mat(Matx12d(x, y)));
        Mat bearings, valid;
        cam->unprojectPoints(pixels, bearings, valid);
        ASSERT_EQ(pixels.rows, bearings.rows);
        ASSERT_EQ(CV_8UC1, valid.type());
        for (int i = 0; i < pixels.rows; ++i) {
            Vec3d b;
            const bool ok = cam->unproject(Point2d(pixels.at<double>(i, 0), pixels.at<double>(i, 1)), b);
            EXPECT_EQ(ok ? 1 : 0, valid.at<uchar>(i)) << cam->name() << " pixel " << i;
            if (ok) EXPECT_EQ(0.0, cv::norm(Vec3d(bearings.ptr<double>(i)) - b)) << cam->name();
        }
        // project the valid bearings back, as N x 1 three-channel points, then as N x 3 CV_32F ones
        Mat points(0, 1, CV_64FC3), expected(0, 2, CV_64F);
        for (int i = 0; i < pixels.rows; ++i) {
            if (!valid.at<uchar>(i)) continue;
            const Vec3d point = Vec3d(bearings.ptr<double>(i)) * 2.0;
            points.push_back(point);
            Point2d px;
            ASSERT_TRUE(cam->project(point, px)) << cam->name();
            expected.push_back(Mat(Matx12d(px.x, px.y)));
        }
        Mat projected, projectedValid;
        cam->projectPoints(points, projected, projectedValid);
        ASSERT_EQ(expected.rows, projected.rows);
        EXPECT_EQ(0.0, cv::norm(projected, expected, NORM_INF)) << cam->name();
        EXPECT_EQ(projected.rows, countNonZero(projectedValid)) << cam->name();
        Mat asFloat;
        points.reshape(1).convertTo(asFloat, CV_32F);
        cam->projectPoints(asFloat, projected, projectedValid);
        EXPECT_LT(cv::norm(projected, expected, NORM_INF), 1e-3) << cam->name();  // float rounding of the points
    }
}

TEST(Omnicam_CameraModel, array_forms_reject_other_shapes) {
    const Ptr<CameraModel> cam = allModels()[0];
    Mat out, valid;
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { cam->projectPoints(Mat(4, 2, CV_64F), out, valid); }, "points must be an (N, 3)"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cam->projectPoints(Mat(4, 3, CV_32S), out, valid); }, "CV_32SC1"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { cam->unprojectPoints(Mat(4, 1, CV_64FC3), out, valid); },
                                    "pixels must be an (N, 2)"));
    cam->projectPoints(Mat(), out, valid);  // no points: empty outputs
    EXPECT_EQ(0, out.rows);
    EXPECT_EQ(0, valid.rows);
}

TEST(Omnicam_CameraModel, bad_parameters_are_rejected) {
    HyperbolicMirrorParams p = HyperbolicMirrorParams::standard();
    p.a = -1;
    EXPECT_THROW(HyperbolicCamera{p}, cv::Exception);
    EXPECT_THROW(PinholeCamera(0, 1, 0, 0, Size(2, 2)), cv::Exception);
    EXPECT_THROW(UnifiedCamera(-0.5, 1, 1, 0, 0, Size(2, 2)), cv::Exception);
    EXPECT_THROW(UnifiedCamera::fromOmnidir(Mat::eye(2, 2, CV_64F), Mat::zeros(1, 4, CV_64F), Mat::ones(1, 1, CV_64F),
                                            Size(4, 4)),
                 cv::Exception);
    HyperbolicCamera mirror;
    EXPECT_THROW(angleBetweenPixels(mirror, mirror.params().center, Point2d(300, 240)), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
