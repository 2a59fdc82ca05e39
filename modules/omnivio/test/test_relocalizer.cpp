// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The relocalisation after a blackout (issue #17): the bearing-vector absolute pose (src/absolute_pose.hpp) on exact
// synthetic cases, and the relocaliser (src/relocalizer.hpp) on a rendered map with a perturbed prediction.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/relocalizer.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {
using cv::omnivio::detail::AbsolutePose;
using cv::omnivio::detail::estimateAbsolutePose;
using cv::omnivio::detail::Relocalization;
using cv::omnivio::detail::Relocalizer;

double rotationErrorDeg(const cv::Matx33d& A, const cv::Matx33d& B) {
    cv::Vec3d w;
    cv::Rodrigues(A.t() * B, w);
    return cv::norm(w) * 180 / CV_PI;
}

/** Points all around a camera (the full sphere of directions: more than a hemisphere, where a pinhole PnP is not
    valid), the bearings a camera at (R, c) sees of them, the last `outliers` of them replaced by random directions. */
struct AbsoluteCase {
    cv::Matx33d R = rotationFromVector(cv::Vec3d(0.3, -0.5, 1.9));
    cv::Vec3d c = cv::Vec3d(0.7, -1.2, 0.4);
    std::vector<cv::Vec3d> points, bearings;

    AbsoluteCase(int count, int outliers, double noiseRad) {
        cv::RNG rng(11);
        for (int i = 0; i < count; ++i) {
            const cv::Vec3d direction = cv::normalize(rv::gaussianVec3(rng, 1));
            points.push_back(c + direction * rng.uniform(1.5, 6.0));
            cv::Vec3d b = R.t() * (points.back() - c);
            b = cv::normalize(b) + rv::gaussianVec3(rng, noiseRad);
            if (i >= count - outliers) b = rv::gaussianVec3(rng, 1);
            bearings.push_back(cv::normalize(b));
        }
    }
};

TEST(Omnivio_AbsolutePose, exact_bearings_all_around_give_the_pose) {
    const AbsoluteCase rig(40, 0, 0.0);
    AbsolutePose pose;
    ASSERT_TRUE(estimateAbsolutePose(rig.bearings, rig.points, 1e-3, 1e-3, 100, pose));
    EXPECT_EQ(40, pose.inlierCount);
    EXPECT_LT(cv::norm(pose.c_W - rig.c), 1e-6);
    EXPECT_LT(rotationErrorDeg(pose.R_WC, rig.R), 1e-4);
}

TEST(Omnivio_AbsolutePose, outliers_are_found_and_the_covariance_matches_the_noise) {
    const double noise = 2e-3;  // rad per axis
    const AbsoluteCase rig(60, 15, noise);
    AbsolutePose pose;
    ASSERT_TRUE(estimateAbsolutePose(rig.bearings, rig.points, 4 * noise, noise, 300, pose));
    int wrong = 0;
    for (int i = 0; i < 60; ++i) wrong += pose.inliers[i] != (i < 45 ? 1 : 0);
    EXPECT_LE(wrong, 2);
    // The error is within 4 sigmas of the covariance the information gives, and that sigma is small but not zero.
    for (int k = 0; k < 3; ++k) {
        const double sigma = std::sqrt(pose.covariance(3 + k, 3 + k));
        EXPECT_GT(sigma, 1e-5);
        EXPECT_LT(sigma, 0.05);
        EXPECT_LT(std::abs(pose.c_W[k] - rig.c[k]), 4 * sigma) << k;
    }
    EXPECT_LT(rotationErrorDeg(pose.R_WC, rig.R), 0.5);
}

TEST(Omnivio_AbsolutePose, bad_input_is_rejected_naming_it) {
    const AbsoluteCase rig(10, 0, 0.0);
    AbsolutePose pose;
    std::vector<cv::Vec3d> points = rig.points, bearings = rig.bearings;
    auto solve = [&](double threshold, double sigma, int iterations) {
        estimateAbsolutePose(bearings, points, threshold, sigma, iterations, pose);
    };
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(0, 1e-3, 10); }, "thresholdRad"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(2.0, 1e-3, 10); }, "thresholdRad"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 0, 10); }, "sigmaRad"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 1e-3, 0); }, "maxIterations"));
    points.pop_back();
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 1e-3, 10); }, "points"));
    points.resize(3);
    bearings.resize(3);
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 1e-3, 10); }, ">= 4"));
    points = rig.points;
    bearings = rig.bearings;
    bearings[2] *= 2.0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 1e-3, 10); }, "bearings[2]"));
    bearings = rig.bearings;
    points[4][1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(throwsCvErrorNaming([&] { solve(1e-3, 1e-3, 10); }, "points[4]"));
}

/** Two rendered office frames 0.5 s apart; the map: the tracker's corners of the first with their rendered depths
    (the world points of the truth). */
struct RenderedMap {
    HyperbolicCamera camera = HyperbolicCamera(HyperbolicMirrorParams::standardForSize(320));
    Mat mask, mapImage, queryImage;
    StampedPose mapPose, queryPose;
    std::vector<cv::Point2f> pixels;
    std::vector<cv::Vec3d> points;

