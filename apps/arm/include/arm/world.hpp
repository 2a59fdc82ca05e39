// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmWorld: the simulated tabletop world the arm acts in (issue #14): a cv::secperc TabletopScene plus a gripper
// that executes the motion primitives of thesis 3.1 / 3.4.3 with physical checks.
#ifndef RV_ARM_WORLD_HPP
#define RV_ARM_WORLD_HPP

#include <opencv2/sec/scene.hpp>
#include <opencv2/secperc/tabletop.hpp>

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief Numbers of the gripper model and of the physical checks. */
struct ArmWorldParams {
    double gripperRadius = 0.02;      //!< gripper capsule radius (the tabletop hand's), metres
    double gripperHalfLength = 0.05;  //!< half length of the capsule's axis segment, metres
    double approachReach = 0.15;      //!< length of the approach / retreat sweep that must be free, metres
    double graspTolerance = 0.03;     //!< a grasp at a point grasps the object whose surface is this close
    double contact = 0.004;           //!< touching distance (TabletopScene::relations' default)
    double pushStop = 0.002;          //!< a pushed object stops when it is this close to another object
    double maxPush = 0.5;             //!< longest push, metres
    int sweepSamples = 300;           //!< surface samples per solid in the swept collision test
    double settleGap = 0.03;          //!< a dropped / shoved object comes to rest this far from others (it rolls
                                      //!< on): the world keeps objects touching or >= 3 cm apart, as the world
                                      //!< files do, which the perception's 2 cm touching threshold resolves
    /** A move keeps the held object's centre over the table and at most this high above its top (metres): the arm's
        reach; a path beyond it is refused. */
    double workspaceHeight = 0.6;
};

/** @brief What a primitive did: ok, or the reason it failed (the world is unchanged by a failed check). */
struct PrimitiveResult {
    bool ok = true;          //!< the primitive was executed
    bool collision = false;  //!< it failed because the approach / motion ran into an object
    std::string reason;      //!< why it failed (empty when ok)
    int object = -1;         //!< the object the primitive acted on (grasped, placed, pushed, created)

    /** @brief A failed result with @p why. */
    static PrimitiveResult failure(const std::string& why, bool collided = false);
};

/** @brief The tabletop world with a gripper. Ids are TabletopScene indices: the table is 0, the hand is
last; hidden objects (solid.visible == false, e.g. the sauce before pouring) exist but are not rendered.
Commands take world coordinates (what the arm computed from its perception), never object ids, so a wrong
perception makes a primitive fail or act on the wrong spot exactly as on a robot. */
class ArmWorld {
public:
    /** @brief The world of @p scene (it must hold a support first and a hand; CV_Error(StsBadArg) otherwise).
    @p properties: object name -> property words (the symbolic layer's), @p pieceColours: cuttable object
    name -> colour of the piece that cutting creates. */
    explicit ArmWorld(const cv::secperc::TabletopScene& scene, const ArmWorldParams& params = ArmWorldParams(),
                      const std::map<std::string, std::vector<std::string>>& properties = {},
                      const std::map<std::string, cv::Vec3b>& pieceColours = {});

    /** @brief The true state (for rendering and for the bench's ground truth; the arm never reads it). */
    const cv::secperc::TabletopScene& scene() const { return scene_; }
    /** @brief The true cv::sec scene (hand left out, properties attached). */
    cv::sec::Scene trueSecScene() const;
    /** @brief Index of the held object, -1 if the gripper is empty. */
    int holding() const { return held_; }
    /** @brief Parameters. */
    const ArmWorldParams& params() const { return params_; }

    /** @brief Grasps the object whose surface is nearest @p at (within graspTolerance), the gripper coming in
    along -@p approach (i.e. it sits on the object's side @p approach points to). Fails with a collision if the
    gripper at the grasp pose or its sweep along @p approach over approachReach touches another object. */
    PrimitiveResult grasp(const cv::Vec3d& at, const cv::Vec3d& approach);
    /** @brief Lifts the held object along @p direction by approachReach (the retreat of the grasp): fails with
    a collision if the object or the gripper would touch another object on the way (objects it rests on
    are ignored when @p direction does not point down). */
    PrimitiveResult lift(const cv::Vec3d& direction);
    /** @brief Carries the held object (with the gripper and what rests or hangs on it) along the arm's path: its
    centre straight up or down to @p height, horizontally to (x, y) of @p target, then straight to z of @p target.
    Every leg is swept like grasp() and lift() (5 mm steps, > 1 mm penetration); where the motion first enters
    another object the arm stops and lets go there (the object falls: dropHeld()) and the result is a collision.
    A path leaving the workspace (ArmWorldParams::workspaceHeight, or off the table) fails without moving.
    CV_Error(StsBadArg) naming @p target or @p height if they are not finite. */
    PrimitiveResult move(const cv::Vec3d& target, double height);
    /** @brief Lowers the held object at (x, y) of @p target onto the highest surface under its footprint and
    releases it: it rests on the top of what is below. The way there (horizontally at its height to (x, y), then
    down) is swept as in move(); a hit is a collision and the object falls there. Returns the object it rests on in
    `object`. */
    PrimitiveResult place(const cv::Vec3d& target);
    /** @brief Pushes the object nearest @p at horizontally along @p direction until it touches another object
    (or maxPush); the gripper comes from behind (-direction), collision-checked like grasp(). */
    PrimitiveResult push(const cv::Vec3d& at, const cv::Vec3d& direction);
    /** @brief Pours: grasps the vessel at @p vesselAt (approach @p approach), lifts it, tilts it over the
    container at @p containerAt and puts the vessel back where it stood; the lowest-id hidden object (the load)
    appears resting on the container's top, at the point farthest from what already lies there. */
    PrimitiveResult pour(const cv::Vec3d& vesselAt, const cv::Vec3d& containerAt, const cv::Vec3d& approach);
    /** @brief Cuts: grasps the tool at @p toolAt (approach @p approach), cuts the object at @p objectAt in two
    along its longer horizontal side (the new `<name>_piece` rests beside it, touching it, on the same
    support) and puts the tool back. */
    PrimitiveResult cut(const cv::Vec3d& objectAt, const cv::Vec3d& toolAt, const cv::Vec3d& approach);

