// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// From a plan step to motion primitives: where to grasp, along which approach, where to put the object down.
#ifndef RV_ARM_EXECUTOR_HPP
#define RV_ARM_EXECUTOR_HPP

#include "arm/perceiver.hpp"
#include "arm/world.hpp"

#include <opencv2/sec/ontology.hpp>
#include <opencv2/sec/simulator.hpp>
#include <opencv2/secperc/geometric_reasoning.hpp>

#include <map>
#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief One motion primitive command in world coordinates (what a ROS node would publish as a
geometry_msgs/PoseStamped target plus a grasp command). */
struct PrimitiveCommand {
    /** @brief The primitives of thesis 3.1 / 3.4.3 (move(object, T) is LIFT + MOVE + PLACE). */
    enum Kind { GRASP = 0, LIFT = 1, MOVE = 2, PLACE = 3, PUSH = 4, POUR = 5, CUT = 6 };
    Kind kind = GRASP;    //!< which primitive
    cv::Vec3d at;         //!< GRASP / PUSH / POUR / CUT: the object's perceived position
    cv::Vec3d target;     //!< MOVE / PLACE: destination; POUR: the container; CUT: the tool
    cv::Vec3d direction;  //!< GRASP / LIFT / POUR / CUT: approach direction; PUSH: push direction
    std::string object;   //!< name of the object acted on (for the log)
    std::string other;    //!< destination / container / tool name (for the log)
};

/** @brief "grasp red_apple at (x, y, z) from (dx, dy, dz)" etc. */
std::string formatCommand(const PrimitiveCommand& c);
/** @brief Name of a primitive kind ("grasp", ...). */
std::string primitiveName(PrimitiveCommand::Kind kind);

/** @brief cv::secperc::ReasoningParams as the arm uses them (see ExecutorParams::reasoningParams). */
inline cv::secperc::ReasoningParams armReasoningParams() {
    cv::secperc::ReasoningParams p;
    p.hiddenDepth = 0.01;
    return p;
}

/** @brief How plan steps become primitives. */
struct ExecutorParams {
    bool reasoning = true;  //!< approach = centre of the largest free cone (3.2.3); false: naive
    /** Improved mode with the secperc defaults but hiddenDepth 1 cm (secperc's 3 cm makes a thin tool hanging
        in its holder, scenario 4's knife, solid into the holder: every direction came out forbidden). */
    cv::secperc::ReasoningParams reasoningParams = armReasoningParams();
    double neighbourRadius = 0.12;  //!< objects whose points come this close to main enter the reasoning
    /** Segments of no known colour (Perception::unmatched) enter the reasoning too: one that touches a named object
        as a part of it (its points joined to the object's, so the pair has one contact and one touching face),
        the others as obstacles of their own. false: only the named objects' points, as before (scenario 4 seed
        317: the shaded top of the holder matched no colour, the holder seemed to end 5 cm up and the knife was
        lifted into its top). */
    bool unmatchedAreObstacles = true;
    cv::Vec3d robotBase = cv::Vec3d(0, 0.6, 0);   //!< naive approach: from the robot's side, ...
    double naiveElevationDeg = 30;                //!< ... this far above horizontal
    double clearance = 0.03;                      //!< free space kept around a placed object, metres
    cv::Vec2d tableMin = cv::Vec2d(-0.35, -0.2);  //!< where objects may be put down on the table (x, y) ...
    cv::Vec2d tableMax = cv::Vec2d(0.35, 0.25);   //!< ... (inside every front view)
    double grid = 0.01;                           //!< spacing of the candidate places, metres
    /** An approach cone narrower than this (half-angle, degrees) is not trusted from one frame: the loop takes
        its fresh looks first and then uses the widest cone seen (scenario 4 seed 138: a 0.8 degree cone for the
        knife in its holder collided; the next look gave 6.3 degrees and went free). */
    double minFreeHalfAngleDeg = 3;
};

/** @brief The primitives of one step, or why there are none. */
struct StepCommands {
    bool ok = false;                            //!< commands were found
    std::string reason;                         //!< why not (unseen object, no free approach, no room, ...)
    std::vector<PrimitiveCommand> commands;     //!< in execution order
    cv::Vec3d approach = cv::Vec3d(0, 0, 0);    //!< the approach direction used
    double freeHalfAngleDeg = 0;                //!< half-angle of the largest free cone (reasoning on)
    double reasoningMs = 0;                     //!< wall time of the geometric reasoning
    std::string approachObject;                 //!< the object the approach is for (the tool of a cut; "" if none)
    cv::Vec3d approachAt = cv::Vec3d(0, 0, 0);  //!< its perceived centroid (where the cones below start)
    std::vector<cv::secperc::DirectionCone> forbidden;  //!< its forbidden directions (reasoning on; learned included)
};

/** @brief The primitives for @p step of @p ontology, from what @p seen perceived (names of the step's role
objects are looked up in seen.scene). The kind follows the action's effect: lifting actions (detach all, attach
secondary) grasp, lift along the approach, move and place on the secondary (a free spot on its top; on the table
the free spot nearest main); joining actions push main towards the secondary; separating ones (push apart) lift
main to a free place on the table; pour and cut (load, piece) are the POUR / CUT macro primitives. @p viewpoint: the camera centre. @p learned: per object name, approach cones that collided
before (the arm felt the collision): they are forbidden as well. */
StepCommands planPrimitives(const cv::sec::PlanStep& step, const cv::sec::Scene& scene,
                            const cv::sec::Ontology& ontology, const Perception& seen, const cv::Vec3d& viewpoint,
                            const ExecutorParams& params,
                            const std::map<std::string, std::vector<cv::secperc::DirectionCone>>& learned = {});

/** @brief The approach direction for grasping scene object @p object of @p seen: the centre of the largest
free cone of its forbidden directions against its neighbours and the support (params.reasoning), or the naive
direction from the robot's side. Zero vector if nothing is free (reason in @p why). @p forbidden (if given)
receives the forbidden cones it avoided (empty without reasoning). */
cv::Vec3d approachDirection(int object, const Perception& seen, const cv::Vec3d& viewpoint,
                            const ExecutorParams& params, double* halfAngleDeg, double* ms, std::string* why,
                            const std::vector<cv::secperc::DirectionCone>& learned = {},
                            std::vector<cv::secperc::DirectionCone>* forbidden = nullptr);

/** @brief Runs one command in the simulated world. */
PrimitiveResult executeCommand(ArmWorld& world, const PrimitiveCommand& command);

}  // namespace arm
}  // namespace rv

#endif
