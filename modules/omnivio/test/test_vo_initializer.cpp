// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The VO's initialiser (src/vo_initializer.hpp) on exact rays of a known two-view motion.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/vo_initializer.hpp"

namespace opencv_test {
namespace {

/** Points around a camera that moves by `move` (no rotation) between a reference and later frames, and the
    initialiser (default options, no IMU) fed with their exact rays. */
struct InitializerRig {
    std::vector<cv::Vec3d> points;
    cv::Vec3d move;
    OmniVoOptions options;
    cv::omnivio::detail::VisionImuFusion fusion{options};
    cv::omnivio::detail::VoInitializer initializer{options, 0.005};
    cv::omnivio::detail::FeatureWindow window;
    std::vector<int64> outliers;
    int triangulated = -1;

    explicit InitializerRig(const cv::Vec3d& m) : move(m) {
        cv::RNG rng(7);
        for (int i = 0; i < 120; ++i) {
            const double azimuth = rng.uniform(0.0, 2 * CV_PI), distance = rng.uniform(2.0, 5.0);
            points.push_back(
                cv::Vec3d(distance * std::cos(azimuth), distance * std::sin(azimuth), rng.uniform(-1.0, 1.0)));
        }
        window.reset(256, options.window.windowLength);
    }

    /** One initialisation attempt with the camera at centre c, seeing the first `visible` points. */
    bool feed(double t, const cv::Vec3d& c, size_t visible = std::numeric_limits<size_t>::max()) {
        std::vector<TrackedFeature> tracked(std::min(visible, points.size()));
        std::vector<cv::Vec3d> bearings(tracked.size());
        for (size_t i = 0; i < tracked.size(); ++i) {
            tracked[i].id = (int64)i;
            bearings[i] = cv::normalize(points[i] - c);
        }
        VoFrameResult result;
        return initializer.tryInitialize({t, tracked, bearings}, window, fusion, outliers, triangulated, result);
    }
};

TEST(Omnivio_VoInitializer, two_view_model_recovers_the_motion_and_the_depths) {
    InitializerRig rig(cv::Vec3d(0.3, 0.1, 0));
    EXPECT_FALSE(rig.feed(0.0, cv::Vec3d()));
    ASSERT_EQ(1u, rig.window.frames.size());  // the reference
    ASSERT_TRUE(rig.feed(0.1, rig.move));
    ASSERT_EQ(2u, rig.window.frames.size());
    EXPECT_TRUE(rig.outliers.empty());  // exact rays: no outliers
    // Segment frame = the current camera, unit baseline: the reference sits at -move / |move|.
    const cv::Vec3d expected = -rig.move * (1.0 / cv::norm(rig.move));
    EXPECT_LT(cv::norm(rig.window.frames[0].c - expected), 1e-6);
    EXPECT_LT(cv::norm(rig.window.frames[0].R - cv::Matx33d::eye()), 1e-6);
    EXPECT_EQ(0.0, cv::norm(rig.window.frames[1].c));
    // Depths from the reference (the anchor) in baseline units; features near the direction of motion lack
    // triangulationParallaxDeg of parallax and stay without a depth.
    EXPECT_GT(rig.triangulated, (int)rig.points.size() / 2);
    int withDepth = 0;
    for (const WindowFeature& f : rig.window.features) {
        if (f.inverseDepth == 0) continue;
        ++withDepth;
        const double trueDistance = cv::norm(rig.points[(size_t)f.id]) / cv::norm(rig.move);
        EXPECT_NEAR(1.0 / trueDistance, f.inverseDepth, 1e-6) << f.id;
    }
    EXPECT_EQ(rig.triangulated, withDepth);
}

TEST(Omnivio_VoInitializer, waits_while_the_parallax_is_too_small) {
    InitializerRig rig(cv::Vec3d(0.002, 0, 0));  // far below 2 degrees of parallax at 2-5 m
    rig.feed(0.0, cv::Vec3d());
    EXPECT_FALSE(rig.feed(0.1, rig.move));
    EXPECT_EQ(2u, rig.window.frames.size());  // the candidate stays until the next frame replaces it
    EXPECT_FALSE(rig.feed(0.2, 2 * rig.move));
    EXPECT_EQ(2u, rig.window.frames.size());
    EXPECT_EQ(0.2, rig.window.frames[1].t);
}

TEST(Omnivio_VoInitializer, restarts_from_a_frame_that_lost_the_reference_features) {
    InitializerRig rig(cv::Vec3d(0.3, 0, 0));
    rig.feed(0.0, cv::Vec3d());
    // Fewer than initMinInliers / 2 of the reference's features are left: the frame becomes the new reference.
    EXPECT_FALSE(rig.feed(0.1, rig.move, rig.options.initMinInliers / 2 - 1));
    ASSERT_EQ(1u, rig.window.frames.size());
    EXPECT_EQ(0.1, rig.window.frames[0].t);
}

}  // namespace
}  // namespace opencv_test
