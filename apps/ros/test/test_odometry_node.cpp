// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// End-to-end test of a robot node (flypi_node, wheelpi_node) under CTest with the ros_fixture.sh master: the
// player replays a short rendered sequence, the node estimates, this test node checks the published odometry
// against the sequence's ground truth (read here, independently of the node) and that the node kept up.
//   env: RV_ROS_PLAYER, RV_ROS_NODE (binaries), RV_ROS_SEQUENCE (omni_sim output; the node gets its calibration,
//        mask and rig files like the file-mode programs take them), RV_ROS_CONFIG (the app's YAML),
//        RV_ROS_MAX_ATE_M (bound on the se3-aligned ATE, measured), RV_ROS_MIN_OUTPUT_RATIO (odometry messages
//        per replayed frame from the first pose on), RV_ROS_MAX_LATENCY_S (mean frame-in to odometry-out delay), RV_ROS_USE_IMU_YAML
//        (set: the node also gets imu0/sensor.yaml, as the wheelpi program takes it)
#include "ros_test_support.hpp"

#include "rv_ros/pose_conversion.hpp"

#include "opencv2/omnidata.hpp"
#include "opencv2/omnieval.hpp"
#include "opencv2/ts.hpp"
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>

#include <map>

namespace opencv_test {
namespace {

using namespace rv_ros_test;

double envNumber(const char* name) { return std::stod(requiredEnv(name)); }

const double kBadStamp = 1000.0;  // after any test sequence: a message there that were not dropped would show

/** Every pose of a trajectory composed with a fixed transform (R, t) on the right: T_W? = T_WX * T_X?. */
omnieval::Trajectory composeRight(const omnieval::Trajectory& in, const Matx33d& R, const Vec3d& t) {
    omnieval::Trajectory out;
    for (const omnieval::StampedPose& p : in)
        out.push_back(omnieval::StampedPose::fromRotation(p.t, p.rotation() * t + p.position, p.rotation() * R));
    return out;
}

/** cam0/sensor.yaml: the camera-to-body transform of the rig (T_BS). */
omnidata::SensorYaml cameraRig(const omnidata::OmniSequence& seq) { return omnidata::readSensorYaml(seq.cameraYaml); }

struct NodeRun {
    int playerExit = -1;
    bool nodeAlive = false;
    int nodeExit = -1;
    std::string nodeLog;
    std::vector<Recorder<nav_msgs::Odometry>::Entry> odom;
    std::vector<Recorder<sensor_msgs::Image>::Entry> images;
    size_t filteredImu = 0, paths = 0, clouds = 0, cloudPoints = 0;
};

NodeRun runNodeOnSequence(const std::string& ns) {
    ros::NodeHandle nh(ns);
    Recorder<nav_msgs::Odometry> odom;
    Recorder<sensor_msgs::Image> images;
    Recorder<sensor_msgs::Imu> imu;
    Recorder<nav_msgs::Path> path;
    Recorder<sensor_msgs::PointCloud2> cloud;
    ros::Subscriber s1 = nh.subscribe("odom", 1000, &Recorder<nav_msgs::Odometry>::callback, &odom);
    ros::Subscriber s2 = nh.subscribe("omni/image_raw", 1000, &Recorder<sensor_msgs::Image>::callback, &images);
    ros::Subscriber s3 = nh.subscribe("imu/filtered", 10000, &Recorder<sensor_msgs::Imu>::callback, &imu);
    ros::Subscriber s4 = nh.subscribe("path", 1000, &Recorder<nav_msgs::Path>::callback, &path);
    ros::Subscriber s5 = nh.subscribe("map_cloud", 1000, &Recorder<sensor_msgs::PointCloud2>::callback, &cloud);
    Recorder<sensor_msgs::Imu> rawImu;  // the player waits for two subscribers on every topic it has
    ros::Subscriber s6 = nh.subscribe("imu/data_raw", 10000, &Recorder<sensor_msgs::Imu>::callback, &rawImu);
    Recorder<sensor_msgs::JointState> wheels;
    ros::Subscriber s7 =
        nh.subscribe("wheels/joint_states", 10000, &Recorder<sensor_msgs::JointState>::callback, &wheels);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(requiredEnv("RV_ROS_SEQUENCE"));
    const std::string nodeLog = ns.substr(1) + "_node.log";  // in the test's working folder (the build tree)
    std::vector<std::string> args = {requiredEnv("RV_ROS_NODE"),
                                     "__ns:=" + ns,
                                     "_config:=" + requiredEnv("RV_ROS_CONFIG"),
                                     "_calibration:=" + seq.calibrationFile,
                                     "_mask:=" + seq.folder + "/info/mask.png",
                                     "_rig:=" + seq.cameraYaml};
    if (std::getenv("RV_ROS_USE_IMU_YAML")) args.push_back("_imu_yaml:=" + seq.imuYaml);  // as wheelpi --sequence does
    ChildProcess node(args, nodeLog);
    // Bad input first: a frame in the wrong encoding and an IMU sample with NaN must be dropped with a warning
    // (no odometry at their stamp, the node keeps running).
    ros::Publisher badImage = nh.advertise<sensor_msgs::Image>("omni/image_raw", 1);
    ros::Publisher badImu = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 1);
    // two subscribers each: this test's own recorders and the node
    for (int i = 0; i < 500 && (badImage.getNumSubscribers() < 2 || badImu.getNumSubscribers() < 2); ++i)
        ros::WallDuration(0.02).sleep();
    sensor_msgs::Image rgb;
    rgb.header.stamp = ros::Time(kBadStamp);
    rgb.encoding = "rgb8";
    rgb.width = rgb.height = 4;
    rgb.step = 12;
    rgb.data.assign(48, 7);
    badImage.publish(rgb);
    sensor_msgs::Imu nan;
    nan.header.stamp = ros::Time(kBadStamp);
    nan.angular_velocity.x = std::nan("");
    badImu.publish(nan);
    // two subscribers per input topic: the node and this test (which times the frames' arrival)
    ChildProcess player({requiredEnv("RV_ROS_PLAYER"), "__ns:=" + ns, "_sequence:=" + requiredEnv("RV_ROS_SEQUENCE"),
                         "_wait_for_subscribers:=2", "_wait_timeout:=30"});
    NodeRun r;
    r.playerExit = player.wait(90);
    ros::WallDuration(1.0).sleep();  // the node finishes the frames it still holds
    r.nodeAlive = node.running();
    r.nodeExit = node.terminate();  // SIGTERM: the node shuts down cleanly and prints its summary
    r.nodeLog = readText(nodeLog);
    spinner.stop();
    r.odom = odom.entries();
    r.images = images.entries();
    r.filteredImu = imu.size();
    r.paths = path.size();
    for (const auto& c : cloud.entries()) r.cloudPoints = std::max(r.cloudPoints, (size_t)c.msg.width);
    r.clouds = cloud.size();
    return r;
}

TEST(Ros_OdometryNode, tracks_the_rendered_flight_and_keeps_up) {
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(requiredEnv("RV_ROS_SEQUENCE"));
    const size_t imuSamples = omnidata::readImuCsv(seq.imuCsv).size();
    const NodeRun r = runNodeOnSequence("/robot_test");
    ASSERT_EQ(0, r.playerExit);
    EXPECT_TRUE(r.nodeAlive) << "the node ended before the replay did:\n" << r.nodeLog;
    EXPECT_EQ(0, r.nodeExit) << r.nodeLog;
    EXPECT_NE(std::string::npos,
              r.nodeLog.find("dropped a bad image message: image message: encoding 'rgb8' is not mono8"))
        << r.nodeLog;
    EXPECT_NE(std::string::npos, r.nodeLog.find("dropped a bad imu message")) << r.nodeLog;

    // kept up: odometry for (nearly) every frame, soon after the frame
    std::map<int64_t, std::chrono::steady_clock::time_point> frameArrival;
    for (const auto& e : r.images)  // the replayed frames (this test's own bad frame may come back too)
        if (e.msg.header.stamp.toSec() != kBadStamp) frameArrival[e.msg.header.stamp.toNSec()] = e.arrival;
    ASSERT_EQ(seq.frames.size(), frameArrival.size());
    double latencySum = 0;
    size_t latencies = 0;
    omnieval::Trajectory est;
    for (const auto& e : r.odom) {
        const auto it = frameArrival.find(e.msg.header.stamp.toNSec());
        ASSERT_TRUE(it != frameArrival.end()) << "odometry at " << e.msg.header.stamp.toSec() << " has no frame";
        latencySum += secondsBetween(it->second, e.arrival);
        ++latencies;
        for (double c : e.msg.pose.covariance) ASSERT_TRUE(std::isfinite(c));
        est.push_back(rv::ros_bridge::fromOdometryMsg(e.msg));
    }
    // Frames before the first pose are the pipeline's start-up (static IMU initialisation, VO initialisation),
    // not the node falling behind: the ratio counts the frames from the first pose on.
    size_t framesSinceFirstPose = 0;
    if (!r.odom.empty())
        for (const auto& f : frameArrival) framesSinceFirstPose += f.first >= r.odom.front().msg.header.stamp.toNSec();
    const double outputRatio = framesSinceFirstPose ? (double)r.odom.size() / (double)framesSinceFirstPose : 0.0;
    const double meanLatency = latencies ? latencySum / (double)latencies : HUGE_VAL;
    EXPECT_GE(outputRatio, envNumber("RV_ROS_MIN_OUTPUT_RATIO"));
    EXPECT_LE(meanLatency, envNumber("RV_ROS_MAX_LATENCY_S"));

    // Accuracy against the ground truth of the body, which the sequence holds as camera poses plus the rig's
    // camera-to-body transform; the camera poses of the estimate (body * camera-to-body) are also compared with
    // the camera ground truth, the way the file-mode programs evaluate (printed, for the README).
    const omnidata::SensorYaml rig = cameraRig(seq);
    const Matx33d R_CB = rig.R_BS.t();
    const omnieval::Trajectory bodyGt = composeRight(seq.groundTruth(), R_CB, -(R_CB * rig.t_BS));
    const omnieval::TrajectoryErrors err = omnieval::evaluateTrajectory(bodyGt, est, omnieval::Alignment::SE3);
    const omnieval::TrajectoryErrors camErr = omnieval::evaluateTrajectory(
        seq.groundTruth(), composeRight(est, rig.R_BS, rig.t_BS), omnieval::Alignment::SE3);
    EXPECT_LE(err.ate_rmse_m, envNumber("RV_ROS_MAX_ATE_M"));
    std::printf(
        "[ measured ] frames %zu, first pose at frame %zu, odometry %zu (ratio %.3f), mean latency %.1f ms, ATE se3 "
        "body %.4f m "
        "(camera %.4f m) over %.2f m, filtered IMU %zu of %zu, paths %zu, clouds %zu (max %zu points)\n",
        seq.frames.size(), seq.frames.size() - framesSinceFirstPose, r.odom.size(), outputRatio, 1e3 * meanLatency,
        err.ate_rmse_m, camErr.ate_rmse_m, err.path_length_m, r.filteredImu, imuSamples, r.paths, r.clouds,
        r.cloudPoints);
    // the other outputs came too
    EXPECT_GE(r.filteredImu, imuSamples * 9 / 10);
    EXPECT_GE(r.paths, r.odom.size() / 2);
    EXPECT_GT(r.cloudPoints, 0u);
}

}  // namespace
}  // namespace opencv_test

CV_TEST_MAIN("", ros::init(argc, argv, "test_odometry_node", ros::init_options::AnonymousName); ros::start())
