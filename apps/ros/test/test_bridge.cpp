// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Unit tests of rv_ros_bridge: message conversions and the replay schedule (no ROS master needed).
#include "rv_ros/cloud_conversion.hpp"
#include "rv_ros/image_conversion.hpp"
#include "rv_ros/imu_conversion.hpp"
#include "rv_ros/pose_conversion.hpp"
#include "rv_ros/replay_schedule.hpp"
#include "rv_ros/wheel_conversion.hpp"

#include "opencv2/ts.hpp"

#include <cstring>
#include <limits>

namespace opencv_test {
namespace {

using namespace rv::ros_bridge;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RosBridge_Image, round_trip_of_a_non_continuous_image) {
    Mat big(40, 50, CV_8UC1);
    cv::randu(big, 0, 256);
    const Mat roi = big(Rect(3, 5, 31, 17));  // step 50 != width 31
    const sensor_msgs::Image msg = toImageMsg(roi, ros::Time(12.5), "omni_camera");
    EXPECT_EQ("mono8", msg.encoding);
    EXPECT_EQ(31u, msg.width);
    EXPECT_EQ(17u, msg.height);
    EXPECT_EQ(31u, msg.step);
    EXPECT_EQ("omni_camera", msg.header.frame_id);
    EXPECT_DOUBLE_EQ(12.5, msg.header.stamp.toSec());
    ASSERT_EQ(31u * 17u, msg.data.size());
    for (int r = 0; r < roi.rows; ++r)  // packed rows, byte by byte
        for (int c = 0; c < roi.cols; ++c) ASSERT_EQ(roi.at<uchar>(r, c), msg.data[r * 31 + c]);
    const Mat back = fromImageMsg(msg);
    EXPECT_EQ(0, cvtest::norm(back, roi, NORM_INF));
}

TEST(RosBridge_Image, padded_step_is_read) {
    sensor_msgs::Image msg;
    msg.encoding = "mono8";
    msg.width = 3;
    msg.height = 2;
    msg.step = 4;
    msg.data = {1, 2, 3, 99, 4, 5, 6, 99};
    const Mat m = fromImageMsg(msg);
    const Mat expected = (Mat_<uchar>(2, 3) << 1, 2, 3, 4, 5, 6);
    EXPECT_EQ(0, cvtest::norm(m, expected, NORM_INF));
}

TEST(RosBridge_Image, bad_messages_are_rejected) {
    const sensor_msgs::Image good = toImageMsg(Mat(4, 6, CV_8UC1, Scalar(7)), ros::Time(1), "c");
    sensor_msgs::Image m = good;
    m.encoding = "rgb8";
    EXPECT_THROW(fromImageMsg(m), cv::Exception);
    m = good;
    m.step = 5;  // smaller than the width
    EXPECT_THROW(fromImageMsg(m), cv::Exception);
    m = good;
    m.data.pop_back();
    EXPECT_THROW(fromImageMsg(m), cv::Exception);
    m = good;
    m.width = 0;
    EXPECT_THROW(fromImageMsg(m), cv::Exception);
    m = good;
    m.height = 1u << 30;  // step * height would not fit the data
    EXPECT_THROW(fromImageMsg(m), cv::Exception);
    EXPECT_THROW(toImageMsg(Mat(4, 6, CV_8UC3), ros::Time(1), "c"), cv::Exception);
    EXPECT_THROW(toImageMsg(Mat(), ros::Time(1), "c"), cv::Exception);
}

TEST(RosBridge_Imu, round_trip_and_conventions) {
    cv::omnidata::ImuSample s;
    s.t = 3.25;
    s.gyro = Vec3d(0.1, -0.2, 0.3);
    s.acc = Vec3d(0.5, 0.25, 9.81);
    const sensor_msgs::Imu msg = toImuMsg(s, "base_link", 4e-6, 9e-4);
    EXPECT_EQ(-1, msg.orientation_covariance[0]);  // orientation not provided
    EXPECT_EQ(4e-6, msg.angular_velocity_covariance[4]);
    EXPECT_EQ(0, msg.angular_velocity_covariance[1]);
    EXPECT_EQ(9e-4, msg.linear_acceleration_covariance[8]);
    EXPECT_EQ(-0.2, msg.angular_velocity.y);
    EXPECT_EQ(9.81, msg.linear_acceleration.z);
    const cv::omnidata::ImuSample back = fromImuMsg(msg);
    EXPECT_DOUBLE_EQ(3.25, back.t);
    EXPECT_EQ(s.gyro, back.gyro);
    EXPECT_EQ(s.acc, back.acc);
}

TEST(RosBridge_Imu, non_finite_values_are_rejected) {
    sensor_msgs::Imu msg = toImuMsg(cv::omnidata::ImuSample(), "b");
    msg.angular_velocity.z = kNaN;
    EXPECT_THROW(fromImuMsg(msg), cv::Exception);
    msg = toImuMsg(cv::omnidata::ImuSample(), "b");
    msg.linear_acceleration.x = std::numeric_limits<double>::infinity();
    EXPECT_THROW(fromImuMsg(msg), cv::Exception);
}

TEST(RosBridge_Wheels, round_trip_finds_joints_by_name) {
    const sensor_msgs::JointState msg = toJointStateMsg({2.0, 1.5, -0.5});
    ASSERT_EQ(2u, msg.name.size());
    EXPECT_EQ("left_wheel", msg.name[0]);
    EXPECT_EQ(1.5, msg.velocity[0]);
    sensor_msgs::JointState swapped;
    swapped.header.stamp = ros::Time(4.0);
    swapped.name = {"caster", "right_wheel", "left_wheel"};
    swapped.velocity = {9.0, 3.0, 2.0};
    const WheelSpeeds s = fromJointStateMsg(swapped);
    EXPECT_EQ(4.0, s.t);
    EXPECT_EQ(2.0, s.left);
    EXPECT_EQ(3.0, s.right);
}

TEST(RosBridge_Wheels, bad_messages_are_rejected) {
    sensor_msgs::JointState m = toJointStateMsg({0, 1, 1});
    m.name[1] = "rear_wheel";
    EXPECT_THROW(fromJointStateMsg(m), cv::Exception);
    m = toJointStateMsg({0, 1, 1});
    m.velocity.resize(1);
    EXPECT_THROW(fromJointStateMsg(m), cv::Exception);
    m = toJointStateMsg({0, 1, 1});
    m.velocity[0] = kNaN;
    EXPECT_THROW(fromJointStateMsg(m), cv::Exception);
}

omnieval::StampedPose quarterTurnAboutZ() {
    const Matx33d Rz(0, -1, 0, 1, 0, 0, 0, 0, 1);
    return omnieval::StampedPose::fromRotation(7.0, Vec3d(1, 2, 3), Rz);
}

TEST(RosBridge_Pose, covariance_blocks_are_swapped_and_rotated_to_the_world) {
    // ours: rotation (body axes) first, then position; body x is world y after a quarter turn about z.
    Matx66d ours = Matx66d::zeros();
    ours(0, 0) = 1e-4;  // about body x
    ours(1, 1) = 2e-4;  // about body y
    ours(2, 2) = 3e-4;
    ours(3, 3) = 0.01;  // world x
    ours(4, 4) = 0.02;
    ours(5, 5) = 0.03;
    ours(0, 3) = ours(3, 0) = 5e-5;  // body-x rotation with world-x position
    const omnieval::StampedPose pose = quarterTurnAboutZ();
    const nav_msgs::Odometry odom = toOdometryMsg(pose, toRosCovariance(ours, pose.rotation()), "odom", "base_link");
    const auto& c = odom.pose.covariance;
    auto at = [&](int r, int col) { return c[r * 6 + col]; };
    EXPECT_NEAR(0.01, at(0, 0), 1e-15);
    EXPECT_NEAR(0.03, at(2, 2), 1e-15);
    EXPECT_NEAR(2e-4, at(3, 3), 1e-15);  // about world x = about body -y
    EXPECT_NEAR(1e-4, at(4, 4), 1e-15);  // about world y = about body x
    EXPECT_NEAR(3e-4, at(5, 5), 1e-15);
    EXPECT_NEAR(5e-5, at(0, 4), 1e-15);  // world-x position with rotation about world y
    EXPECT_NEAR(5e-5, at(4, 0), 1e-15);
    EXPECT_NEAR(0, at(0, 3), 1e-15);
    EXPECT_EQ("odom", odom.header.frame_id);
    EXPECT_EQ("base_link", odom.child_frame_id);
    EXPECT_EQ(-1, odom.twist.covariance[0]);
}

TEST(RosBridge_Pose, odometry_pose_and_transform_agree) {
    const omnieval::StampedPose p = quarterTurnAboutZ();
    const RosCovariance eye = toRosCovariance(Matx66d::eye(), p.rotation());
    const nav_msgs::Odometry odom = toOdometryMsg(p, eye, "odom", "base_link");
    EXPECT_DOUBLE_EQ(7.0, odom.header.stamp.toSec());
    EXPECT_EQ(2.0, odom.pose.pose.position.y);
    EXPECT_NEAR(std::sqrt(0.5), odom.pose.pose.orientation.z, 1e-12);  // 90 deg about z
    EXPECT_NEAR(std::sqrt(0.5), odom.pose.pose.orientation.w, 1e-12);
    const omnieval::StampedPose back = fromOdometryMsg(odom);
    EXPECT_LE(cv::norm(back.position - p.position), 1e-12);
    EXPECT_LE(cv::norm(Mat(back.rotation()), Mat(p.rotation()), NORM_INF), 1e-12);
    const geometry_msgs::TransformStamped tf = toTransformMsg(p, "odom", "base_link");
    EXPECT_EQ("odom", tf.header.frame_id);
    EXPECT_EQ("base_link", tf.child_frame_id);
    EXPECT_EQ(3.0, tf.transform.translation.z);
    EXPECT_EQ(odom.pose.pose.orientation.z, tf.transform.rotation.z);
    const geometry_msgs::PoseWithCovarianceStamped pc = toPoseWithCovarianceMsg(p, eye, "odom");
    EXPECT_EQ(odom.pose.covariance, pc.pose.covariance);
}

TEST(RosBridge_Pose, bad_poses_are_rejected) {
    omnieval::StampedPose p = quarterTurnAboutZ();
    p.position[1] = kNaN;
    EXPECT_THROW(toOdometryMsg(p, RosCovariance(), "o", "b"), cv::Exception);
    EXPECT_THROW(toTransformMsg(p, "o", "b"), cv::Exception);
    Matx66d cov = Matx66d::eye();
    cov(2, 2) = kNaN;
    EXPECT_THROW(toRosCovariance(cov, Matx33d::eye()), cv::Exception);
    nav_msgs::Odometry zero;  // all-zero quaternion
    EXPECT_THROW(fromOdometryMsg(zero), cv::Exception);
}

TEST(RosBridge_Cloud, layout_and_round_trip_without_non_finite_points) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<Point3f> pts = {{1, 2, 3}, {nan, 0, 0}, {-4.5f, 0.25f, 8}};
    const sensor_msgs::PointCloud2 msg = toPointCloud2Msg(pts, ros::Time(2), "odom");
    EXPECT_EQ(1u, msg.height);
    EXPECT_EQ(2u, msg.width);
    EXPECT_EQ(12u, msg.point_step);
    EXPECT_EQ(24u, msg.row_step);
    EXPECT_TRUE(msg.is_dense);
    ASSERT_EQ(3u, msg.fields.size());
    EXPECT_EQ("z", msg.fields[2].name);
    EXPECT_EQ(8u, msg.fields[2].offset);
    float second[3];
    std::memcpy(second, &msg.data[12], sizeof(second));
    EXPECT_EQ(-4.5f, second[0]);
    EXPECT_EQ(8.0f, second[2]);
    const std::vector<Point3f> back = fromPointCloud2Msg(msg);
    ASSERT_EQ(2u, back.size());
    EXPECT_EQ(pts[2], back[1]);
    EXPECT_EQ(0u, toPointCloud2Msg({}, ros::Time(2), "odom").width);
}