    /** @brief Parks the empty gripper out of the camera's way (its start pose). */
    void park();
    /** @brief True if moving @p mover along @p direction by @p reach touches a visible object other than
    the ones in @p ignore: at some point of the motion (5 mm steps) one solid enters the other by more than
    1 mm (sliding along a touching face is free). The first such object's name in @p with. */
    bool sweepCollides(const cv::secperc::Primitive& mover, const cv::Vec3d& direction, double reach,
                       const std::vector<int>& ignore, std::string* with = nullptr) const;
    /** @brief The travel along @p direction (up to @p reach) of the first 5 mm step at which @p mover enters a
    visible object other than the ones in @p ignore (the sweepCollides() test; that object's name in @p with);
    infinity if it never does. */
    double firstHit(const cv::secperc::Primitive& mover, const cv::Vec3d& direction, double reach,
                    const std::vector<int>& ignore, std::string* with = nullptr) const;

    // Faults (issue #14): what goes wrong in the world, injected by the loop's FaultPlan.
    /** @brief The held object falls: it drops straight down onto what is below it (rolling on to the nearest place
    settleGap from the other objects) and the gripper is empty. */
    void dropHeld();
    /** @brief Someone else moves object @p object to (x, y) on the table (it rests on what is below there, rolling
    on like a dropped object if that spot is taken); what it carries (objects resting on it, or hanging on it like
    the knife in its holder, transitively) moves along and keeps its place on it. */
    void displace(int object, const cv::Vec2d& xy);
    /** @brief The next grasp slips: the gripper closes but the object stays where it was. */
    void slipNextGrasp() { slipNext_ = true; }
    /** @brief Object @p object is taken away (hidden), e.g. a missing tool. */
    void remove(int object);

    /** @brief The object whose surface is nearest @p at among visible non-support, non-hand objects and its
    distance in @p distance (-1 if none). */
    int objectNear(const cv::Vec3d& at, double* distance = nullptr) const;
    /** @brief objectNear() if its surface is within graspTolerance of @p at, else -1 (what a primitive acts on). */
    int objectWithin(const cv::Vec3d& at) const;
    /** @brief Index of object @p name; CV_Error(StsBadArg) naming it if unknown. */
    int require(const std::string& name) const;

private:
    cv::secperc::Primitive gripperAt(int object, const cv::Vec3d& approach) const;
    double restHeight(int object, const cv::Vec2d& xy, int* below) const;
    cv::Vec2d freeSpotOnTop(int support, int object) const;
    void settle(int object, const cv::Vec2d& xy);
    void settleFree(int object, const cv::Vec2d& xy, const std::vector<int>& carried = std::vector<int>(),
                    double highest = std::numeric_limits<double>::infinity());
    bool carriedFits(int object, const std::vector<int>& carried, const std::vector<cv::Vec3d>& offsets);
    std::vector<int> carriedBy(int object) const;
    bool penetratesAny(int object) const;
    bool clearOfOthers(int object, int below) const;
    std::vector<int> supportsOf(int object) const;
    PrimitiveResult releaseSlip();
    PrimitiveResult carryThrough(const std::vector<cv::Vec3d>& waypoints, const std::string& what);
    bool inWorkspace(const cv::Vec3d& p) const;

    cv::secperc::TabletopScene scene_;
    ArmWorldParams params_;
    std::map<std::string, std::vector<std::string>> properties_;
    std::map<std::string, cv::Vec3b> pieceColours_;
    cv::secperc::Primitive parkedGripper_;
    cv::Vec3d heldApproach_ = cv::Vec3d(0, 0, 1);
    int held_ = -1;
    int hand_ = -1;
    bool slipNext_ = false;
    bool slipped_ = false;  // the last grasp slipped: the primitives of that step run with an empty gripper
};

/** @brief Highest point of @p p along the unit direction @p d, measured from its centre (support function). */
double extentAlong(const cv::secperc::Primitive& p, const cv::Vec3d& d);
/** @brief Radius of a circle around the centre containing @p p seen from above. */
double footprintRadius(const cv::secperc::Primitive& p);

}  // namespace arm
}  // namespace rv

#endif
