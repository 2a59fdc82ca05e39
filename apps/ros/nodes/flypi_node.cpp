// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// flypi_node: the FlyPi estimator (rv::apps::FlyPiPipeline: IMU -> causal EPF -> omni VO + EKF) as a ROS 1 node.
//   flypi_node _config:=flypi.yaml [_calibration:=calib_results.txt] [_mask:=mask.png] [_rig:=cam0/sensor.yaml]
//              [_threads:=1] [_image_queue:=2] [_max_pending_images:=3] [_cloud_every:=10] [_path_length:=2000]
//              [_odom_frame:=odom] [_base_frame:=base_link] [_camera_frame:=omni_camera]
// Subscribes omni/image_raw (mono8), imu/data_raw; publishes odom, pose, path, map_cloud, imu/filtered and TF
// odom -> base_link -> omni_camera (see apps/ros/README.md). Exit codes: 0 shut down, 2 bad input.
#include "robot_node.hpp"

#include "flypi/pipeline.hpp"

namespace {

struct FlyPiApp {
    using Pipeline = rv::apps::FlyPiPipeline;
    static constexpr const char* name = "flypi_node";
    static constexpr bool usesWheels = false;
    static constexpr bool hasImuFilter = true;  // the causal EPF

    static std::unique_ptr<Pipeline> make(const rv::ros_bridge::NodeSetup& setup) {
        rv::apps::FlyPiConfig config = rv::apps::loadFlyPiConfig(setup.configFile);
        rv::ros_bridge::applyRig(setup, config.vo);
        const cv::omnicam::PolynomialCamera camera = rv::ros_bridge::loadCamera(setup, config.calibrationFile);
        return std::make_unique<Pipeline>(config, camera, setup.mask);
    }

    static void feedWheels(Pipeline&, const rv::ros_bridge::WheelSpeeds&) {}  // FlyPi has no wheels

    static rv::ros_bridge::Estimate estimate(const rv::apps::FlyPiFrameResult& r) {
        return rv::ros_bridge::makeEstimate(r.valid, r.bodyPose, r.cameraPose, r.covariance);
    }

    static bool filteredImu(const Pipeline& p, cv::omnidata::ImuSample& s) {
        if (!p.hasFilteredImu()) return false;
        s = p.filteredImu();
        return true;
    }

    static std::vector<cv::Point3f> cloud(const Pipeline& p) { return p.cloud().points(); }
};

}  // namespace

int main(int argc, char** argv) { return rv::ros_bridge::runRobotNode<FlyPiApp>(argc, argv); }
