// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The VO's vision-IMU fusion policy (src/vision_imu_fusion.hpp): gating, restarts and giving up.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/vision_imu_fusion.hpp"
#include "../src/vo_initializer.hpp"

namespace opencv_test {
namespace {

/** A fusion whose EKF was initialised at rest (1 s of an ideal IMU, gravity along z) by the initialiser. */
struct RestingFusion {
    OmniVoOptions options;
    std::unique_ptr<cv::omnivio::detail::VisionImuFusion> fusion;
    double t = 0;

    explicit RestingFusion(int maxGated, int maxRestarts) {
        options.useImu = true;
        options.maxGatedUpdates = maxGated;
        options.maxFusionRestarts = maxRestarts;
        fusion.reset(new cv::omnivio::detail::VisionImuFusion(options));
        cv::omnivio::detail::VoInitializer initializer(options, 0.005);
        for (; !fusion->ekf().isInitialized(); t += 0.005) initializer.feedImu(sample(t), fusion->ekf());
    }
    static ImuSample sample(double t) {
        ImuSample s;
        s.t = t;
        s.acc = cv::Vec3d(0, 0, 9.81);
        return s;
    }
    /** The robot stays at rest for dt seconds. */
    void rest(double dt) {
        for (const double end = t + dt; t < end; t += 0.005) fusion->propagate(sample(t));
    }
};

/** The reference frame of a segment started at rest: where the current camera is (no baseline). */
cv::omnivio::WindowFrame atReference() { return cv::omnivio::WindowFrame(); }

TEST(Omnivio_VisionImuFusion, vision_waits_for_the_static_initialisation) {
    OmniVoOptions o;
    o.useImu = true;
    cv::omnivio::detail::VisionImuFusion fusion(o);
    EXPECT_TRUE(fusion.isWaitingForImu());
    EXPECT_FALSE(fusion.outputsEkfPose());
    const RestingFusion rested(15, 3);
    EXPECT_FALSE(rested.fusion->isWaitingForImu());
    EXPECT_TRUE(rested.fusion->isPropagating());
    o.useImu = false;
    EXPECT_FALSE(cv::omnivio::detail::VisionImuFusion(o).isFusing());
}

TEST(Omnivio_VisionImuFusion, gated_updates_restart_the_segment_and_too_many_restarts_end_the_fusion) {
    RestingFusion r(3, 2);
    cv::omnivio::detail::VisionImuFusion& fusion = *r.fusion;
    fusion.noteReferenceFrame();
    r.rest(0.5);
    fusion.startSegment(atReference());
    ASSERT_TRUE(fusion.outputsEkfPose());
    // The VO says the camera turned by 90 degrees with a milliradian of uncertainty; the gyro saw no rotation.
    cv::Matx33d turned;
    cv::Rodrigues(cv::Vec3d(0, 0, CV_PI / 2), turned);
    const cv::Matx66d tight = cv::Matx66d::eye() * 1e-6;
    std::vector<cv::omnivio::detail::FusionOutcome> outcomes;
    for (int i = 0; i < 6; ++i) {
        r.rest(0.1);
        VoFrameResult result;
        outcomes.push_back(fusion.fuseVisionPose(r.t, turned, cv::Vec3d(), tight, true, result));
        if (outcomes.back() == cv::omnivio::detail::FusionOutcome::RESTART) fusion.startSegment(atReference());
    }
    using O = cv::omnivio::detail::FusionOutcome;
    const std::vector<O> expected = {O::GATED, O::GATED, O::RESTART, O::GATED, O::GATED, O::ABANDONED};
    EXPECT_EQ(expected, outcomes);
    EXPECT_FALSE(fusion.isFusing());
    EXPECT_FALSE(fusion.outputsEkfPose());
}

TEST(Omnivio_VisionImuFusion, consistent_pose_is_fused) {
    RestingFusion r(3, 2);
    r.fusion->noteReferenceFrame();
    r.rest(0.5);
    r.fusion->startSegment(atReference());
    r.rest(0.1);
    VoFrameResult result;
    // At rest the camera stays where the segment started, with the VO's usual centimetre uncertainty.
    EXPECT_EQ(cv::omnivio::detail::FusionOutcome::FUSED,
              r.fusion->fuseVisionPose(r.t, cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::eye() * 1e-4, true, result));
    EXPECT_TRUE(result.events.empty());
}

// After a blackout the IMU-propagated velocity is off. The segment's vision frame is the EKF's clone at the
// reference frame, so the first VO pose (the bootstrap's unit baseline, along the true motion) corrects the
// velocity at once; a vision frame at the current camera would give a first pose at its origin, which only
// fixes the rotation, and the EKF would keep the wrong velocity until the VO had moved well away from there.
TEST(Omnivio_VisionImuFusion, first_pose_of_a_segment_measures_the_displacement_since_its_reference_frame) {
    OmniVoOptions o;
    o.useImu = true;
    o.ekf.initialVelocitySigma = 0.3;
    cv::omnivio::detail::VisionImuFusion fusion(o);
    ImuEkfState start;
    start.v = cv::Vec3d(0.5, 0.3, 0);  // the camera moves at 0.5 m/s along x; the EKF is 0.3 m/s off in y
    fusion.ekf().initialize(start);
    fusion.ekf().setVisionFrame();  // a segment before the blackout
    fusion.noteFrameGap();
    fusion.noteReferenceFrame();
    for (double t = 0.005; t < 0.4 + 1e-9; t += 0.005) fusion.propagate(RestingFusion::sample(t));
    // The reference camera one unit behind the current one (the segment frame), no rotation between them.
    cv::omnivio::WindowFrame reference;
    reference.c = cv::Vec3d(-1, 0, 0);
    fusion.startSegment(reference);
    EXPECT_NEAR(fusion.scale(), 1 / std::hypot(0.2, 0.12), 1e-6);  // the unit over the EKF's displacement
    VoFrameResult result;
    ASSERT_EQ(cv::omnivio::detail::FusionOutcome::FUSED,
              fusion.fuseVisionPose(0.4, cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::eye() * 1e-4, true, result));
    const cv::Vec3d v = fusion.ekf().state().v;
    EXPECT_LT(std::abs(v[1]), 0.05) << v;  // was 0.3
    EXPECT_GT(v[0], 0.3) << v;
    // The segment origin in the output frame is where the EKF now puts the camera (within the VO's noise).
    const cv::omnieval::StampedPose now = fusion.outputPose(0.4, cv::Matx33d::eye(), cv::Vec3d());
    EXPECT_LT(cv::norm(now.position - fusion.ekf().cameraPose().position), 0.01);
}

}  // namespace
}  // namespace opencv_test
