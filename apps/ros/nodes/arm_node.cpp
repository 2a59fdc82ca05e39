// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// arm_node: the arm's closed loop (rv::arm::ArmLoop, issue #14) as a ROS 1 node; a front end only.
//   arm_node (_scenario:=1..4 | _scene:=world.yml) [_input:=cloud|images] [_world_frame:=table]
//            [_symbolic:=false] [_frame_timeout:=2.0] [_execution_timeout:=30.0] [_ontology:=...] [_rules:=...]
//            [_threads:=2]
// Subscribes goal (std_msgs/String "<action> <main> [<secondary>]"), the RGB-D stream (camera/depth_registered/
// points, or camera/depth_registered/image + camera/rgb/image_raw + camera/rgb/camera_info synchronised by stamp)
// with the camera pose from TF (world_frame <- the frame's frame_id), execution_results (std_msgs/String JSON);
// publishes status, plan, sem, sec, labelled_cloud, object_poses, forbidden_directions, commands, command_target
// (see apps/ros/README.md). Exit codes: 0 shut down, 2 bad input.
#include "rv_ros/arm_messages.hpp"
#include "rv_ros/arm_task_param.hpp"
#include "rv_ros/node_params.hpp"
#include "rv_ros/rgbd_conversion.hpp"
#include "rv_ros/rgbd_sync.hpp"

#include "arm/loop.hpp"
#include "arm/report.hpp"
#include "robovision/cli.hpp"
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <memory>

namespace {

using namespace rv::ros_bridge;
using rv::arm::ArmLoop;

class ArmNode {
public:
    ArmNode(ros::NodeHandle& nh, ros::NodeHandle& priv)
        : params_(priv),
          task_(readArmTaskParam(params_)),
          models_(rv::arm::objectModels(task_)),
          ontology_(cv::sec::Ontology::load(
              rv::cli::requireFile("~ontology", params_.string("ontology", RV_SEC_DATA_DIR "/ontology.yml")).string())),
          rules_(cv::sec::SymbolicRules::load(
              rv::cli::requireFile("~rules", params_.string("rules", RV_SEC_DATA_DIR "/rules.yml")).string())),
          symbolic_(params_.flag("symbolic", task_.symbolic)),
          worldFrame_(params_.string("world_frame", "table")),
          tfListener_(tf_) {
        loopParams_.frameTimeout = params_.real("frame_timeout", loopParams_.frameTimeout, 0.1, 3600);
        executionTimeout_ = params_.real("execution_timeout", kDefaultExecutionTimeout, 0.1, 3600);
        cv::setNumThreads(params_.integer("threads", 2, 1, 64));
        const std::string input = params_.string("input", "cloud");
        if (input == "cloud") {
            subs_.push_back(nh.subscribe("camera/depth_registered/points", 1, &ArmNode::onCloud, this));
        } else if (input == "images") {
            subs_.push_back(nh.subscribe("camera/depth_registered/image", 2, &ArmNode::onDepth, this));
            subs_.push_back(nh.subscribe("camera/rgb/image_raw", 2, &ArmNode::onColour, this));
            subs_.push_back(nh.subscribe("camera/rgb/camera_info", 2, &ArmNode::onCameraInfo, this));
        } else {
            throw rv::cli::BadInput{"parameter " + priv.resolveName("input") + ": '" + input +
                                    "' is not cloud or images"};
        }
        subs_.push_back(nh.subscribe("goal", 10, &ArmNode::onGoal, this));
        subs_.push_back(nh.subscribe("execution_results", 10, &ArmNode::onResults, this));
        // Latched: a subscriber that comes late (rviz, a test, the robot) still gets the last state and commands.
        status_ = nh.advertise<std_msgs::String>("status", 10, true);
        plan_ = nh.advertise<std_msgs::String>("plan", 10, true);
        sem_ = nh.advertise<std_msgs::String>("sem", 10, true);
        sec_ = nh.advertise<std_msgs::String>("sec", 10, true);
        commands_ = nh.advertise<std_msgs::String>("commands", 10, true);
        target_ = nh.advertise<geometry_msgs::PoseStamped>("command_target", 100);
        cloud_ = nh.advertise<sensor_msgs::PointCloud2>("labelled_cloud", 2);
        poses_ = nh.advertise<geometry_msgs::PoseArray>("object_poses", 2, true);
        markers_ = nh.advertise<visualization_msgs::MarkerArray>("forbidden_directions", 2, true);
        watchdog_ = nh.createWallTimer(ros::WallDuration(0.05), &ArmNode::onWatchdog, this);
        publishStatus("waiting for a goal");
        ROS_INFO("arm_node: %s, %zu object models, input %s, camera pose from TF %s <- frame", task_.name.c_str(),
                 models_.size(), input.c_str(), worldFrame_.c_str());
    }

