// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Rendered frames against the camera model: scene points appear where the model projects them.
#include "test_precomp.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

HyperbolicMirrorParams smallMirror(int size) { return HyperbolicMirrorParams::standardForSize(size); }

RenderOptions exactOptions(int supersample) {
    RenderOptions o;
    o.supersample = supersample;
    o.blurSigma = 0;
    o.vignetting = 0;
    o.noiseSigma = 0;
    return o;
}

SceneBox makeBox(Vec3d lo, Vec3d hi, Texture t, float brightness, float contrast, bool inside) {
    return SceneBox::make(lo, hi, t, brightness, contrast, 3, inside);
}

TEST(Omnisim_Renderer, small_cube_appears_where_the_model_projects_it) {
    const HyperbolicCamera camera(smallMirror(240));
    const OmniRenderer renderer(camera, exactOptions(4));
    const PolynomialCamera fitted = PolynomialCamera::fitToModel(
        camera, camera.params().center, Vec2d(camera.params().selfRadius + 1, camera.rimImageRadius() - 1), 4);
    const Vec3d centres[] = {Vec3d(1.2, 0.3, -0.2), Vec3d(-0.5, -1.0, 0.0), Vec3d(0.2, 1.4, -0.9)};
    for (const Vec3d& c : centres) {
        SyntheticScene scene;
        scene.addBox(makeBox(Vec3d(-4, -4, -3), Vec3d(4, 4, 3), Texture::CONSTANT, 0.9f, 0.0f, true));
        scene.addBox(
            makeBox(c - Vec3d(0.03, 0.03, 0.03), c + Vec3d(0.03, 0.03, 0.03), Texture::CONSTANT, 0.0f, 0.0f, false));
        Mat image;
        renderer.render(scene, StampedPose(), image);
        // Darkness-weighted centroid of the cube's image (walls are >= 0.9 * 0.55 * 255 = 126 after shading).
        double sw = 0, sx = 0, sy = 0;
        for (int y = 0; y < image.rows; ++y)
            for (int x = 0; x < image.cols; ++x) {
                if (!renderer.mask().at<uchar>(y, x)) continue;
                const double w = std::max(0.0, 100.0 - image.at<uchar>(y, x));
                sw += w;
                sx += w * x;
                sy += w * y;
            }
        ASSERT_GT(sw, 0) << c;
        const Point2d centroid(sx / sw, sy / sw);
        Point2d expected, viaFit;
        ASSERT_TRUE(camera.project(c, expected));
        ASSERT_TRUE(fitted.project(c, viaFit));
        EXPECT_LT(cv::norm(centroid - expected), 0.3) << c;
        EXPECT_LT(cv::norm(centroid - viaFit), 0.5) << c;  // the fitted polynomial sees the same pixel
    }
}

double bilinear(const Mat& img, Point2d p) {
    const int x = (int)std::floor(p.x), y = (int)std::floor(p.y);
    const double a = p.x - x, b = p.y - y;
    auto at = [&](int yy, int xx) { return (double)img.at<uchar>(yy, xx); };
    return (1 - a) * (1 - b) * at(y, x) + a * (1 - b) * at(y, x + 1) + (1 - a) * b * at(y + 1, x) +
           a * b * at(y + 1, x + 1);
}

TEST(Omnisim_Renderer, texture_of_scene_surface_points_appears_at_their_projection) {
    const HyperbolicCamera camera(smallMirror(320));
    const OmniRenderer renderer(camera, exactOptions(1));
    SyntheticScene scene;
    const Vec3d lo(-3, -2.5, -1.2), hi(2.5, 3, 1.8);
    scene.addBox(makeBox(lo, hi, Texture::NOISE, 0.5f, 0.8f, true));
    const Vec3d position(0.3, -0.2, 0.1);
    Matx33d R;
    Rodrigues(Vec3d(0.05, -0.08, 0.7), R);
    const StampedPose pose = StampedPose::fromRotation(0, position, R);
    Mat image;
    renderer.render(scene, pose, image);
    RNG rng(9);
    double errCorrect = 0, errShifted = 0;
    int n = 0;
    while (n < 300) {
        // A point on one of the four walls (outward normal as seen from inside: towards the centre).
        const int wall = rng.uniform(0, 4), axis = wall / 2;
        Vec3d p = rv::uniformVec(rng, Vec3d(lo), Vec3d(hi));
        p[axis] = wall % 2 ? hi[axis] : lo[axis];
        Point2d px;
        if (!camera.worldToImage(p, pose.position, pose.rotation(), px)) continue;
        if (!camera.isValidPixel(px + Point2d(6, 0)) || !camera.isValidPixel(px - Point2d(1, 1)) ||
            !camera.isValidPixel(px + Point2d(1, 1)))
            continue;
        const double expected = 255.0 * scene.textureAt(p) * SyntheticScene::faceShade(axis, wall % 2 ? -1 : 1);
        errCorrect += std::abs(bilinear(image, px) - expected);
        errShifted += std::abs(bilinear(image, px + Point2d(5, 0)) - expected);
        ++n;
    }
    errCorrect /= n;
    errShifted /= n;
    EXPECT_LT(errCorrect, 8.0);               // grey levels; texture detail below a pixel remains
    EXPECT_LT(errCorrect, 0.4 * errShifted);  // a model off by 5 px would be clearly worse
}