TEST(RosBridge_Cloud, bad_messages_are_rejected) {
    const sensor_msgs::PointCloud2 good = toPointCloud2Msg({{1, 2, 3}}, ros::Time(1), "o");
    sensor_msgs::PointCloud2 m = good;
    m.fields[1].datatype = sensor_msgs::PointField::FLOAT64;
    EXPECT_THROW(fromPointCloud2Msg(m), cv::Exception);
    m = good;
    m.fields.pop_back();
    EXPECT_THROW(fromPointCloud2Msg(m), cv::Exception);
    m = good;
    m.data.pop_back();
    EXPECT_THROW(fromPointCloud2Msg(m), cv::Exception);
    m = good;
    m.is_bigendian = true;
    EXPECT_THROW(fromPointCloud2Msg(m), cv::Exception);
    m = good;
    m.fields[2].offset = 10;  // runs past the 12-byte point
    EXPECT_THROW(fromPointCloud2Msg(m), cv::Exception);
}

cv::omnidata::OmniSequence twoFrames() {
    cv::omnidata::OmniSequence seq;
    seq.folder = "fake";
    seq.frames.resize(3);
    seq.frames[0].t = 0.0;
    seq.frames[0].image = "img/img0001_0.png";
    seq.frames[1].t = 0.05;  // ground truth only: not replayed
    seq.frames[2].t = 0.1;
    seq.frames[2].image = "img/img0003_0.png";
    return seq;
}