    ~ArmNode() {
        ROS_INFO("arm_node: %zu frames in, %zu perceived, %zu command batches out, %zu messages dropped as bad or late",
                 framesIn_, framesPerceived_, batchesOut_, dropped_ + rgbd_.dropped());
    }

private:
    bool running() const {
        return loop_ && (loop_->state() == ArmLoop::NEED_FRAME || loop_->state() == ArmLoop::EXECUTE);
    }

    void onGoal(const std_msgs::String::ConstPtr& msg) {
        if (running()) {
            ROS_WARN("arm_node: goal '%s' ignored: still working on '%s'", msg->data.c_str(), goal_.c_str());
            return;
        }
        try {
            loop_.reset(new ArmLoop(ontology_, rules_, models_, msg->data, symbolic_, loopParams_));
        } catch (const cv::Exception& e) {
            loop_.reset();
            ROS_WARN("arm_node: goal '%s' rejected: %s", msg->data.c_str(), rv::cli::oneLine(e).c_str());
            publishStatus("rejected goal: " + rv::cli::oneLine(e));
            return;
        }
        goal_ = msg->data;
        waitingSince_ = ros::WallTime::now();
        notBefore_ = ros::Time::now();  // a frame from before the goal may be older than the scene
        publishedPlans_ = 0;
        ROS_INFO("arm_node: goal '%s'", goal_.c_str());
        publishStatus("planning");
    }

    // The RGB-D inputs: a bad message is a warning and is dropped, as in the other nodes.
    void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
        ++framesIn_;
        lastFrame_ = ros::WallTime::now();
        convertAndPerceive(
            "cloud", msg->header, [&] { return fromRgbdCloudMsg(*msg); }, nullptr);
    }

