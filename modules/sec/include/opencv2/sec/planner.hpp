// The SEC planner: tree search over simulated SEMs (thesis 3.2.6, Fig. 3.12).
#ifndef OPENCV_SEC_PLANNER_HPP
#define OPENCV_SEC_PLANNER_HPP

#include "opencv2/sec/simulator.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** The goal given to the planner: an action with its objects (Fig. 3.12 b). */
struct CV_EXPORTS_W_SIMPLE Goal {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** Goal by action index and roles (-1: none). */
    CV_WRAP Goal(int action_ = -1, const RoleBinding& roles_ = RoleBinding()) : action(action_), roles(roles_) {}
    CV_PROP_RW int action;         //!< index in Ontology::actions()
    CV_PROP_RW RoleBinding roles;  //!< main (required), secondary / primary as the action needs
};

/** Largest scene planSec() accepts. One expansion makes up to about (actions) x n^2 children, each kept as
a tree node (its relation changes against the start scene). Measured on the generated 5-step scene of 500
objects with the default options: 386732 nodes stored before maxNodes stopped the search, 2.3 s CPU, 174 MB
peak RSS; larger scenes are refused rather than left to run away (modules/sec/README.md, "Planner
scaling"). */
const int kMaxPlannerObjects = 500;

/** Largest PlannerOptions::maxLength planSec() accepts (issue #17: the depth of the plan tree, and so the
recursion depth of the listAll enumeration, is range-checked; the thesis plans have at most 5 actions). */
const int kMaxPlanLength = 64;

/** Parses "<action> <main> [<secondary>]" (names as in the scene / ontology). CV_Error(StsBadArg) naming
the goal text and the offending word on an unknown action or object, a missing main or secondary, or
extra words. */
CV_EXPORTS_W Goal parseGoal(const std::string& text, const Scene& scene, const Ontology& ontology);
/** "action main [secondary]" with names, the inverse of parseGoal(). */
CV_EXPORTS_W std::string formatGoal(const Goal& goal, const Scene& scene, const Ontology& ontology);

/** Planner options. */
struct CV_EXPORTS_W_SIMPLE PlannerOptions {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** maxLength 5, best plan only, 200000 nodes, 256 MiB. */
    CV_WRAP PlannerOptions() : maxLength(5), listAll(false), maxNodes(200000), maxMemoryBytes(size_t(256) << 20) {}
    CV_PROP_RW int maxLength;  //!< maximum number of actions in a plan, the goal action included, [1, kMaxPlanLength]
    CV_PROP_RW bool listAll;   //!< list all loop-free solutions up to maxLength, not only the best
    /** Budget of tree nodes kept in memory (one SEM each): no node is expanded once the tree holds this
        many, which bounds memory and time on huge trees (PlanResult::budgetExhausted tells; the search then
        returns the plans found so far, an empty result if none). Default 200000 (the `sec` tool's
        --max-nodes); >= 1. */
    CV_PROP_RW size_t maxNodes;
    /** Budget of bytes of the stored tree (per node: its bookkeeping and relation changes): no node is
        expanded once the tree holds this much; together with maxNodes it bounds the memory. Default 256 MiB;
        >= 1. */
    CV_PROP_RW size_t maxMemoryBytes;
};

/** A plan: preparation steps followed by the goal action. */
struct CV_EXPORTS_W_SIMPLE Plan {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** No steps. */
    CV_WRAP Plan() : relationChanges(0) {}
    CV_PROP_RW std::vector<PlanStep> steps;  //!< in execution order, the last one is the goal action
    CV_PROP_RW int relationChanges;          //!< total relation changes of all steps (the "length of the SEC")
};

/** Result of planning. */
struct CV_EXPORTS_W_SIMPLE PlanResult {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** No plans, nothing expanded. */
    CV_WRAP PlanResult() : expandedNodes(0), storedNodes(0), timeMs(0), budgetExhausted(false) {}
    CV_PROP_RW std::vector<Plan> plans;  //!< best first: fewer actions, then fewer relation changes, then ids
    CV_PROP_RW size_t expandedNodes;     //!< tree nodes whose children were generated
    CV_PROP_RW size_t storedNodes;       //!< tree nodes kept in memory (one SEM each): the memory bound
    CV_PROP_RW double timeMs;            //!< wall time of the search
    CV_PROP_RW bool budgetExhausted;     //!< true if maxNodes stopped the search before it was complete
    /** True if at least one plan was found. */
    CV_WRAP bool found() const { return !plans.empty(); }
};

/** Plans @p goal from @p scene (thesis 3.2.6, Fig. 3.12).

The tree: the root is the current scene; a node is a solution if the goal action's preconditions hold
(evaluateAffordance() allowed); otherwise every allowed binding of every structure-changing action is
appended as a child, simulated with simulateAction(). A child whose SEM already appears on its branch
(loop) or whose branch would exceed maxLength is cut. Plans are ranked by number of actions, then by
total relation changes, then by the object ids of the steps (so the lower id is moved first), then by
action priority.

With listAll the whole tree is enumerated depth-first (exactly the thesis tree; exponential). Otherwise
the same tree is searched best-first on (actions + lower bound, relation changes, ids) and a node whose
SEM was already reached by a better-ranked branch is not expanded again: this returns the best plan of
the ranking above (the first entry listAll would give) without enumerating the tree. The lower bound
counts the objects piled on the goal's main / secondary, each of which must be moved by its own action
when the ontology lets no action lift a main with something on top.

Cost: a node is expanded by materialising its scene once; its children are kept as the few relations
they change (not as n x n matrices), effects shared by actions with the same ActionEffect are computed
once per binding, and levels are updated incrementally where that is exact. The answers (plans, expanded
and stored node counts) are those of the plain algorithm (test_plan_reference.cpp).

CV_Error(StsBadArg) if the goal's ids or action are out of range, maxLength outside [1, kMaxPlanLength],
maxNodes < 1, maxMemoryBytes < 1, or the scene has more than kMaxPlannerObjects objects. */
CV_EXPORTS_W PlanResult planSec(const Scene& scene, const Ontology& ontology, const Goal& goal,
                                const PlannerOptions& options = PlannerOptions());

/** Replays @p plan from @p scene: the scene after each step (size = plan.steps.size()). */
CV_EXPORTS_W std::vector<Scene> predictScenes(const Scene& scene, const Ontology& ontology, const Plan& plan);

/** "pick_and_place red_apple table" etc., one step. */
CV_EXPORTS_W std::string formatStep(const PlanStep& step, const Scene& scene, const Ontology& ontology);

/** The steps of @p plan from @p scene as formatStep() text, each named in the scene it is applied to (so a
piece made by a cut has its name, e.g. "cucumber_piece"). */
CV_EXPORTS_W std::vector<std::string> formatPlan(const Scene& scene, const Ontology& ontology, const Plan& plan);

//! @}

}  // namespace sec
}  // namespace cv

#endif
