// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Map reuse on revisits (issue #13, src/revisit_anchors.hpp): the anchor selection and the near test on analytic
// poses, the covariance an anchor carries to a relocalised camera and the NIS on analytic cases, a relocalisation
// against a rendered anchor that corrects an injected heading error of the EKF, a wrong anchor rejected by the NIS
// gate, and the options' bad input.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/revisit_anchors.hpp"
#include "../src/vision_imu_fusion.hpp"
#include "../src/vo_initializer.hpp"

namespace opencv_test {
namespace {
using cv::omnivio::detail::anchorCovarianceAt;
using cv::omnivio::detail::poseNis;
using cv::omnivio::detail::RevisitAnchors;
using cv::omnivio::detail::RevisitMeasurement;

double yawOf(const cv::Matx33d& R) { return std::atan2(R(1, 0), R(0, 0)); }

cv::Matx33d yaw(double a) { return rotationFromVector(cv::Vec3d(0, 0, a)); }

double angleBetween(const cv::Matx33d& A, const cv::Matx33d& B) {
    cv::Vec3d w;
    cv::Rodrigues(A.t() * B, w);
    return cv::norm(w);
}

cv::Matx66d diagonal(double rotationVar, double positionVar) {
    cv::Matx66d P = cv::Matx66d::zeros();
    for (int i = 0; i < 3; ++i) {
        P(i, i) = rotationVar;
        P(3 + i, 3 + i) = positionVar;
    }
    return P;
}

/** The office scene seen by a camera whose poses are given in the EKF's world: that world is the scene's shifted by
    `offset` (the EKF's origin is where it started), so that the EKF's resting camera looks at the office from the
    middle of the figure-of-eight. */
struct RevisitScene {
    HyperbolicCamera camera = HyperbolicCamera(HyperbolicMirrorParams::standardForSize(320));
    RenderOptions renderOptions;
    SyntheticScene scene = SyntheticScene::create(SceneType::OFFICE_EIGHT, 0);
    cv::Vec3d offset;
    Mat mask;

    explicit RevisitScene(const cv::Vec3d& ekfCamera) {
        renderOptions.supersample = 1;
        mask = OmniRenderer(camera, renderOptions).mask();
        offset = Flight(SceneType::OFFICE_EIGHT).state(4.5).position - ekfCamera;
    }

    Mat render(const StampedPose& pose, Mat* depth, uint64 seed) const {
        const OmniRenderer renderer(camera, renderOptions);
        StampedPose inScene = pose;
        inScene.position += offset;
        Mat image;
        renderer.render(scene, inScene, image, depth, seed);
        return image;
    }

    /** The tracker's corners of the image at pose with their rendered depths: pixels and EKF-world points. */
    void map(const StampedPose& pose, Mat& image, std::vector<cv::Point2f>& pixels,
             std::vector<cv::Vec3d>& points) const {
        Mat depth;
        image = render(pose, &depth, 1);
        FeatureTracker tracker(FeatureTrackerOptions(), mask);
        for (const TrackedFeature& f : tracker.track(image)) {
            const float d = depth.at<float>(cvRound(f.pixel.y), cvRound(f.pixel.x));
            cv::Vec3d b;
            if (!(d > 0) || !camera.unproject(cv::Point2d(f.pixel), b)) continue;
            pixels.push_back(f.pixel);
            points.push_back(pose.position + pose.rotation() * (b * (double)d));
        }
    }
};

double radiansPerPixel() { return 2 * CV_PI / (CV_PI * 320 * 0.8); }  // about the mirror circle's circumference

RevisitOptions revisitOptions() {
    RevisitOptions o;
    o.enabled = true;
    return o;
}

/** A resting EKF with the camera of omni_sim's rig whose start does not fix the heading (yaw sigma 0.05 rad). */
struct RestingEkf {
    OmniVoOptions options;
    std::unique_ptr<cv::omnivio::detail::VisionImuFusion> fusion;

    RestingEkf() {
        options.useImu = true;
        Flight::cameraToBody(options.ekf.R_BC, options.ekf.t_BC);
        options.ekf.initialPositionSigma = 0.1;
        options.ekf.initialYawSigma = 0.05;
        fusion.reset(new cv::omnivio::detail::VisionImuFusion(options));
        cv::omnivio::detail::VoInitializer initializer(options, 0.005);
        double t = 0;
        for (; !fusion->ekf().isInitialized(); t += 0.005) initializer.feedImu(sample(t), fusion->ekf());
        for (const double end = t + 0.5; t < end; t += 0.005) fusion->propagate(sample(t));
    }
    static ImuSample sample(double t) {
        ImuSample s;
        s.t = t;
        s.acc = cv::Vec3d(0, 0, 9.81);
        return s;
    }
};

/** An anchor (its pose in the EKF's world with a small covariance) and the image of the true camera later. */
struct AnchorCase {
    RestingEkf ekf;
    StampedPose predicted, truth, anchor;
    RevisitScene scene;
    Mat anchorImage, queryImage;
    std::vector<cv::Point2f> pixels;
    std::vector<cv::Vec3d> points;

