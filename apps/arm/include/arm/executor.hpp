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
    Kind kind = GRASP;  //!< which primitive
    /** GRASP / PUSH / POUR / CUT: the object's perceived position; MOVE: (x, y) where the transfer starts and, as z,
        the transfer height of the carried object's centre (transportCommand) */
    cv::Vec3d at;
    /** MOVE: (x, y) of the destination and, as z, the height of the object's centre where the descent ends; PLACE:
        the destination (x, y, the top it goes on); POUR: the container; CUT: the tool */
    cv::Vec3d target;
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
    /** With unmatchedAreObstacles: the unmatched segments that are part of the object the reasoning is for move
        with it (their points joined to its own), as an obstacle's parts are joined to the obstacle. Scenario 4 seed
        415: the knife's lower half and the holder's face behind it were one segment of no model's colour, part of
        the knife; without it the knife seemed 12 mm from its holder, no contact, and was lifted into it. */
    bool partsMoveAlong = true;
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
    /** The chosen approach is swept (the carried object's perceived points and the gripper capsule moved along it
        over sweepReach) against the perceived points of every object in the reasoning; if more than sweepHits
        obstacle points are run into, the next free direction (by its clearance from the forbidden cones) that
        sweeps free is taken, and none: no approach (the loop looks again, then asks). Guards against one wrong
        contact normal of a thin tool flush against a face (scenario 4 seed 403). false: the cone centre as is. */
    bool sweptCheck = true;
    /** Every neighbour whose points within reasoningParams.contactDistance of the object's lie on a face also
        forbids the directions into that face: a cone of faceConeDeg around the face's inward normal (the mean of
        the local normals at those points, turned away from the camera: the seen surface faces it), a second
        contact normal beside secperc's least-penetration one. 95 degrees: motion into the face is forbidden with
        5 degrees to spare for the error of a normal from noisy points (the knife is pulled off the face rather
        than slid along it). Scenario 4 seed 403: secperc's normal of the knife flush against its holder came out
        sideways and the knife was lifted 0.5 cm into the holder's face, hidden behind the knife, where no
        perceived point (and so no swept check) could show it. */
    bool faceContacts = true;
    double faceConeDeg = 95;
    int faceMinPoints = 20;       //!< touching points of the neighbour with a local plane needed for a face
    double faceRadius = 0.025;    //!< the neighbour's points within this of a touching point give its local normal
    double facePlanarity = 0.35;  //!< least / middle principal spread (standard deviations) of a local plane at most
    double faceAgreement = 0.8;   //!< length of the mean of those local normals for a face
    /** Every neighbour that at least solidMinPoints of the object's points touch (within
        reasoningParams.contactDistance) from the side (their centroid more than solidTopMargin below the
        neighbour's highest point) is taken as a solid, the box around its perceived points, the volume hidden
        behind its seen surfaces occupied ("unknown = occupied"): the horizontal directions from the contact towards
        the centre of its footprint are forbidden (a cone of faceConeDeg). Unlike the face cones it needs no seen
        point of the touched face: scenario 4 seeds 415 and 517, the holder's face hidden behind the knife and too
        little of it seen beside it for a face cone, the knife was lifted into the holder. false: not used. */
    bool solidContacts = true;
    /** With solidContacts: a neighbour the believed scene has touching the object but whose contact the points of
        this look do not show (fewer than solidMinPoints touching points: the contact region fell into segments too
        small to name) is still taken as touched from the side, all of the object's points standing for the touching
        ones. Scenario 4 seed 635 with a drop (tuning): in one look the knife's lower
        half and the holder's top were slivers of fewer than 200 pixels, the knife seemed to float beside its
        holder, and it was lifted along (0.09, 0.03, 1.00) into it. */
    bool believedContacts = true;
    int solidMinPoints = 10;
    double solidTopMargin = 0.01;
    double sweepReach = 0.15;     //!< the world's approach / retreat travel, metres
    double sweepRadius = 0.002;   //!< an obstacle point this close to a moving point's path is run into, metres
    double gripperRadius = 0.02;  //!< the gripper capsule ahead of the object along the approach, metres
    int sweepHits = 5;            //!< obstacle points run into before the sweep counts as a collision (noise)
    int sweepCandidates = 60;     //!< free directions tried (largest clearance first) when the centre collides
    /** A joining push is aimed at the target's centroid, or turned by up to this angle (5 degree steps) to the
        first direction whose way in from behind is free and whose perceived path meets the target first. */
    double pushTurnDeg = 40;
    /** The push path's footprint is the perceived radius plus this (metres): the unseen back of the pushed object
        and the touching threshold (scenario 1 seed 407: with the bare radius a contact with the green apple beside
        the path was missed). */
    double pushPathWiden = 0.02;
    /** The transport of a pick and place (transportCommand) keeps the lowest point of the carried object and gripper
        this far above the highest perceived point along its way (metres), and its descent ends with the object's
        bottom this far above the destination's top (place() lowers it the rest): perception error of the tops and of
        the carried object's extent (its centroid, from the seen side, was 1-2 cm off the true centre). */
    double transportMargin = 0.03;
    /** A joining push none of whose directions (pushTurnDeg) meets the secondary first becomes a pick and place to the
        secondary's free side and a push from there: the spot nearest main, on a ring clearance beyond the touching
        distance around the secondary's centroid, clear of the others, whose push path meets the secondary first and
        whose way in from behind (sweepReach plus the gripper) is free (thesis 3.3: "pick and place and pushing
        both may be used to place an object at a different position on top of a table"). false: the push with the
        first free way in, as before. */
    bool relocatePush = true;
    double gripperHalfLength = 0.05;  //!< half length of the gripper capsule's axis (the world's), metres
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
receives the forbidden cones it avoided (empty without reasoning). @p touching: objects of @p seen that the believed
scene has touching @p object (ExecutorParams::believedContacts). */
cv::Vec3d approachDirection(int object, const Perception& seen, const cv::Vec3d& viewpoint,
                            const ExecutorParams& params, double* halfAngleDeg, double* ms, std::string* why,
                            const std::vector<cv::secperc::DirectionCone>& learned = {},
                            std::vector<cv::secperc::DirectionCone>* forbidden = nullptr,
                            const std::vector<int>& touching = {});

