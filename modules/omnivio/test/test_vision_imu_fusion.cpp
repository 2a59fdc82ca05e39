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

    explicit RestingFusion(int maxGated, int maxRestarts, double checkpointSeconds = 0.5, bool align = false,
                           bool keyframesOnly = false) {
        options.useImu = true;
        options.fuseKeyframesOnly = keyframesOnly;
        options.visualInertialInit = align;
        options.viInitSeconds = 1;
        options.restartCheckpointSeconds = checkpointSeconds;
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
    fusion.startSegment(1.0);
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
        if (outcomes.back() == cv::omnivio::detail::FusionOutcome::RESTART) fusion.startSegment(1.0);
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
    r.fusion->startSegment(1.0);
    r.rest(0.1);
    VoFrameResult result;
    // At rest the camera stays where the segment started, with the VO's usual centimetre uncertainty.
    EXPECT_EQ(cv::omnivio::detail::FusionOutcome::FUSED,
              r.fusion->fuseVisionPose(r.t, cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::eye() * 1e-4, true, result));
    EXPECT_TRUE(result.events.empty());
}

TEST(Omnivio_VisionImuFusion, keyframes_only_skips_the_other_frames) {
    // OmniVoOptions::fuseKeyframesOnly: a frame the window does not keep is not fused (the EKF sees no update),
    // a keyframe is.
    RestingFusion r(3, 2, 0.5, false, true);
    r.fusion->noteReferenceFrame();
    r.rest(0.5);
    r.fusion->startSegment(1.0);
    using O = cv::omnivio::detail::FusionOutcome;
    const cv::Matx66d cov = cv::Matx66d::eye() * 1e-4;
    for (bool keyframe : {false, true, false}) {
        r.rest(0.1);
        VoFrameResult result;
        const int64 before = r.fusion->ekf().lastUpdate().index;
        const O outcome = r.fusion->fuseVisionPose(r.t, cv::Matx33d::eye(), cv::Vec3d(), cov, keyframe, result);
        EXPECT_EQ(keyframe ? O::FUSED : O::SKIPPED, outcome);
        EXPECT_EQ(before + (keyframe ? 1 : 0), r.fusion->ekf().lastUpdate().index);
    }
}

TEST(Omnivio_VisionImuFusion, segment_waits_for_its_alignment_then_fuses_with_the_provisional_scale) {
    // At rest the alignment cannot see the scale (no baseline): the poses wait viInitSeconds (1 s), then fuse.
    RestingFusion r(15, 3, 0.5, true);
    r.fusion->noteReferenceFrame();
    r.rest(0.5);
    VoFrameResult start;
    r.fusion->propagateTo(r.t, start);
    r.fusion->startSegment(1.0);
    using O = cv::omnivio::detail::FusionOutcome;
    std::vector<O> outcomes;
    for (int i = 0; i < 14; ++i) {
        r.rest(0.1);
        VoFrameResult result;
        r.fusion->propagateTo(r.t, result);
        outcomes.push_back(
            r.fusion->fuseVisionPose(r.t, cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::eye() * 1e-4, true, result));
    }
    for (int i = 0; i < 9; ++i) EXPECT_EQ(O::PENDING, outcomes[i]) << i;
    for (int i = 11; i < 14; ++i) EXPECT_EQ(O::FUSED, outcomes[i]) << i;
    EXPECT_TRUE(r.fusion->isFusing());
}

/** At rest: a segment fused for 1.2 s, then an update drags the EKF's velocity by 3 sigmas along x (what a
    breaking VO segment does before the checks fire), then gated VO poses restart the segment. Returns the EKF's
    speed after the restart; dragged: the speed just after the drag. */
double speedAfterRestart(double checkpointSeconds, double& dragged) {
    RestingFusion r(3, 5, checkpointSeconds);
    cv::omnivio::detail::VisionImuFusion& fusion = *r.fusion;
    fusion.noteReferenceFrame();
    r.rest(0.5);
    fusion.startSegment(1.0);
    using O = cv::omnivio::detail::FusionOutcome;
    for (int i = 0; i < 12; ++i) {
        r.rest(0.1);
        VoFrameResult result;
        EXPECT_EQ(O::FUSED,
                  fusion.fuseVisionPose(r.t, cv::Matx33d::eye(), cv::Vec3d(), cv::Matx66d::eye() * 1e-4, true, result));
    }
    const double sigma = std::sqrt(fusion.ekf().covariance()(3, 3));
    cv::Mat H = cv::Mat::zeros(1, cv::omnivio::ImuEkf::kErrorDim, CV_64F);
    H.at<double>(0, 3) = 1;  // the x velocity error
    EXPECT_TRUE(
        fusion.ekf().update(cv::Mat(1, 1, CV_64F, cv::Scalar(3 * sigma)), H, cv::Mat(1, 1, CV_64F, cv::Scalar(1e-12))));
    dragged = cv::norm(fusion.ekf().state().v);
    cv::Matx33d turned;
    cv::Rodrigues(cv::Vec3d(0, 0, CV_PI / 2), turned);
    std::vector<O> outcomes;
    for (int i = 0; i < 3; ++i) {
        r.rest(0.1);
        VoFrameResult result;
        outcomes.push_back(fusion.fuseVisionPose(r.t, turned, cv::Vec3d(), cv::Matx66d::eye() * 1e-6, true, result));
    }
    EXPECT_EQ(std::vector<O>({O::GATED, O::GATED, O::RESTART}), outcomes);
    return cv::norm(fusion.ekf().state().v);
}