    void onDepth(const sensor_msgs::Image::ConstPtr& msg) {
        addPart("depth", msg->header,
                [&] { return rgbd_.addDepth(msg->header.stamp.toNSec(), fromDepthImageMsg(*msg)); });
    }
    void onColour(const sensor_msgs::Image::ConstPtr& msg) {
        addPart("colour", msg->header,
                [&] { return rgbd_.addColour(msg->header.stamp.toNSec(), fromColourImageMsg(*msg)); });
    }
    void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
        addPart("camera info", msg->header,
                [&] { return rgbd_.addCamera(msg->header.stamp.toNSec(), fromCameraInfoMsg(*msg)); });
    }

    template <class Add>
    void addPart(const char* what, const std_msgs::Header& header, Add&& add) {
        try {
            if (!add()) ROS_WARN_THROTTLE(1.0, "arm_node: dropped a %s message: late or repeated stamp", what);
        } catch (const cv::Exception& e) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "arm_node: dropped a bad %s message: %s", what, rv::cli::oneLine(e).c_str());
            return;
        }
        if (!rgbd_.ready()) return;
        ++framesIn_;
        lastFrame_ = ros::WallTime::now();
        const RgbdParts parts = rgbd_.take();
        std_msgs::Header h = header;
        h.stamp.fromNSec(parts.stampNs);
        convertAndPerceive(
            "RGB-D images", h, [&] { return rgbdFromImages(parts.depth, parts.colour, parts.camera); }, &parts.camera);
    }

    template <class Convert>
    void convertAndPerceive(const char* what, const std_msgs::Header& header, Convert&& convert,
                            const cv::secperc::PinholeCamera* camera) {
        if (!loop_ || loop_->state() != ArmLoop::NEED_FRAME || header.stamp <= notBefore_) return;  // not needed now
        cv::secperc::RgbdFrame frame;
        cv::secperc::RenderView view;
        try {
            frame = convert();
            view = cameraPose(header);
            if (camera) view.camera = *camera;
        } catch (const cv::Exception& e) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "arm_node: dropped a bad %s frame: %s", what, rv::cli::oneLine(e).c_str());
            return;
        } catch (const tf2::TransformException& e) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "arm_node: dropped a %s frame: no camera pose %s <- %s: %s", what,
                              worldFrame_.c_str(), header.frame_id.c_str(), e.what());
            return;
        }
        perceive(frame, view, header);
    }

    cv::secperc::RenderView cameraPose(const std_msgs::Header& header) {
        // the latest pose: the camera is calibrated and static between steps (a moving camera would need the stamp)
        return viewOfTransform(
            tf_.lookupTransform(worldFrame_, header.frame_id, ros::Time(0), ros::Duration(0.5)).transform);
    }

    void perceive(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view,
                  const std_msgs::Header& header) {
        try {
            loop_->feed(frame, view);
        } catch (const cv::Exception& e) {
            ++dropped_;
            ROS_WARN_THROTTLE(1.0, "arm_node: the loop refused a frame: %s", rv::cli::oneLine(e).c_str());
            return;
        }
        ++framesPerceived_;
        waitingSince_ = ros::WallTime::now();
        const rv::arm::Perception& seen = loop_->lastPerception();
        if (cloud_.getNumSubscribers() > 0 && !seen.labels.empty())
            cloud_.publish(toRgbdCloudMsg(frame, seen.labels, header.stamp, header.frame_id));
        poses_.publish(toObjectPosesMsg(seen, header.stamp, worldFrame_));
        publishText(sem_, cv::sec::formatScene(seen.scene));
        afterLoopChange(header.stamp);
    }

    void onResults(const std_msgs::String::ConstPtr& msg) {
        ArmResultBatch batch;
        try {
            batch = resultsFromJson(msg->data);
        } catch (const cv::Exception& e) {
            ++dropped_;
            ROS_WARN("arm_node: dropped a bad execution results message: %s", rv::cli::oneLine(e).c_str());
            return;
        }
        if (!loop_ || loop_->state() != ArmLoop::EXECUTE || batch.step != step_) {
            ++dropped_;
            ROS_WARN("arm_node: dropped the results of step %d: no command batch of that step is executing",
                     batch.step);
            return;
        }
        loop_->executed(batch.results);
        notBefore_ = batch.finished;  // only frames taken after the motion show its outcome
        waitingSince_ = ros::WallTime::now();
        publishStatus("observing step " + std::to_string(step_));
    }

    /** After feed(): publish what changed (plans, SEC, the next commands or the end). */
    void afterLoopChange(const ros::Time& stamp) {
        if (loop_->plans().size() != publishedPlans_) {
            publishedPlans_ = loop_->plans().size();
            publishText(plan_, rv::arm::plansJson(loop_->plans(), ontology_));
        }
        publishText(sec_, rv::arm::eventChainYaml(loop_->plans(), loop_->cycles()));
        switch (loop_->state()) {
            case ArmLoop::EXECUTE:
                sendCommands(stamp);
                break;
            case ArmLoop::DONE:
                publishStatus("done");
                break;
            case ArmLoop::FAILED:
                stop();
                break;
            default:
                break;  // another look
        }
    }

    void sendCommands(const ros::Time& stamp) {
        const rv::arm::StepCommands& step = loop_->commands();
        ArmCommandBatch batch;
        batch.step = step_ = loop_->current().step;
        batch.action = loop_->current().action;
        batch.commands = step.commands;
        markers_.publish(toForbiddenDirectionMarkers(step, stamp, worldFrame_));
        for (const rv::arm::PrimitiveCommand& c : step.commands) {
            try {
                target_.publish(toCommandTargetMsg(c, stamp, worldFrame_));
            } catch (const cv::Exception& e) {  // no direction: the batch still goes out, only this pose does not
                ROS_WARN("arm_node: no command_target for %s: %s", rv::arm::formatCommand(c).c_str(),
                         rv::cli::oneLine(e).c_str());
            }
        }
        publishText(commands_, commandsToJson(batch));
        commandsSent_ = ros::WallTime::now();
        ++batchesOut_;
        publishStatus("executing step " + std::to_string(step_) + ": " + batch.action);
    }

    void stop() {
        ROS_WARN("arm_node: stopped: %s", loop_->reason().c_str());
        publishStatus("stopped: " + loop_->reason());
    }

    // The defined stops while a goal is worked on: the disconnected sensor (no frame for ~frame_timeout while one
    // is needed) and the robot that does not answer (no execution results for ~execution_timeout after a command
    // batch; no frame is needed meanwhile, so the frame timeout does not run then).
    void onWatchdog(const ros::WallTimerEvent&) {
        if (!running()) return;
        const ros::WallTime now = ros::WallTime::now();
        if (loop_->state() == ArmLoop::EXECUTE) {
            if ((now - commandsSent_).toSec() < executionTimeout_) return;
            loop_->executionTimedOut(executionTimeout_);
        } else {
            if ((now - std::max(lastFrame_, waitingSince_)).toSec() < loopParams_.frameTimeout) return;
            loop_->sensorLost(loopParams_.frameTimeout);
        }
        publishText(sec_, rv::arm::eventChainYaml(loop_->plans(), loop_->cycles()));
        stop();
    }

    void publishStatus(const std::string& s) {
        if (s == lastStatus_) return;
        lastStatus_ = s;
        publishText(status_, s);
    }

    static void publishText(ros::Publisher& p, const std::string& text) {
        std_msgs::String m;
        m.data = text;
        p.publish(m);
    }

    NodeParams params_;
    rv::arm::ArmTask task_;
    std::vector<rv::arm::ObjectModel> models_;
    cv::sec::Ontology ontology_;
    cv::sec::SymbolicRules rules_;
    bool symbolic_;
    std::string worldFrame_;
    rv::arm::LoopParams loopParams_;
    static constexpr double kDefaultExecutionTimeout = 30.0;  // s: a real arm's slowest step takes a few seconds
    double executionTimeout_ = kDefaultExecutionTimeout;
    tf2_ros::Buffer tf_;
    tf2_ros::TransformListener tfListener_;
    std::unique_ptr<ArmLoop> loop_;
    std::string goal_, lastStatus_;
    RgbdSync rgbd_;
    std::vector<ros::Subscriber> subs_;
    ros::Publisher status_, plan_, sem_, sec_, commands_, target_, cloud_, poses_, markers_;
    ros::WallTimer watchdog_;
    ros::WallTime lastFrame_, waitingSince_, commandsSent_;
    ros::Time notBefore_;
    size_t publishedPlans_ = 0;
    int step_ = 0;
    size_t framesIn_ = 0, framesPerceived_ = 0, batchesOut_ = 0, dropped_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    return runNode(argc, argv, "arm_node", [](ros::NodeHandle& nh, ros::NodeHandle& priv) {
        ArmNode node(nh, priv);
        spinUntilStopped();
        return rv::cli::kOk;
    });
}
