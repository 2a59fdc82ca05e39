// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The physical sensor model (issue #19): each effect against its analytic expectation, and bad options.
#include "test_precomp.hpp"
#include <opencv2/imgproc.hpp>
#include <functional>
#include <limits>

namespace opencv_test {
namespace {

// Only the effect under test: no lens blur, no vignetting, (almost) no noise unless a test sets it.
RenderOptions quietSensor(int supersample) {
    RenderOptions o;
    o.supersample = supersample;
    o.blurSigma = 0;
    o.vignetting = 0;
    o.sensor.enabled = true;
    o.sensor.electronsPerLevel = 1e9;  // shot noise 3e-5 grey levels
    o.sensor.readNoise = 0;
    return o;
}

// A bright room (constant texture) with a dark box filling the azimuths 0 to about 83 degrees.
SyntheticScene roomWithDarkSector() {
    SyntheticScene scene;
    scene.addBox(SceneBox::make(Vec3d(-4, -4, -3), Vec3d(4, 4, 3), Texture::CONSTANT, 0.9f, 0.0f, 1, true));
    scene.addBox(SceneBox::make(Vec3d(0.5, 0, -3), Vec3d(3.9, 3.9, 3), Texture::CONSTANT, 0.05f, 0.0f, 2, false));
    return scene;
}

// Poses turning about the camera z axis by `angle` radians across the exposure (K poses).
std::vector<StampedPose> yawing(double angle, int K) {
    std::vector<StampedPose> poses;
    for (int k = 0; k < K; ++k) {
        const double a = angle * ((k + 0.5) / K - 0.5);
        const Matx33d R(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
        poses.push_back(StampedPose::fromRotation(0, Vec3d(0, 0, 0), R));
    }
    return poses;
}

// Level of the image at angle phi on the circle of radius r about the centre (bilinear).
float levelAt(const Mat& image, const Point2d& centre, double r, double phi) {
    Mat patch;
    getRectSubPix(image, Size(1, 1),
                  Point2f((float)(centre.x + r * std::cos(phi)), (float)(centre.y + r * std::sin(phi))), patch, CV_32F);
    return patch.at<float>(0, 0);
}

TEST(Omnisim_SensorModel, motion_blur_smears_edges_along_the_motion_by_the_turned_arc) {
    // A yaw about the mirror axis rotates the image about its centre: the exposure of K poses turned by a_k is the
    // mean of the sharp image rotated by a_k (a box blur of r angle pixels along the circles), radially unchanged.
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(240));
    const int K = 16;
    RenderOptions o = quietSensor(4);
    o.sensor.exposureSamples = K;
    const OmniRenderer renderer(camera, o);
    const SyntheticScene scene = roomWithDarkSector();
    const Point2d c = camera.params().center;
    const double r = 0.5 * (camera.params().selfRadius + camera.rimImageRadius());
    const double angle = 0.2;  // the yaw turned during the exposure: a smear of r angle = 13 px here
    Mat sharp, blurred;
    renderer.renderExposure(scene, yawing(0, K), 1.0, sharp);
    renderer.renderExposure(scene, yawing(angle, K), 1.0, blurred);
    const int steps = 3600;
    double errPredicted = 0, errSharp = 0;
    for (int i = 0; i < steps; ++i) {
        const double phi = 2 * CV_PI * i / steps;
        double predicted = 0;  // the poses are symmetric about 0, so the sign of the image rotation does not matter
        for (int k = 0; k < K; ++k) predicted += levelAt(sharp, c, r, phi + angle * ((k + 0.5) / K - 0.5)) / K;
        const double b = levelAt(blurred, c, r, phi);
        errPredicted += std::abs(b - predicted) / steps;
        errSharp += std::abs(b - levelAt(sharp, c, r, phi)) / steps;
    }
    // A box blur of width w changes a step of height h by h w / 4 in total: two edges of about 150 levels,
    // w = 13 px, on a circle of 420 px give a mean of about 2.4 grey levels (measured 2.56).
    EXPECT_GT(errSharp, 1.8);
    EXPECT_LT(errPredicted, 0.1 * errSharp);
    // Radially nothing moves: the image mean stays.
    EXPECT_NEAR(mean(blurred, renderer.mask())[0], mean(sharp, renderer.mask())[0], 1.0);
}

TEST(Omnisim_SensorModel, noise_variance_follows_the_signal_in_electrons) {
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(240));
    RenderOptions o = quietSensor(1);
    o.sensor.electronsPerLevel = 4;
    o.sensor.readNoise = 8;
    const OmniRenderer renderer(camera, o);
    const SyntheticScene scene = SyntheticScene::create(SceneType::OFFICE_EIGHT, 3);
    const StampedPose pose = StampedPose::fromRotation(0, Vec3d(0.3, 0.2, 1.0), Matx33d::eye());
    Mat a, b;
    renderer.renderExposure(scene, {pose}, 1.0, a, nullptr, 1);
    renderer.renderExposure(scene, {pose}, 1.0, b, nullptr, 2);
    // Same signal, independent noise: var(a - b) / 2 per level bin against m / e + (read / e)^2 + 1/12.
    const int bins = 10;
    std::vector<double> sum(bins), sumSq(bins), level(bins);
    std::vector<int> count(bins);
    for (int y = 0; y < a.rows; ++y)
        for (int x = 0; x < a.cols; ++x) {
            if (!renderer.mask().at<uchar>(y, x)) continue;
            const double m = 0.5 * (a.at<uchar>(y, x) + b.at<uchar>(y, x)), d = a.at<uchar>(y, x) - b.at<uchar>(y, x);
            const int k = (int)(m / 20);
            if (k < 1 || k >= bins) continue;  // clear of 0 and of the saturation
            sum[k] += d;
            sumSq[k] += d * d;
            level[k] += m;
            ++count[k];
        }
    int checked = 0;
    for (int k = 1; k < bins; ++k) {
        if (count[k] < 1500) continue;
        const double m = level[k] / count[k], var = 0.5 * (sumSq[k] / count[k] - std::pow(sum[k] / count[k], 2));
        const double expected = m / 4 + std::pow(8.0 / 4, 2) + 1.0 / 12;
        EXPECT_NEAR(var, expected, 0.1 * expected) << "level " << m;
        ++checked;
    }
    EXPECT_GE(checked, 3);
}

TEST(Omnisim_SensorModel, auto_exposure_follows_a_brightness_step_with_its_lag) {
    SensorModel m;
    m.targetLevel = 110;
    m.exposureLag = 0.4;
    AutoExposure ae(m);
    EXPECT_DOUBLE_EQ(ae.gain(), 1.0);
    // The scene doubles in brightness: 220 grey levels at gain 1, so the gain should go to 0.5; the log gain error
    // decays as exp(-t / lag) (exactly, frame by frame).
    const double dt = 1.0 / 30, radiance = 220;
    for (int n = 1; n <= 60; ++n) {
        ae.update(radiance * ae.gain(), dt);
        const double expected = std::pow(0.5, 1 - std::exp(-n * dt / m.exposureLag));
        ASSERT_NEAR(ae.gain(), expected, 1e-12) << n;
    }
    // After one lag the frames are still e^-1 of the log error too bright: 220 * 0.5^(1 - 1/e) = 140.
    AutoExposure lagged(m);
    for (int n = 0; n < 12; ++n) lagged.update(radiance * lagged.gain(), dt);  // 12 frames = 0.4 s
    EXPECT_NEAR(radiance * lagged.gain(), 220 * std::pow(0.5, 1 - std::exp(-1.0)), 1e-9);
    // A black frame opens up to the largest gain; a lag of 0 jumps at once.
    for (int n = 0; n < 200; ++n) ae.update(0, dt);
    EXPECT_NEAR(ae.gain(), m.maxGain, 1e-5);
    m.exposureLag = 0;
    AutoExposure instant(m);
    instant.update(55, dt);
    EXPECT_DOUBLE_EQ(instant.gain(), 2.0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { instant.update(-1, dt); }, "meanLevel"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { instant.update(10, 0); }, "dt"));
}