TEST(RosBridge_ReplaySchedule, streams_are_merged_in_time_with_inertial_data_first) {
    std::vector<cv::omnidata::ImuSample> imu(3);
    imu[0].t = 0.0;
    imu[1].t = 0.05;
    imu[2].t = 0.1;
    const std::vector<WheelSpeeds> wheels = {{0.1, 1, 1}};
    const std::vector<ReplayEvent> ev = buildReplaySchedule(twoFrames(), imu, wheels);
    ASSERT_EQ(6u, ev.size());
    const ReplayEvent::Stream expected[] = {ReplayEvent::IMU, ReplayEvent::IMAGE,  ReplayEvent::IMU,
                                            ReplayEvent::IMU, ReplayEvent::WHEELS, ReplayEvent::IMAGE};
    for (size_t i = 0; i < ev.size(); ++i) EXPECT_EQ(expected[i], ev[i].stream) << "event " << i;
    EXPECT_EQ(2u, ev[5].index);  // the third frame of the sequence
    EXPECT_EQ(2u, ev[3].index);
    EXPECT_DOUBLE_EQ(0.05, ev[2].t);
}

TEST(RosBridge_ReplaySchedule, delay_scales_with_the_rate_and_bad_input_is_rejected) {
    EXPECT_DOUBLE_EQ(0.25, replayDelay(1.0, 0.5, 2.0));
    EXPECT_DOUBLE_EQ(1.0, replayDelay(1.5, 0.5, 1.0));
    EXPECT_THROW(replayDelay(1, 0, 0), cv::Exception);
    EXPECT_THROW(replayDelay(1, 0, kNaN), cv::Exception);
    cv::omnidata::OmniSequence empty;
    EXPECT_THROW(buildReplaySchedule(empty, {}, {}), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