TEST(Omnivio_VisionImuFusion, restart_falls_back_to_the_imu_only_checkpoint) {
    double dragged = 0;
    // The IMU says the robot is at rest: the checkpoint, taken before the drag and propagated IMU-only, is.
    const double withCheckpoint = speedAfterRestart(0.5, dragged);
    EXPECT_GT(dragged, 0.01);
    EXPECT_LT(withCheckpoint, 0.05 * dragged);
    // Without it the next segment would start from the dragged velocity (the restarts cascaded from there).
    const double without = speedAfterRestart(0.0, dragged);
    EXPECT_GT(without, 0.9 * dragged);
}

TEST(Omnivio_VisionImuFusion, restart_checkpoint_period_is_checked) {
    OmniVoOptions o;
    o.restartCheckpointSeconds = -0.1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "restartCheckpointSeconds", cv::Error::StsBadArg));
    o.restartCheckpointSeconds = 0;  // off
    EXPECT_NO_THROW(o.validate());
}

// The relocalisation's update (issue #17): the camera pose through a camera-to-body rotation and lever arm.
TEST(Omnivio_VisionImuFusion, camera_pose_update_moves_the_ekf_onto_a_confident_measurement) {
    OmniVoOptions o;
    o.useImu = true;
    o.ekf.R_BC = rotationFromVector(cv::Vec3d(1.2, -0.4, 0.3));
    o.ekf.t_BC = cv::Vec3d(0.05, -0.02, 0.1);
    o.ekf.initialPositionSigma = 0.1;  // the start does not fix the position and the heading here
    o.ekf.initialYawSigma = 0.1;
    cv::omnivio::detail::VisionImuFusion fusion(o);
    cv::omnivio::detail::VoInitializer initializer(o, 0.005);
    double t = 0;
    for (; !fusion.ekf().isInitialized(); t += 0.005) initializer.feedImu(RestingFusion::sample(t), fusion.ekf());
    for (const double end = t + 0.5; t < end; t += 0.005) fusion.propagate(RestingFusion::sample(t));
    const StampedPose before = fusion.ekf().cameraPose();
    const cv::Vec3d c = before.position + cv::Vec3d(0.02, -0.01, 0.015);
    const cv::Matx33d R = before.rotation() * rotationFromVector(cv::Vec3d(0.01, -0.005, 0.008));
    ASSERT_TRUE(fusion.updateCameraPose(R, c, cv::Matx66d::eye() * 1e-10));
    const StampedPose after = fusion.ekf().cameraPose();
    EXPECT_LT(cv::norm(after.position - c), 1e-4);
    cv::Vec3d w;
    cv::Rodrigues(after.rotation().t() * R, w);
    EXPECT_LT(cv::norm(w), 1e-4);
    // A measurement far outside the covariance is gated and changes nothing.
    const cv::Vec3d far = after.position + cv::Vec3d(5, 0, 0);
    EXPECT_FALSE(fusion.updateCameraPose(R, far, cv::Matx66d::eye() * 1e-6));
    EXPECT_LT(cv::norm(fusion.ekf().cameraPose().position - after.position), 1e-12);
}

TEST(Omnivio_VisionImuFusion, relocalization_options_are_checked_naming_them) {
    OmniVoOptions o;
    o.relocalizationSeconds = -1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "relocalizationSeconds", cv::Error::StsBadArg));
    o.relocalizationSeconds = std::nan("");
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "relocalizationSeconds", cv::Error::StsBadArg));
    o.relocalizationSeconds = 0;  // off
    EXPECT_NO_THROW(o.validate());
    o.relocalizationMinInliers = 5;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "relocalizationMinInliers", cv::Error::StsBadArg));
}

}  // namespace
}  // namespace opencv_test
