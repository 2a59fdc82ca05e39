// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// arm_sim_node: the arm's simulated tabletop (rv::arm::ArmWorld, issue #14) as a ROS 1 node: it renders the RGB-D
// stream of one calibrated camera and executes the primitive commands arm_node sends.
//   arm_sim_node (_scenario:=1..4 | _scene:=world.yml) [_placement:=P] [_seed:=0] [_view:=0] [_noise:=true]
//                [_rate:=5] [_faults:=faults.yml] [_disconnect_after_step:=-1] [_world_frame:=table]
//                [_camera_frame:=arm_camera]
// Publishes camera/depth_registered/points (organized x y z rgb), camera/depth_registered/image (16UC1 mm),
// camera/rgb/image_raw (bgr8), camera/rgb/camera_info (each only while subscribed), the static TF world_frame ->
// camera_frame, execution_results (std_msgs/String JSON) and true_scene (the world's true SEM as scene YAML, for
// tests and scoring only: arm_node never reads it); subscribes commands (std_msgs/String JSON) and goal (only to
// know when a task starts: a noise fault at step 0 hits the first frame after the goal). ~faults is a fault file
// of `arm --simulate --faults` (drop, displace, slip, missing, noise, disconnect), played by the same
// rv::arm::FaultInjector; steps count the executed command batches from 1.
// Exit codes: 0 shut down, 2 bad input.
#include "rv_ros/arm_messages.hpp"
#include "rv_ros/arm_task_param.hpp"
#include "rv_ros/image_conversion.hpp"
#include "rv_ros/node_params.hpp"
#include "rv_ros/rgbd_conversion.hpp"

#include "arm/fault_injector.hpp"
#include "arm/perceiver.hpp"
#include "arm/world.hpp"
#include "robovision/cli.hpp"
#include <geometry_msgs/TransformStamped.h>
#include <opencv2/secperc/renderer.hpp>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>
#include <tf2_ros/static_transform_broadcaster.h>

namespace {

using namespace rv::ros_bridge;

class ArmSimNode {
public:
    ArmSimNode(ros::NodeHandle& nh, ros::NodeHandle& priv)
        : params_(priv),
          task_(readArmTaskParam(params_)),
          world_(task_.scene, rv::arm::ArmWorldParams(), task_.properties, task_.pieceColours),
          view_(cv::secperc::frontView(params_.integer("view", 0, 0, 9))),
          seed_((uint64)params_.integer("seed", 0, 0, 1000000000)),
          disconnectAfter_(params_.integer("disconnect_after_step", -1, -1, 1000)),
          worldFrame_(params_.string("world_frame", "table")),
          cameraFrame_(params_.string("camera_frame", "arm_camera")),
          faults_(world_, readFaultPlanParam(params_, task_), seed_,
                  [](const rv::arm::Fault& f) { ROS_INFO("arm_sim_node: fault %s", describeFault(f).c_str()); }) {
        noise_.enabled = params_.flag("noise", true);
        const double rate = params_.real("rate", 5.0, 0.1, 60.0);
        cv::setNumThreads(params_.integer("threads", 2, 1, 64));
        cloud_ = nh.advertise<sensor_msgs::PointCloud2>("camera/depth_registered/points", 2);
        depth_ = nh.advertise<sensor_msgs::Image>("camera/depth_registered/image", 2);
        colour_ = nh.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 2);
        info_ = nh.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 2);
        results_ = nh.advertise<std_msgs::String>("execution_results", 10, true);
        truth_ = nh.advertise<std_msgs::String>("true_scene", 10, true);
        commandsSub_ = nh.subscribe("commands", 10, &ArmSimNode::onCommands, this);
        goalSub_ = nh.subscribe("goal", 10, &ArmSimNode::onGoal, this);
        publishCameraTransform();
        publishTruth();
        timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), &ArmSimNode::onFrameTimer, this);
        ROS_INFO("arm_sim_node: %s, view %d, %.1f Hz, camera %s in %s", task_.name.c_str(),
                 params_.integer("view", 0, 0, 9), rate, cameraFrame_.c_str(), worldFrame_.c_str());
    }

    ~ArmSimNode() {
        ROS_INFO("arm_sim_node: %zu frames rendered, %d steps executed, %zu messages dropped as bad or late", frames_,
                 executedStep_, dropped_);
    }