TEST(Omnisim_Renderer, image_formation_mask_and_depth) {
    const HyperbolicCamera camera(smallMirror(160));
    RenderOptions o;
    const OmniRenderer renderer(camera, o);
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 1);
    const Flight flight(SceneType::INDOOR);
    const FlightState st = flight.state(5.0);
    Mat image, depth;
    renderer.render(scene, StampedPose::fromRotation(5.0, st.position, st.R), image, &depth, 7);
    ASSERT_EQ(image.type(), CV_8U);
    ASSERT_EQ(image.size(), Size(160, 160));
    const Mat& mask = renderer.mask();
    int outsideOdd = 0;  // outside the mask only black (rim) or the dark camera body (18)
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x)
            if (!mask.at<uchar>(y, x) && image.at<uchar>(y, x) != 0 && image.at<uchar>(y, x) != 18) ++outsideOdd;
    EXPECT_EQ(outsideOdd, 0);
    Mat copy;
    renderer.render(scene, StampedPose::fromRotation(5.0, st.position, st.R), copy, nullptr, 7);
    Scalar mean, stddev;
    meanStdDev(copy, mean, stddev, mask);
    EXPECT_GT(stddev[0], 15.0);  // textured, not blank
    // Rim and self-reflection masked: mask area is the annulus of the model.
    const double rim = camera.rimImageRadius() - 1, inner = camera.params().selfRadius + 1;
    EXPECT_NEAR(countNonZero(mask), CV_PI * (rim * rim - inner * inner), 0.03 * CV_PI * rim * rim);
    // Depths inside the room: positive and below its diagonal.
    double dmin, dmax;
    minMaxLoc(depth, &dmin, &dmax, nullptr, nullptr, mask);
    EXPECT_GT(dmin, 0.05);
    EXPECT_LT(dmax, std::sqrt(9.0 * 9 + 9 * 9 + 3 * 3));
    // Different seeds give different layouts and textures.
    Mat other;
    renderer.render(SyntheticScene::create(SceneType::INDOOR, 2), StampedPose::fromRotation(5.0, st.position, st.R),
                    other);
    EXPECT_GT(cv::norm(copy, other, NORM_L1) / countNonZero(mask), 5.0);
    RenderOptions bad;
    bad.supersample = 0;
    EXPECT_THROW(OmniRenderer(camera, bad), cv::Exception);
    SyntheticScene empty;
    EXPECT_THROW(renderer.render(empty, StampedPose(), image), cv::Exception);
    SceneBox inverted;
    inverted.lo = Vec3d(1, 0, 0);
    inverted.hi = Vec3d(0, 1, 1);
    EXPECT_THROW(empty.addBox(inverted), cv::Exception);
}

TEST(Omnisim_Renderer, image_and_ray_table_past_their_limit_are_refused_naming_it) {
    // checked before the ray table is allocated: these would take 1.5 GiB and 3 GiB
    RenderOptions two;
    two.supersample = 2;
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { OmniRenderer r(omnicam::HyperbolicCamera(omnicam::HyperbolicMirrorParams::standardForSize(4097)), two); },
        "kMaxRenderPixels"));
    RenderOptions four;
    four.supersample = 4;
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            OmniRenderer r(omnicam::HyperbolicCamera(omnicam::HyperbolicMirrorParams::standardForSize(4096)), four);
        },
        "kMaxRenderRays"));
    RenderOptions one;
    one.supersample = 1;
    EXPECT_NO_THROW(OmniRenderer(omnicam::HyperbolicCamera(omnicam::HyperbolicMirrorParams::standardForSize(64)), one));
}

}  // namespace
}  // namespace opencv_test
