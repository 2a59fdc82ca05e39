// Forward simulation of actions on the SEC level (thesis 3.2.6: "each branch is simulated using the
// postconditions from Tab. 3.4").
#ifndef OPENCV_SEC_SIMULATOR_HPP
#define OPENCV_SEC_SIMULATOR_HPP

#include "opencv2/sec/affordance.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** One step of a plan: an action of the ontology with its role objects. */
struct CV_EXPORTS_W_SIMPLE PlanStep {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** Step by action index and roles (-1: none). */
    CV_WRAP PlanStep(int action_ = -1, const RoleBinding& roles_ = RoleBinding()) : action(action_), roles(roles_) {}
    CV_PROP_RW int action;         //!< index in Ontology::actions()
    CV_PROP_RW RoleBinding roles;  //!< main / primary / secondary ids
};

/** The scene after executing @p action with @p roles (no precondition check; see evaluateAffordance()).
Applies ActionEffect: detaches main, attaches it to secondary, creates a piece or moves the load. */
CV_EXPORTS Scene simulateAction(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles);

/** Number of relation changes from @p before to @p after; objects that exist only in @p after count as
having been A before (a new piece changes A to T / N). */
CV_EXPORTS int relationChanges(const SemanticEventMatrix& before, const SemanticEventMatrix& after);

/** Structure of main after an action as Table 3.4 states it: the set of Fig. 3.9 types of main's
subgraphs in @p scene. */
CV_EXPORTS StructureSet structuresAround(const Scene& scene, int main);

//! @}

}  // namespace sec
}  // namespace cv

#endif