/** @brief The MOVE that carries object @p object of @p seen, grasped along the unit @p approach and lifted by
params.sweepReach along it, to @p spot (on @p destination), planned from the perception only: `at` = (x, y) after
the lift and the transfer height of the object's centroid, `target` = (x, y) of @p spot and the height where the
descent ends (its bottom params.transportMargin above spot's z). The transfer height keeps the lowest point of the
object and of the gripper (estimated from its points, what it rests on and the gripper capsule along @p approach)
transportMargin above the highest point of every other perceived object (unmatched segments included) within the
horizontal reach of object and gripper of the straight way from the lifted position to @p spot, and the table
(z = 0); never below the lifted position. CV_Error(StsBadArg) for a bad object id, a non-unit @p approach or a
non-finite @p spot. */
PrimitiveCommand transportCommand(const Perception& seen, int object, const cv::Vec3d& approach, const cv::Vec3d& spot,
                                  const std::string& destination, const ExecutorParams& params);

/** @brief Distance the perceived object @p object of @p seen travels along the horizontal part of @p direction
before its footprint (a disc of its perceived radius plus @p widen around its centroid) meets a perceived point of another
object; that object in @p first (an unmatched segment counts as the object it is part of, -2 if none; -1 and
infinity if nothing lies ahead). 0 if something already overlaps the footprint ahead. */
double pushPathGap(const Perception& seen, int object, const cv::Vec3d& direction, double widen, int* first);
/** @brief pushPathGap() as if object @p object of @p seen stood at (x, y) @p from (its own points left out). */
double pushPathGap(const Perception& seen, int object, const cv::Vec2d& from, const cv::Vec3d& direction, double widen,
                   int* first);

/** @brief Obstacle points of @p obstacle that @p moving (points around @p centroid) runs into when it moves by up
to @p reach along unit @p d: points within @p radius of a moving point's path (beyond the point itself) or within
@p gripperRadius of the gripper's axis ahead of the object. */
int sweptHits(const std::vector<cv::Vec3f>& moving, const cv::Vec3d& centroid, const std::vector<cv::Vec3f>& obstacle,
              const cv::Vec3d& d, double reach, double radius, double gripperRadius);

/** @brief Runs one command in the simulated world. */
PrimitiveResult executeCommand(ArmWorld& world, const PrimitiveCommand& command);

}  // namespace arm
}  // namespace rv

#endif
