// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The arm's messages (issue #14), standard types only: primitive commands and execution results as JSON text
// (std_msgs/String), command targets (geometry_msgs/PoseStamped), object poses (geometry_msgs/PoseArray),
// forbidden directions (visualization_msgs/MarkerArray) and the camera pose (a TF transform <-> RenderView).
#ifndef RV_ROS_ARM_MESSAGES_HPP
#define RV_ROS_ARM_MESSAGES_HPP

#include "arm/executor.hpp"
#include "arm/perceiver.hpp"
#include "arm/world.hpp"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

namespace rv {
namespace ros_bridge {

/** @brief The primitives of one step as arm_node sends them to the robot. */
struct ArmCommandBatch {
    int step = 0;                                     //!< the loop's step number (1-based, replans included)
    std::string action;                               //!< the plan step, e.g. "pick_and_place red_apple table"
    std::vector<rv::arm::PrimitiveCommand> commands;  //!< in execution order, world coordinates (metres)
};

/** @brief What the robot did with a batch: one result per primitive it ran (it stops at the first failure). */
struct ArmResultBatch {
    int step = 0;        //!< the batch's step
    ros::Time finished;  //!< when the last primitive ended (frames after it show the outcome)
    std::vector<rv::arm::PrimitiveResult> results;  //!< ok / collision / reason per primitive
};

/** @brief {"step", "action", "commands": [{"primitive", "object", "other", "at": [x, y, z], "target": [...],
"direction": [...]}]}, coordinates with 6 decimals. */
std::string commandsToJson(const ArmCommandBatch& batch);
/** @brief The batch of commandsToJson() text. Throws StsBadArg naming the key for malformed JSON, a missing key, an
unknown primitive, a vector that is not three finite numbers, a step < 1 or more than 100 commands. */
ArmCommandBatch commandsFromJson(const std::string& json);

/** @brief {"step", "stamp_sec", "stamp_nsec", "results": [{"ok", "collision", "reason"}]}. */
std::string resultsToJson(const ArmResultBatch& batch);
/** @brief The batch of resultsToJson() text; throws StsBadArg naming the key as commandsFromJson() does (an
ok result with a reason or a failed one without is refused too). */
ArmResultBatch resultsFromJson(const std::string& json);

/** @brief Where the gripper goes for @p command: the position is `target` for move, place and cut (the tool it
takes), `at` otherwise; the orientation turns the x axis onto `direction` (the approach; the push direction for
push). Throws StsBadArg for a zero or non-finite direction. */
geometry_msgs::PoseStamped toCommandTargetMsg(const rv::arm::PrimitiveCommand& command, const ros::Time& stamp,
                                              const std::string& frameId);

/** @brief Centroids of the perceived objects (every seen scene object but the support, in scene id order; their
names are the `objects` of the published SEM), identity orientation. */
geometry_msgs::PoseArray toObjectPosesMsg(const rv::arm::Perception& seen, const ros::Time& stamp,
                                          const std::string& frameId);
/** @brief The names of the objects toObjectPosesMsg() lists, in the same order. */
std::vector<std::string> objectPoseNames(const rv::arm::Perception& seen);

/** @brief The geometric reasoning of a step for rviz: a DELETEALL, then one translucent red cone (TRIANGLE_LIST,
namespace "forbidden") per forbidden direction of the approached object, apex at its centroid, 8 cm long, and a
green arrow (namespace "approach") along the chosen approach, ending at the object. */
visualization_msgs::MarkerArray toForbiddenDirectionMarkers(const rv::arm::StepCommands& step, const ros::Time& stamp,
                                                            const std::string& frameId);

/** @brief The camera-to-world pose of a TF transform (world <- camera) in a RenderView (intrinsics left default).
Throws StsBadArg for a non-finite translation or a zero / non-finite quaternion. */
cv::secperc::RenderView viewOfTransform(const geometry_msgs::Transform& cameraToWorld);
/** @brief The TF transform of a RenderView's camera-to-world pose. */
geometry_msgs::Transform transformOfView(const cv::secperc::RenderView& view);

}  // namespace ros_bridge
}  // namespace rv

#endif
