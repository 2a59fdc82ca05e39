// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The ROS side of a robot app, shared by flypi_node and wheelpi_node: subscriptions, conversion, time order,
// the pipeline calls and the outputs. An App traits struct supplies what differs per robot:
//   using Pipeline; using Result;  static const char* name;  static const bool usesWheels;
//   static std::unique_ptr<Pipeline> make(const NodeSetup&);
//   static void feedWheels(Pipeline&, const WheelSpeeds&);   (used only if usesWheels)
//   static Estimate estimate(const Result&);   (Result: what Pipeline::feedImage returns)
//   static bool filteredImu(const Pipeline&, cv::omnidata::ImuSample&);   false while the app's filter has no
//                                                                          output; an app without a filter gives
//                                                                          false and sets hasImuFilter = false:
//   static const bool hasImuFilter;    the node then publishes the samples it fed unchanged
//   static std::vector<cv::Point3f> cloud(const Pipeline&);
#ifndef RV_ROS_ROBOT_NODE_HPP
#define RV_ROS_ROBOT_NODE_HPP

#include "rv_ros/image_conversion.hpp"
#include "rv_ros/imu_conversion.hpp"
#include "rv_ros/node_params.hpp"
#include "rv_ros/odometry_publisher.hpp"
#include "rv_ros/sensor_sync.hpp"
#include "rv_ros/wheel_conversion.hpp"

#include "opencv2/omnicam/polynomial_camera.hpp"
#include "opencv2/omnidata/sensor_yaml.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include "robovision/cli.hpp"
#include <opencv2/imgcodecs.hpp>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include <memory>

namespace rv {
namespace ros_bridge {

/** What a node reads before it builds its pipeline. */
struct NodeSetup {
    std::string configFile;   //!< ~config: the app's YAML (the same file the file-mode program reads)
    std::string calibration;  //!< ~calibration: OCamCalib file; "" = the one the config names
    cv::Mat mask;             //!< ~mask: optional valid-pixel PNG
    bool hasRig = false;  //!< ~rig given: an EuRoC cam0/sensor.yaml whose T_BS (camera-to-body) replaces the config's
    cv::omnidata::SensorYaml rig;
    bool hasImuYaml = false;  //!< ~imu_yaml given: an EuRoC imu0/sensor.yaml whose noise densities replace the config's
    cv::omnidata::ImuNoise imuNoise;
};

/** ~rig and ~imu_yaml (if given) in the VO options, as the file-mode programs take a sequence's sensor files. */
inline void applyRig(const NodeSetup& setup, cv::omnivio::OmniVoOptions& vo) {
    if (setup.hasRig) {
        vo.ekf.R_BC = setup.rig.R_BS;
        vo.ekf.t_BC = setup.rig.t_BS;
    }
    if (setup.hasImuYaml) vo.ekf.noise = setup.imuNoise;
}

/** A pipeline's answer to a frame, in the terms the outputs need. */
struct Estimate {
    bool valid = false;
    cv::omnieval::StampedPose body;    //!< body (IMU, base_link) to odom
    cv::omnieval::StampedPose camera;  //!< camera to odom
    cv::Matx66d covariance;            //!< camera rotation (camera axes, rad) then position (m)
};

/** The Estimate of a pipeline result's fields (the two pipelines name them differently). */
inline Estimate makeEstimate(bool valid, const cv::omnieval::StampedPose& body, const cv::omnieval::StampedPose& camera,
                             const cv::Matx66d& covariance) {
    Estimate e;
    e.valid = valid;
    e.body = body;
    e.camera = camera;
    e.covariance = covariance;
    return e;
}

/** Reads the camera the node runs with: ~calibration, else the config's file. */
inline cv::omnicam::PolynomialCamera loadCamera(const NodeSetup& setup, const std::string& configCalibration) {
    const std::string file = setup.calibration.empty() ? configCalibration : setup.calibration;
    if (file.empty())
        throw rv::cli::BadInput{"no camera calibration: set ~calibration or 'calibration' in " + setup.configFile};
    rv::cli::requireFile("~calibration", file);
    return cv::omnicam::PolynomialCamera::readOCamCalib(file);
}

template <class App>
class RobotNode {
public:
    RobotNode(ros::NodeHandle& nh, ros::NodeHandle& priv)
        : params_(priv),
          setup_(readSetup(params_)),
          pipeline_(App::make(setup_)),
          out_(nh, readFrames(params_), params_.integer("path_length", 2000, 1, 1000000)),
          sync_(expectedStreams(), params_.integer("max_pending_images", 3, 1, 100), 2000),
          cloudEvery_(params_.integer("cloud_every", 10, 1, 100000)) {
        const int imageQueue = params_.integer("image_queue", 2, 1, 1000);
        // The image queue is short on purpose: a node that falls behind drops old frames like the robot would;
        // IMU and wheel samples are never dropped.
        imageSub_ = nh.subscribe("omni/image_raw", imageQueue, &RobotNode::onImage, this);
        imuSub_ = nh.subscribe("imu/data_raw", 2000, &RobotNode::onImu, this);
        if (App::usesWheels) wheelSub_ = nh.subscribe("wheels/joint_states", 2000, &RobotNode::onWheels, this);
        idleTimer_ = nh.createWallTimer(ros::WallDuration(0.1), &RobotNode::onIdle, this);
        ROS_INFO("%s: config %s, waiting for %s", App::name, setup_.configFile.c_str(), imageSub_.getTopic().c_str());
    }