    RenderedMap() {
        RenderOptions ro;
        ro.supersample = 1;
        const OmniRenderer renderer(camera, ro);
        mask = renderer.mask();
        const SyntheticScene scene = SyntheticScene::create(SceneType::OFFICE_EIGHT, 0);
        const Flight flight(SceneType::OFFICE_EIGHT);
        cv::Matx33d R_BC;
        cv::Vec3d t_BC;
        Flight::cameraToBody(R_BC, t_BC);
        auto poseAt = [&](double t) {
            const FlightState st = flight.state(t);
            return StampedPose::fromRotation(t, st.position + st.R * t_BC, st.R * R_BC);
        };
        mapPose = poseAt(4.5);
        queryPose = poseAt(5.0);
        Mat depth;
        renderer.render(scene, mapPose, mapImage, &depth, 1);
        renderer.render(scene, queryPose, queryImage, nullptr, 2);
        FeatureTracker tracker(FeatureTrackerOptions(), mask);
        for (const TrackedFeature& f : tracker.track(mapImage)) {
            const float d = depth.at<float>(cvRound(f.pixel.y), cvRound(f.pixel.x));
            cv::Vec3d b;
            if (!(d > 0) || !camera.unproject(cv::Point2d(f.pixel), b)) continue;
            pixels.push_back(f.pixel);
            points.push_back(mapPose.position + mapPose.rotation() * (b * (double)d));
        }
    }
};

const RenderedMap& renderedMap() {
    static const RenderedMap map;
    return map;
}

Relocalizer relocalizerFor(const RenderedMap& m) {
    const double radPerPx = 2 * CV_PI / (CV_PI * 320 * 0.8);  // about the mirror circle's circumference
    return Relocalizer(m.camera, 3 * radPerPx, 2 * radPerPx, 8, 200);
}

TEST(Omnivio_Relocalizer, perturbed_prediction_is_pulled_back_to_the_rendered_truth) {
    const RenderedMap& m = renderedMap();
    ASSERT_GE(m.points.size(), 40u);
    Relocalizer relocalizer = relocalizerFor(m);
    relocalizer.remember(4.5, m.mapImage, m.pixels, m.points);
    ASSERT_GE(relocalizer.mapSize(), 20u);
    // What 0.5 s of IMU-only propagation could leave: 0.2 m and 3 degrees off.
    StampedPose predicted = m.queryPose;
    predicted.position += cv::Vec3d(0.12, -0.1, 0.12);
    predicted = StampedPose::fromRotation(predicted.t, predicted.position,
                                          m.queryPose.rotation() * rotationFromVector(cv::Vec3d(0, 0, 0.05)));
    Relocalization found;
    ASSERT_TRUE(relocalizer.relocalize(m.queryImage, predicted, found));
    std::cout << "relocalised: " << found.pose.inlierCount << " inliers of " << found.matched << " matches ("
              << found.predicted << " predicted), error " << cv::norm(found.pose.c_W - m.queryPose.position) << " m, "
              << rotationErrorDeg(found.pose.R_WC, m.queryPose.rotation()) << " deg" << std::endl;
    EXPECT_LT(cv::norm(found.pose.c_W - m.queryPose.position), 0.05);
    EXPECT_LT(rotationErrorDeg(found.pose.R_WC, m.queryPose.rotation()), 1.0);
}

TEST(Omnivio_Relocalizer, an_unrelated_image_or_no_map_gives_no_pose) {
    const RenderedMap& m = renderedMap();
    Relocalizer relocalizer = relocalizerFor(m);
    Relocalization found;
    EXPECT_FALSE(relocalizer.relocalize(m.queryImage, m.queryPose, found));  // no map yet
    relocalizer.remember(4.5, m.mapImage, m.pixels, m.points);
    cv::Mat noise(m.queryImage.size(), CV_8UC1);
    cv::randu(noise, 0, 256);
    EXPECT_FALSE(relocalizer.relocalize(noise, m.queryPose, found));
    relocalizer.forget();
    EXPECT_FALSE(relocalizer.hasMap());
}

TEST(Omnivio_Relocalizer, bad_input_is_rejected_naming_it) {
    const RenderedMap& m = renderedMap();
    EXPECT_TRUE(throwsCvErrorNaming([&] { Relocalizer(m.camera, 0, 1e-3, 8, 10); }, "thresholdRad"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { Relocalizer(m.camera, 1e-2, -1, 8, 10); }, "sigmaRad"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { Relocalizer(m.camera, 1e-2, 1e-3, 5, 10); }, "minInliers"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { Relocalizer(m.camera, 1e-2, 1e-3, 8, 0); }, "iterations"));
    Relocalizer relocalizer = relocalizerFor(m);
    std::vector<cv::Vec3d> fewer(m.points.begin(), m.points.end() - 1);
    EXPECT_TRUE(throwsCvErrorNaming([&] { relocalizer.remember(0, m.mapImage, m.pixels, fewer); }, "points"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { relocalizer.remember(0, cv::Mat(), m.pixels, m.points); }, "image"));
    Relocalization found;
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { relocalizer.relocalize(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), m.queryPose, found); }, "image"));
}

}  // namespace
}  // namespace opencv_test
