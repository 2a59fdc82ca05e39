// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheelpi_node: the WheelPi estimator (rv::apps::WheelPiPipeline: omni VO + IMU + wheel odometry in the EKF) as
// a ROS 1 node.
//   wheelpi_node _config:=wheelpi.yaml [_calibration:=calib_results.txt] [_mask:=mask.png] [_rig:=cam0/sensor.yaml]
//                [_imu_yaml:=imu0/sensor.yaml] [_threads:=1] [_image_queue:=2] [_max_pending_images:=3]
//                [_cloud_every:=10] [_path_length:=2000] [_odom_frame:=odom] [_base_frame:=base_link]
//                [_camera_frame:=omni_camera]
// Subscribes omni/image_raw (mono8), imu/data_raw, wheels/joint_states (left_wheel/right_wheel velocities = rim
// speeds in m/s, as wheels0/data.csv); publishes odom, pose, path, map_cloud, imu/filtered (WheelPi has no IMU
// filter: the samples it fuses, unchanged) and TF odom -> base_link -> omni_camera. Exit codes: 0 shut down,
// 2 bad input.
#include "robot_node.hpp"

#include "wheelpi/config.hpp"

namespace {

struct WheelPiApp {
    using Pipeline = rv::apps::WheelPiPipeline;
    static constexpr const char* name = "wheelpi_node";
    static constexpr bool usesWheels = true;
    static constexpr bool hasImuFilter = false;  // WheelPi fuses the raw samples: imu/filtered repeats them

    static std::unique_ptr<Pipeline> make(const rv::ros_bridge::NodeSetup& setup) {
        rv::apps::WheelPiConfig config = rv::apps::loadWheelPiConfig(setup.configFile);
        rv::ros_bridge::applyRig(setup, config.estimator.vo);
        // WheelPi's config names no calibration file: ~calibration is required.
        const cv::omnicam::PolynomialCamera camera = rv::ros_bridge::loadCamera(setup, "");
        return std::make_unique<Pipeline>(camera, config.estimator, setup.mask);
    }

    static void feedWheels(Pipeline& p, const rv::ros_bridge::WheelSpeeds& w) { p.feedWheels(w.t, w.left, w.right); }

    static rv::ros_bridge::Estimate estimate(const rv::apps::WheelPiEstimate& r) {
        return rv::ros_bridge::makeEstimate(r.valid, r.body, r.camera, r.covariance);
    }

    static bool filteredImu(const Pipeline&, cv::omnidata::ImuSample&) { return false; }

    static std::vector<cv::Point3f> cloud(const Pipeline& p) {
        const cv::omnivio::OmniVisualOdometry* vo = p.visualOdometry();
        return vo ? vo->cloud().points() : std::vector<cv::Point3f>();
    }
};

}  // namespace

int main(int argc, char** argv) { return rv::ros_bridge::runRobotNode<WheelPiApp>(argc, argv); }