    /** The EKF's heading is headingError off the truth; the anchor was taken 0.18 m away, 10 s earlier. */
    explicit AnchorCase(double headingError) : predicted(ekf.fusion->ekf().cameraPose()), scene(predicted.position) {
        truth = StampedPose::fromRotation(predicted.t, predicted.position + cv::Vec3d(0.03, -0.02, 0.0),
                                          yaw(-headingError) * predicted.rotation());
        anchor =
            StampedPose::fromRotation(predicted.t - 10, truth.position + cv::Vec3d(0.15, 0.1, 0.0), truth.rotation());
        scene.map(anchor, anchorImage, pixels, points);
        queryImage = scene.render(truth, nullptr, 2);
    }
};

TEST(Omnivio_RevisitAnchors, anchor_selection_follows_the_sigmas_the_spacing_and_the_count) {
    const AnchorCase c(0.0);
    RevisitOptions o = revisitOptions();
    o.maxAnchors = 2;
    RevisitAnchors anchors(c.scene.camera, o, 3 * radiansPerPixel(), 2 * radiansPerPixel(), 200);
    const cv::Matx66d small = diagonal(1e-4, 1e-4);  // 0.01 rad, 0.01 m
    EXPECT_TRUE(anchors.wantsAnchor(c.anchor, small));
    EXPECT_FALSE(anchors.wantsAnchor(c.anchor, diagonal(1e-4, 0.06 * 0.06)));  // position sigma 0.06 > 0.05 m
    EXPECT_FALSE(anchors.wantsAnchor(c.anchor, diagonal(0.03 * 0.03, 1e-4)));  // rotation sigma 0.03 > 0.02 rad
    ASSERT_TRUE(anchors.addAnchor(c.anchorImage, c.anchor, small, c.pixels, c.points));
    EXPECT_EQ(1u, anchors.size());
    StampedPose other = c.anchor;
    other.position += cv::Vec3d(0.5, 0, 0);  // within the 0.6 m spacing
    EXPECT_FALSE(anchors.wantsAnchor(other, small));
    other.position += cv::Vec3d(0.2, 0, 0);
    EXPECT_TRUE(anchors.wantsAnchor(other, small));
    ASSERT_TRUE(anchors.addAnchor(c.anchorImage, other, small, c.pixels, c.points));
    other.position += cv::Vec3d(5, 0, 0);
    EXPECT_FALSE(anchors.wantsAnchor(other, small));  // maxAnchors reached
    // Anchors are taken within 4 s of the first one only.
    o.maxAnchors = 3;
    RevisitAnchors early(c.scene.camera, o, 3 * radiansPerPixel(), 2 * radiansPerPixel(), 200);
    ASSERT_TRUE(early.addAnchor(c.anchorImage, c.anchor, small, c.pixels, c.points));
    other.t = c.anchor.t + 3.9;
    EXPECT_TRUE(early.wantsAnchor(other, small));
    other.t = c.anchor.t + 4.1;
    EXPECT_FALSE(early.wantsAnchor(other, small));
    // Too few points for an anchor: nothing stored.
    const std::vector<cv::Point2f> few(c.pixels.begin(), c.pixels.begin() + 10);
    const std::vector<cv::Vec3d> fewPoints(c.points.begin(), c.points.begin() + 10);
    EXPECT_FALSE(anchors.addAnchor(c.anchorImage, other, small, few, fewPoints));
    EXPECT_EQ(2, anchors.stats().anchors);
}

TEST(Omnivio_RevisitAnchors, near_test_needs_age_distance_and_viewing_direction) {
    const AnchorCase c(0.0);
    const RevisitOptions o = revisitOptions();  // 0.5 m, 30 degrees, 5 s
    RevisitAnchors anchors(c.scene.camera, o, 3 * radiansPerPixel(), 2 * radiansPerPixel(), 200);
    EXPECT_EQ(-1, anchors.nearAnchor(c.anchor));  // none yet
    ASSERT_TRUE(anchors.addAnchor(c.anchorImage, c.anchor, diagonal(1e-6, 1e-6), c.pixels, c.points));
    StampedPose p = c.anchor;
    p.t += 4.9;
    EXPECT_EQ(-1, anchors.nearAnchor(p));  // the same pass
    p.t += 0.2;
    EXPECT_EQ(0, anchors.nearAnchor(p));
    p.position += cv::Vec3d(0.3, 0.3, 0.2);  // 0.47 m
    EXPECT_EQ(0, anchors.nearAnchor(p));
    p.position += cv::Vec3d(0.05, 0, 0);  // 0.51 m
    EXPECT_EQ(-1, anchors.nearAnchor(p));
    p.position = c.anchor.position;
    p = StampedPose::fromRotation(p.t, p.position, yaw(0.5) * c.anchor.rotation());  // 28.6 degrees
    EXPECT_EQ(0, anchors.nearAnchor(p));
    p = StampedPose::fromRotation(p.t, p.position, yaw(0.55) * c.anchor.rotation());  // 31.5 degrees
    EXPECT_EQ(-1, anchors.nearAnchor(p));
    // Attempts: every attemptInterval (3) frames.
    EXPECT_TRUE(anchors.attemptDue(10));
    EXPECT_FALSE(anchors.attemptDue(11));
    EXPECT_FALSE(anchors.attemptDue(12));
    EXPECT_TRUE(anchors.attemptDue(13));
    EXPECT_EQ(2, anchors.stats().attempts);
}

TEST(Omnivio_RevisitAnchors, anchor_covariance_and_nis_on_analytic_cases) {
    const StampedPose anchor = StampedPose::fromRotation(0, cv::Vec3d(1, 2, 1), cv::Matx33d::eye());
    const cv::Matx66d P = diagonal(1e-4, 4e-4);
    // At the anchor itself the covariance is the anchor's.
    EXPECT_LT(cv::norm(anchorCovarianceAt(anchor, P, anchor) - P), 1e-15);
    // One metre along x: a yaw error of the map (sigma 0.01) moves the camera along y by 0.01 m.
    cv::Matx66d yawOnly = cv::Matx66d::zeros();
    yawOnly(2, 2) = 1e-4;
    const StampedPose there = StampedPose::fromRotation(0, anchor.position + cv::Vec3d(1, 0, 0), yaw(0.7));
    const cv::Matx66d Q = anchorCovarianceAt(anchor, yawOnly, there);
    EXPECT_NEAR(1e-4, Q(4, 4), 1e-12);
    EXPECT_NEAR(0, Q(3, 3), 1e-12);
    EXPECT_NEAR(1e-4, Q(2, 2), 1e-12);  // the yaw is the camera's yaw whatever its heading
    // NIS: 0.3 m along x against a summed sigma of 0.1 m: 9; a rotation of 0.02 rad against 0.01 rad: 4.
    const StampedPose predicted = StampedPose::fromRotation(0, cv::Vec3d(), cv::Matx33d::eye());
    const cv::Matx66d half = diagonal(0.5e-4, 0.5e-2);
    EXPECT_NEAR(9.0, poseNis(predicted, half, cv::Matx33d::eye(), cv::Vec3d(0.3, 0, 0), half), 1e-9);
    EXPECT_NEAR(4.0, poseNis(predicted, half, yaw(0.02), cv::Vec3d(), half), 1e-9);
}

TEST(Omnivio_RevisitAnchors, relocalisation_against_an_anchor_corrects_an_injected_heading_error) {
    const double headingError = 0.04;  // rad: what the 320 px VO drifted by on the eight (FlyPi seed 100)
    AnchorCase c(headingError);
    const RevisitOptions o = revisitOptions();
    RevisitAnchors anchors(c.scene.camera, o, 3 * radiansPerPixel(), 2 * radiansPerPixel(), 200);
    ASSERT_TRUE(anchors.addAnchor(c.anchorImage, c.anchor, diagonal(1e-6, 1e-4), c.pixels, c.points));
    ASSERT_EQ(0, anchors.nearAnchor(c.predicted));
    RevisitMeasurement m;
    ASSERT_TRUE(anchors.relocalize(0, c.queryImage, c.predicted, m));
    EXPECT_LT(angleBetween(m.R_WC, c.truth.rotation()), 0.005);
    EXPECT_LT(cv::norm(m.c_W - c.truth.position), 0.03);
    cv::omnivio::detail::VisionImuFusion& fusion = *c.ekf.fusion;
    const double nis = poseNis(c.predicted, fusion.cameraCovariance(), m.R_WC, m.c_W, m.covariance);
    EXPECT_TRUE(anchors.passesGate(nis)) << nis;
    ASSERT_TRUE(fusion.updateCameraPose(m.R_WC, m.c_W, m.covariance));
    const StampedPose after = fusion.ekf().cameraPose();
    const double yawErrorBefore = std::abs(yawOf(c.predicted.rotation() * c.truth.rotation().t()));
    const double yawErrorAfter = std::abs(yawOf(after.rotation() * c.truth.rotation().t()));
    std::cout << "heading error " << yawErrorBefore << " -> " << yawErrorAfter << " rad, NIS " << nis << ", "
              << m.inliers << " inliers of " << m.matched << std::endl;
    EXPECT_NEAR(headingError, yawErrorBefore, 1e-6);
    EXPECT_LT(yawErrorAfter, 0.01);
    EXPECT_LT(cv::norm(after.position - c.truth.position), 0.03);
}

TEST(Omnivio_RevisitAnchors, a_wrong_anchor_gives_a_pose_that_the_nis_gate_rejects) {
    AnchorCase c(0.0);
    // The anchor's map and pose turned by 5 degrees about its centre and moved by 0.5 m, with a small covariance:
    // the relocalisation is self-consistent but in the wrong frame, 5 sigmas of the EKF's position away.
    const cv::Matx33d turn = yaw(5 * CV_PI / 180);
    const cv::Vec3d shift(0.5, 0, 0);
    std::vector<cv::Vec3d> wrong;
    for (const cv::Vec3d& X : c.points) wrong.push_back(c.anchor.position + shift + turn * (X - c.anchor.position));
    const StampedPose wrongAnchor =
        StampedPose::fromRotation(c.anchor.t, c.anchor.position + shift, turn * c.anchor.rotation());
    RevisitOptions o = revisitOptions();
    o.nearDistance = 1.0;
    o.nearAngleDeg = 40;
    RevisitAnchors anchors(c.scene.camera, o, 3 * radiansPerPixel(), 2 * radiansPerPixel(), 200);
    ASSERT_TRUE(anchors.addAnchor(c.anchorImage, wrongAnchor, diagonal(1e-6, 1e-4), c.pixels, wrong));
    RevisitMeasurement m;
    ASSERT_TRUE(anchors.relocalize(0, c.queryImage, c.predicted, m));
    EXPECT_GT(angleBetween(m.R_WC, c.truth.rotation()), 0.07);  // the wrong frame's pose
    EXPECT_GT(cv::norm(m.c_W - c.truth.position), 0.4);
    const double nis = poseNis(c.predicted, c.ekf.fusion->cameraCovariance(), m.R_WC, m.c_W, m.covariance);
    EXPECT_GT(nis, revisitOptions().chi2Gate);
    EXPECT_FALSE(anchors.passesGate(nis));
    anchors.count(nis, false);
    EXPECT_EQ(1, anchors.stats().rejected);
    EXPECT_EQ(0, anchors.stats().accepted);
    EXPECT_EQ(1, anchors.stats().posed);
}

TEST(Omnivio_RevisitAnchors, bad_options_are_rejected_naming_them) {
    auto bad = [](const std::function<void(RevisitOptions&)>& set, const char* field) {
        OmniVoOptions o;
        o.revisit.enabled = true;
        set(o.revisit);
        return throwsCvErrorNaming([&] { o.validate(); }, field, cv::Error::StsBadArg);
    };
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.maxAnchors = 0; }, "maxAnchors"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.anchorSpacing = -1; }, "anchorSpacing"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.anchorMaxPositionSigma = std::nan(""); }, "anchorMaxPositionSigma"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.anchorMaxRotationSigma = 0; }, "anchorMaxRotationSigma"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.anchorMinPoints = 5; }, "anchorMinPoints"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.anchorWindowSeconds = 0; }, "anchorWindowSeconds"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.nearDistance = 0; }, "nearDistance"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.nearAngleDeg = 181; }, "nearAngleDeg"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.minAnchorAgeSeconds = -1; }, "minAnchorAgeSeconds"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.attemptInterval = 0; }, "attemptInterval"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.minInliers = 5; }, "minInliers"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.covarianceScale = 0; }, "covarianceScale"));
    EXPECT_TRUE(bad([](RevisitOptions& r) { r.chi2Gate = -3; }, "chi2Gate"));
    OmniVoOptions off;  // off: its fields are not used, so not checked
    off.revisit.maxAnchors = 0;
    EXPECT_NO_THROW(off.validate());
    const StampedPose p;
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { poseNis(p, cv::Matx66d::zeros(), cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::zeros()); },
        "covariance"));
    const RevisitScene scene((cv::Vec3d()));
    RevisitAnchors anchors(scene.camera, revisitOptions(), 0.01, 0.005, 10);
    const std::vector<cv::Point2f> pixels(3);
    const std::vector<cv::Vec3d> points(2);
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { anchors.addAnchor(Mat(320, 320, CV_8UC1, cv::Scalar(0)), p, cv::Matx66d::eye(), pixels, points); },
        "points"));
    RevisitOptions badGate = revisitOptions();
    badGate.chi2Gate = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { RevisitAnchors(scene.camera, badGate, 0.01, 0.005, 10); }, "chi2Gate"));
}

}  // namespace
}  // namespace opencv_test
