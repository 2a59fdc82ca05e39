// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// A gtest that is itself a ROS node (run under CTest with the ros_fixture.sh master): starts sequence_player on
// a short rendered sequence and checks what arrives against the sequence files, read independently here.
//   env: RV_ROS_PLAYER (sequence_player binary), RV_ROS_SEQUENCE (omni_sim output folder)
#include "ros_test_support.hpp"

#include "opencv2/omnidata.hpp"
#include "opencv2/ts.hpp"
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

namespace opencv_test {
namespace {

using namespace rv_ros_test;

struct Replay {
    int exitCode = -1;
    std::vector<Recorder<sensor_msgs::Image>::Entry> images;
    std::vector<Recorder<sensor_msgs::Imu>::Entry> imu;
};

Replay replay(const std::string& ns, double rate) {
    ros::NodeHandle nh(ns);
    Recorder<sensor_msgs::Image> images;
    Recorder<sensor_msgs::Imu> imu;
    ros::Subscriber si = nh.subscribe("omni/image_raw", 1000, &Recorder<sensor_msgs::Image>::callback, &images);
    ros::Subscriber su = nh.subscribe("imu/data_raw", 10000, &Recorder<sensor_msgs::Imu>::callback, &imu);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    ChildProcess player({requiredEnv("RV_ROS_PLAYER"), "__ns:=" + ns, "_sequence:=" + requiredEnv("RV_ROS_SEQUENCE"),
                         "_rate:=" + std::to_string(rate), "_wait_for_subscribers:=1", "_wait_timeout:=20"});
    Replay r;
    r.exitCode = player.wait(60);
    ros::WallDuration(0.3).sleep();  // the last messages may still be in the socket
    spinner.stop();
    r.images = images.entries();
    r.imu = imu.entries();
    return r;
}

TEST(Ros_SequencePlayer, publishes_every_frame_and_sample_with_its_stamp_and_timing) {
    const cv::omnidata::OmniSequence seq =
        cv::omnidata::OmniSequence::open(rv_ros_test::requiredEnv("RV_ROS_SEQUENCE"));
    const std::vector<cv::omnidata::ImuSample> imu = cv::omnidata::readImuCsv(seq.imuCsv);
    ASSERT_GE(seq.frames.size(), 10u);
    const double rate = 2.0;
    const Replay r = replay("/player_test", rate);
    ASSERT_EQ(0, r.exitCode);
    ASSERT_EQ(seq.frames.size(), r.images.size());
    ASSERT_EQ(imu.size(), r.imu.size());
    const Mat first = seq.image(0, 0);
    for (size_t i = 0; i < r.images.size(); ++i) {
        const sensor_msgs::Image& m = r.images[i].msg;
        EXPECT_EQ("mono8", m.encoding);
        EXPECT_EQ((uint32_t)first.cols, m.width);
        EXPECT_EQ((uint32_t)first.rows, m.height);
        EXPECT_NEAR(seq.frames[i].t, m.header.stamp.toSec(), 1e-6) << "frame " << i;
    }
    // the pixels of one frame, compared with the PNG
    const Mat mid = seq.image(5, 0);
    const sensor_msgs::Image& m5 = r.images[5].msg;
    EXPECT_EQ(0, cvtest::norm(mid, Mat(mid.rows, mid.cols, CV_8UC1, const_cast<uint8_t*>(m5.data.data()), m5.step),
                              NORM_INF));
    for (size_t i = 0; i < r.imu.size(); ++i) {
        EXPECT_NEAR(imu[i].t, r.imu[i].msg.header.stamp.toSec(), 1e-6) << "imu " << i;
        EXPECT_EQ(imu[i].acc[2], r.imu[i].msg.linear_acceleration.z) << "imu " << i;
    }
    // Real timing at the rate: arrival span of the frames vs the recorded span / rate. A bound for a shared
    // 2-core machine, tight enough to tell rate 2 from rate 1 (twice the span) or from "as fast as possible".
    const double recorded = seq.frames.back().t - seq.frames.front().t;
    const double span = secondsBetween(r.images.front().arrival, r.images.back().arrival);
    EXPECT_GT(span, 0.8 * recorded / rate);
    EXPECT_LT(span, 1.3 * recorded / rate);
}

}  // namespace
}  // namespace opencv_test

CV_TEST_MAIN("", ros::init(argc, argv, "test_player_node", ros::init_options::AnonymousName); ros::start())