    ~RobotNode() {
        ROS_INFO("%s: %zu frames in, %zu processed, %zu poses out, %zu messages dropped as bad or late", App::name,
                 framesIn_, framesProcessed_, out_.posesPublished(), dropped_ + sync_.refused());
    }

private:
    static NodeSetup readSetup(const NodeParams& p) {
        NodeSetup s;
        s.configFile = p.requiredString("config");
        rv::cli::requireFile("~config", s.configFile);
        s.calibration = p.string("calibration", "");
        const std::string mask = p.string("mask", "");
        if (!mask.empty()) {
            rv::cli::requireFile("~mask", mask);
            s.mask = cv::imread(mask, cv::IMREAD_GRAYSCALE);
            if (s.mask.empty()) throw rv::cli::BadInput{"parameter ~mask: cannot read '" + mask + "' as an image"};
        }
        const std::string rig = p.string("rig", "");
        if (!rig.empty()) {
            s.rig = cv::omnidata::readSensorYaml(rv::cli::requireFile("~rig", rig).string());
            s.hasRig = true;
        }
        const std::string imuYaml = p.string("imu_yaml", "");
        if (!imuYaml.empty()) {
            s.imuNoise = cv::omnidata::readSensorYaml(rv::cli::requireFile("~imu_yaml", imuYaml).string()).noise;
            s.hasImuYaml = true;
        }
        // The estimator runs on one core of the robot, as the file-mode programs do.
        cv::setNumThreads(p.integer("threads", 1, 1, 64));
        return s;
    }

    static RobotFrames readFrames(const NodeParams& p) {
        RobotFrames f;
        f.odom = p.string("odom_frame", f.odom);
        f.base = p.string("base_frame", f.base);
        f.camera = p.string("camera_frame", f.camera);
        return f;
    }

    static std::vector<SensorEvent::Stream> expectedStreams() {
        std::vector<SensorEvent::Stream> s = {SensorEvent::IMU, SensorEvent::IMAGE};
        if (App::usesWheels) s.push_back(SensorEvent::WHEELS);
        return s;
    }

    // Callbacks: convert (a bad message is a warning and is dropped), restore the time order, process.
    void onImage(const sensor_msgs::Image::ConstPtr& msg) {
        ++framesIn_;
        receive(SensorEvent::IMAGE, "image", msg->header.stamp, [&](SensorEvent& e) { e.image = fromImageMsg(*msg); });
    }

    void onImu(const sensor_msgs::Imu::ConstPtr& msg) {
        receive(SensorEvent::IMU, "imu", msg->header.stamp, [&](SensorEvent& e) { e.imu = fromImuMsg(*msg); });
    }

    void onWheels(const sensor_msgs::JointState::ConstPtr& msg) {
        receive(SensorEvent::WHEELS, "wheels", msg->header.stamp,
                [&](SensorEvent& e) { e.wheels = fromJointStateMsg(*msg); });
    }