TEST(Omnisim_SensorModel, the_mean_level_scales_with_the_gain_and_vignetting_follows_its_profile) {
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(160));
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 4);
    const StampedPose pose = StampedPose::fromRotation(0, Vec3d(-1.5, 0, 1.2), Matx33d::eye());
    RenderOptions flat = quietSensor(2), vignetted = quietSensor(2);
    vignetted.vignetting = 0.4;
    const OmniRenderer a(camera, flat), b(camera, vignetted);
    Mat imageA, imageB, imageA2;
    double meanA = 0, meanA2 = 0;
    a.renderExposure(scene, {pose}, 1.0, imageA, &meanA);
    a.renderExposure(scene, {pose}, 0.5, imageA2, &meanA2);
    EXPECT_NEAR(meanA2, 0.5 * meanA, 1e-9 * meanA);
    b.renderExposure(scene, {pose}, 1.0, imageB);
    // The ratio of the images is 1 - 0.4 (r / r_rim)^2 up to the 8-bit rounding.
    const Point2d c = camera.params().center;
    const double rim = camera.rimImageRadius();
    double worst = 0;
    int n = 0;
    for (int y = 0; y < imageA.rows; ++y)
        for (int x = 0; x < imageA.cols; ++x) {
            const double va = imageA.at<uchar>(y, x);
            if (!a.mask().at<uchar>(y, x) || va < 60) continue;
            const double r = std::hypot(x - c.x, y - c.y);
            const double expected = 1 - 0.4 * (r / rim) * (r / rim);
            worst = std::max(worst, std::abs(imageB.at<uchar>(y, x) / va - expected) * va);  // in grey levels
            ++n;
        }
    EXPECT_GT(n, 1000);
    EXPECT_LE(worst, 1.0);  // two roundings of half a level
}

