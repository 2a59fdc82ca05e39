// Scripted manipulation actions over synthetic scenes: object poses per frame and the ground-truth SEC.
#ifndef OPENCV_SECPERC_ACTION_SCRIPT_HPP
#define OPENCV_SECPERC_ACTION_SCRIPT_HPP

#include "opencv2/secperc/tabletop.hpp"
#include <opencv2/sec/affordance.hpp>
#include <opencv2/sec/event_chain.hpp>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** A scripted action: the scene in every frame and what a perfect observer would perceive. */
struct CV_EXPORTS ActionSequence {
    std::string action;                               //!< ontology name: "push", "pick_and_place", ...
    sec::RoleBinding roles;                           //!< main / primary / secondary as object ids
    std::vector<TabletopScene> frames;                //!< the scene at every frame (same objects, moving poses)
    std::vector<sec::SemanticEventMatrix> relations;  //!< ground-truth SEM per frame (hand included)
    /** The ground-truth SEC: relations() at the first frame and wherever the SEM changes. */
    sec::SemanticEventChain chain() const;
    /** Frame indices of the keyframes of chain(). */
    std::vector<int> keyframes() const;
};

/** Actions scriptAction() can perform: push, pick_and_place, put_on_top, take_down, push_apart,
push_together. */
CV_EXPORTS std::vector<std::string> scriptedActions();

/** Scripts @p action on @p scene: the hand comes from above, touches main (from the side for the pushing
actions, from the top for the pick actions), moves it and leaves. Roles: main for all; secondary = the
object main ends on (put_on_top) or is pushed against (push_together); primary = the object main is pushed
away from (push_apart); pick_and_place and take_down place main on the table at @p target (world x, y).
@p framesPerPhase frames per linear motion phase (>= 2). CV_Error(StsBadArg) naming the action or role
if the action is unknown or the roles do not fit the scene (e.g. put_on_top with a main that is not on
the table). */
CV_EXPORTS ActionSequence scriptAction(const TabletopScene& scene, const std::string& action,
                                       const sec::RoleBinding& roles, const cv::Vec2d& target = cv::Vec2d(0, 0),
                                       int framesPerPhase = 6);

/** A random action sequence: a random scene prepared so the action fits (e.g. a tower for take_down),
action type @p actionIndex of scriptedActions() (or random if negative), same @p seed same sequence. */
CV_EXPORTS ActionSequence randomActionSequence(uint64 seed, int actionIndex = -1, int framesPerPhase = 6);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