    /** convert(e) fills the stream's data from the message (throwing cv::Exception for a bad one). */
    template <class F>
    void receive(SensorEvent::Stream stream, const char* what, const ros::Time& stamp, F&& convert) {
        SensorEvent e;
        e.stream = stream;
        e.t = stamp.toSec();
        e.stampNs = stamp.toNSec();
        try {
            convert(e);
        } catch (const cv::Exception& ex) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "%s: dropped a bad %s message: %s", App::name, what, rv::cli::oneLine(ex).c_str());
            return;
        }
        accept(e);
    }

    void accept(const SensorEvent& e) {
        lastMessage_ = ros::WallTime::now();
        if (!sync_.push(e)) {
            ROS_WARN_THROTTLE(1.0, "%s: dropped a message at t=%.6f: not after the last one of its topic", App::name,
                              e.t);
            return;
        }
        for (const SensorEvent& ready : sync_.pop()) process(ready);
    }

    // When the topics fall silent (end of a replay, a sensor stopped), what is held is processed.
    void onIdle(const ros::WallTimerEvent&) {
        if (sync_.pending() == 0 || ros::WallTime::now() - lastMessage_ < ros::WallDuration(0.3)) return;
        for (const SensorEvent& ready : sync_.flush()) process(ready);
    }

    void process(const SensorEvent& e) {
        try {
            switch (e.stream) {
                case SensorEvent::IMU:
                    processImu(e.imu);
                    break;
                case SensorEvent::WHEELS:
                    App::feedWheels(*pipeline_, e.wheels);
                    break;
                case SensorEvent::IMAGE:
                    processImage(e);
                    break;
            }
        } catch (const cv::Exception& ex) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "%s: the pipeline refused a message at t=%.6f: %s", App::name, e.t,
                              rv::cli::oneLine(ex).c_str());
        }
    }

    void processImu(const cv::omnidata::ImuSample& s) {
        pipeline_->feedImu(s);
        cv::omnidata::ImuSample filtered = s;
        if (!App::hasImuFilter || (App::filteredImu(*pipeline_, filtered) && filtered.t > lastFilteredT_)) {
            lastFilteredT_ = filtered.t;
            out_.publishFilteredImu(filtered);
        }
    }

    void processImage(const SensorEvent& e) {
        ros::Time stamp;
        stamp.fromNSec(e.stampNs);  // the frame's own stamp: consumers match outputs to frames by it
        const Estimate est = App::estimate(pipeline_->feedImage(e.t, e.image));
        ++framesProcessed_;
        if (!est.valid) return;
        const cv::omnieval::StampedPose cameraToBody = relative(est.body, est.camera);
        out_.publishPose(stamp, est.body, toRosCovariance(est.covariance, est.camera.rotation()), cameraToBody);
        if (framesProcessed_ % (size_t)cloudEvery_ == 0 && out_.cloudWanted())
            out_.publishCloud(App::cloud(*pipeline_), stamp);
    }

    /** b^-1 * c: the pose of c in the frame of b. */
    static cv::omnieval::StampedPose relative(const cv::omnieval::StampedPose& b, const cv::omnieval::StampedPose& c) {
        const cv::Matx33d Rb = b.rotation();
        return cv::omnieval::StampedPose::fromRotation(c.t, Rb.t() * (c.position - b.position), Rb.t() * c.rotation());
    }

    NodeParams params_;
    NodeSetup setup_;
    std::unique_ptr<typename App::Pipeline> pipeline_;
    OdometryPublisher out_;
    SensorSync sync_;
    int cloudEvery_;
    ros::Subscriber imageSub_, imuSub_, wheelSub_;
    ros::WallTimer idleTimer_;
    ros::WallTime lastMessage_;
    double lastFilteredT_ = -HUGE_VAL;
    size_t framesIn_ = 0, framesProcessed_ = 0, dropped_ = 0;
};

/** main() of a robot node. */
template <class App>
int runRobotNode(int argc, char** argv) {
    return runNode(argc, argv, App::name, [](ros::NodeHandle& nh, ros::NodeHandle& priv) {
        RobotNode<App> node(nh, priv);
        spinUntilStopped();
        return rv::cli::kOk;
    });
}

}  // namespace ros_bridge
}  // namespace rv

#endif