private:
    void publishCameraTransform() {
        geometry_msgs::TransformStamped t;
        t.header.stamp = ros::Time::now();
        t.header.frame_id = worldFrame_;
        t.child_frame_id = cameraFrame_;
        t.transform = transformOfView(view_);
        staticTf_.sendTransform(t);
    }

    void publishTruth() {
        std_msgs::String m;
        m.data = cv::sec::formatScene(world_.trueSecScene());
        truth_.publish(m);
    }

    bool disconnected() {
        return (disconnectAfter_ >= 0 && executedStep_ >= disconnectAfter_) || faults_.disconnected(executions_);
    }

    void onGoal(const std_msgs::String::ConstPtr&) { goalSeen_ = true; }

    void onFrameTimer(const ros::WallTimerEvent&) {
        if (disconnected()) {
            ROS_WARN_ONCE("arm_sim_node: the sensor is disconnected after step %d: no more frames", executions_);
            return;
        }
        const bool wantCloud = cloud_.getNumSubscribers() > 0;
        const bool wantImages =
            depth_.getNumSubscribers() + colour_.getNumSubscribers() + info_.getNumSubscribers() > 0;
        if (!wantCloud && !wantImages) return;
        // one noise draw per frame, as runSimulation does; a noise fault waits for the task to start
        const cv::secperc::DepthNoise noise = goalSeen_ ? faults_.frameNoise(executions_, noise_) : noise_;
        const cv::secperc::RenderedFrame r =
            cv::secperc::renderFrame(world_.scene().primitives(), view_, noise, seed_ * 7919 + frames_);
        ++frames_;
        const ros::Time stamp = ros::Time::now();
        if (wantCloud)
            cloud_.publish(toRgbdCloudMsg(rv::arm::frameOf(r, view_.camera), cv::Mat(), stamp, cameraFrame_));
        if (wantImages) {
            namespace enc = sensor_msgs::image_encodings;
            depth_.publish(toImageMsgAs(r.depth, enc::TYPE_16UC1, stamp, cameraFrame_));
            colour_.publish(toImageMsgAs(r.colour, enc::BGR8, stamp, cameraFrame_));
            info_.publish(toCameraInfoMsg(view_.camera, stamp, cameraFrame_));
        }
    }

    void onCommands(const std_msgs::String::ConstPtr& msg) {
        ArmCommandBatch batch;
        try {
            batch = commandsFromJson(msg->data);
        } catch (const cv::Exception& e) {
            ++dropped_;
            ROS_WARN("arm_sim_node: dropped a bad commands message: %s", rv::cli::oneLine(e).c_str());
            return;
        }
        if (batch.step <= executedStep_) {  // a latched batch delivered again, or an old one
            ROS_WARN("arm_sim_node: step %d was already executed; ignored", batch.step);
            ++dropped_;
            return;
        }
        ArmResultBatch out;
        out.step = executedStep_ = batch.step;
        out.results = faults_.execute(++executions_, batch.commands,
                                      [&](const rv::arm::PrimitiveCommand& c, const rv::arm::PrimitiveResult& r) {
                                          ROS_INFO("arm_sim_node: step %d: %s: %s", batch.step,
                                                   rv::arm::formatCommand(c).c_str(), r.ok ? "ok" : r.reason.c_str());
                                      });  // the robot stops at the first failed primitive
        out.finished = ros::Time::now();
        publishTruth();
        std_msgs::String m;
        m.data = resultsToJson(out);
        results_.publish(m);
    }

    NodeParams params_;
    rv::arm::ArmTask task_;
    rv::arm::ArmWorld world_;
    cv::secperc::RenderView view_;
    cv::secperc::DepthNoise noise_;
    uint64 seed_;
    int disconnectAfter_;
    std::string worldFrame_, cameraFrame_;
    ros::Publisher cloud_, depth_, colour_, info_, results_, truth_;
    ros::Subscriber commandsSub_, goalSub_;
    tf2_ros::StaticTransformBroadcaster staticTf_;
    ros::WallTimer timer_;
    size_t frames_ = 0, dropped_ = 0;
    int executedStep_ = 0;           // the last executed batch's step number (arm_node's count)
    int executions_ = 0;             // batches executed: the fault file's step count, as in runSimulation
    bool goalSeen_ = false;          // a task started
    rv::arm::FaultInjector faults_;  // last: it acts on world_ while constructed (missing objects)
};

}  // namespace

int main(int argc, char** argv) {
    return runNode(argc, argv, "arm_sim_node", [](ros::NodeHandle& nh, ros::NodeHandle& priv) {
        ArmSimNode node(nh, priv);
        spinUntilStopped();
        return rv::cli::kOk;
    });
}
