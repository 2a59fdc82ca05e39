// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The vision-only output trajectory (src/output_trajectory.hpp): how a new VO segment continues the last one.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/output_trajectory.hpp"

namespace opencv_test {
namespace {

WindowFrame segmentFrame(double t, const cv::Vec3d& c) {
    WindowFrame f;
    f.t = t;
    f.c = c;
    return f;
}

TEST(Omnivio_OutputTrajectory, first_segment_is_the_output_frame) {
    cv::omnivio::detail::OutputTrajectory out;
    out.startSegment(1.0, segmentFrame(0.5, cv::Vec3d(0, 0, 1)), 1.0);
    EXPECT_EQ(1.0, out.scale());
    EXPECT_EQ(0.0, cv::norm(out.point(cv::Vec3d(1, 2, 3)) - cv::Vec3d(1, 2, 3)));
    Matx33d R;
    Vec3d c;
    double step = 0;
    EXPECT_FALSE(out.lastStep(R, c, step));  // nothing to continue from yet
}

TEST(Omnivio_OutputTrajectory, next_segment_continues_the_last_velocity) {
    cv::omnivio::detail::OutputTrajectory out;
    out.startSegment(0.0, segmentFrame(0.0, cv::Vec3d(1, 0, 0)), 1.0);
    // Moving along +x at 2 m/s, camera axes = world axes.
    out.record(StampedPose::fromRotation(1.0, cv::Vec3d(10, 0, 0), cv::Matx33d::eye()));
    out.record(StampedPose::fromRotation(1.5, cv::Vec3d(11, 0, 0), cv::Matx33d::eye()));
    // The new segment: the reference at t = 2 sits at segment (-1, 0, 0) (unit baseline behind the current
    // camera), initialised at t = 2.25: the reference goes where the motion predicts (12 m at t = 2), and the
    // unit baseline gets the 0.5 m the speed covers in 0.25 s.
    out.startSegment(2.25, segmentFrame(2.0, cv::Vec3d(-1, 0, 0)), 1.0);
    EXPECT_NEAR(0.5, 1.0 / out.scale(), 1e-12);
    EXPECT_LT(cv::norm(out.point(cv::Vec3d(-1, 0, 0)) - cv::Vec3d(12, 0, 0)), 1e-12);
    EXPECT_LT(cv::norm(out.point(cv::Vec3d(0, 0, 0)) - cv::Vec3d(12.5, 0, 0)), 1e-12);
    // The covariance's position block scales with the square of the unit, the rotation block stays.
    const cv::Matx66d cov = out.covariance(cv::Matx66d::eye());
    EXPECT_NEAR(1.0, cov(0, 0), 1e-12);
    EXPECT_NEAR(0.25, cov(3, 3), 1e-12);
    Matx33d R;
    Vec3d c;
    double step = 0;
    ASSERT_TRUE(out.lastStep(R, c, step));
    EXPECT_EQ(1.0, step);
    EXPECT_EQ(11.0, c[0]);
}

TEST(Omnivio_OutputTrajectory, forgotten_motion_restarts_with_the_unit_speed) {
    cv::omnivio::detail::OutputTrajectory out;
    out.startFusedSegment();  // the EKF had the first segment
    out.record(StampedPose::fromRotation(1.0, cv::Vec3d(0, 0, 0), cv::Matx33d::eye()));
    out.record(StampedPose::fromRotation(2.0, cv::Vec3d(5, 0, 0), cv::Matx33d::eye()));
    out.forgetMotion();  // the fusion was abandoned: its velocity is not to be trusted
    out.startSegment(3.0, segmentFrame(2.0, cv::Vec3d(-1, 0, 0)), 1.0);
    EXPECT_NEAR(1.0, 1.0 / out.scale(), 1e-12);  // speed 1 (the VO's own unit) over 1 s
    EXPECT_LT(cv::norm(out.point(cv::Vec3d(-1, 0, 0)) - cv::Vec3d(5, 0, 0)), 1e-12);  // no velocity: stays
}

}  // namespace
}  // namespace opencv_test