TEST(Omnisim_SensorModel, bad_options_and_inputs_are_refused_naming_them) {
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(96));
    struct Case {
        const char* field;
        std::function<void(SensorModel&)> spoil;
    };
    const std::vector<Case> cases = {
        {"exposureTime", [](SensorModel& m) { m.exposureTime = -0.01; }},
        {"exposureSamples", [](SensorModel& m) { m.exposureSamples = 0; }},
        {"exposureSamples", [](SensorModel& m) { m.exposureSamples = 65; }},
        {"electronsPerLevel", [](SensorModel& m) { m.electronsPerLevel = 0; }},
        {"readNoise", [](SensorModel& m) { m.readNoise = std::numeric_limits<double>::quiet_NaN(); }},
        {"targetLevel", [](SensorModel& m) { m.targetLevel = 255; }},
        {"exposureLag", [](SensorModel& m) { m.exposureLag = -1; }},
        {"minGain", [](SensorModel& m) { m.minGain = 0; }},
        {"maxGain", [](SensorModel& m) { m.maxGain = 0.1; }},
    };
    for (const Case& c : cases) {
        RenderOptions o;
        c.spoil(o.sensor);
        EXPECT_TRUE(throwsCvErrorNaming([&] { OmniRenderer r(camera, o); }, c.field)) << c.field;
        EXPECT_TRUE(throwsCvErrorNaming([&] { AutoExposure ae(o.sensor); }, c.field)) << c.field;
    }
    const OmniRenderer renderer(camera, quietSensor(1));
    const SyntheticScene scene = roomWithDarkSector();
    Mat image;
    EXPECT_TRUE(throwsCvErrorNaming([&] { renderer.renderExposure(scene, {}, 1.0, image); }, "exposure"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { renderer.renderExposure(scene, yawing(0, 65), 1.0, image); }, "exposure"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { renderer.renderExposure(scene, yawing(0, 1), 0.0, image); }, "gain"));
}

TEST(Omnisim_SensorModel, is_off_by_default_so_the_legacy_frames_ignore_its_settings) {
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(96));
    const SyntheticScene scene = SyntheticScene::create(SceneType::OFFICE_EIGHT, 1);
    const StampedPose pose = StampedPose::fromRotation(0, Vec3d(0, 0, 1), Matx33d::eye());
    RenderOptions legacy, tweaked;
    EXPECT_FALSE(legacy.sensor.enabled);
    tweaked.sensor.readNoise = 50;
    tweaked.sensor.electronsPerLevel = 0.5;
    tweaked.sensor.exposureSamples = 9;
    Mat a, b;
    OmniRenderer(camera, legacy).render(scene, pose, a, nullptr, 3);
    OmniRenderer(camera, tweaked).render(scene, pose, b, nullptr, 3);
    EXPECT_EQ(cv::norm(a, b, NORM_INF), 0.0);
}

}  // namespace
}  // namespace opencv_test
