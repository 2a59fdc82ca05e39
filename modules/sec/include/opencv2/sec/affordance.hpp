// Affordance of a scene for an action and its objects (thesis 3.2.5, Table 3.3, Table 3.8).
#ifndef OPENCV_SEC_AFFORDANCE_HPP
#define OPENCV_SEC_AFFORDANCE_HPP

#include "opencv2/sec/ontology.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** Outcome of the affordance check of one action. */
enum AffordanceStatus {
    AFFORD_ALLOWED = 0,     //!< all SEC-level preconditions hold ("√" in Table 3.8)
    AFFORD_DENIED = 1,      //!< a precondition fails ("-")
    AFFORD_UNDECIDABLE = 2  //!< needs high-level object knowledge or a missing role object ("n")
};

/** "allowed", "denied" or "undecidable". */
CV_EXPORTS const char* affordanceName(AffordanceStatus s);

/** Objects bound to the roles of an action (ids, -1 when not given). */
struct CV_EXPORTS_W_SIMPLE RoleBinding {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** Roles by id (-1: not given); `RoleBinding{main, primary, secondary}` reads as before. */
    CV_WRAP RoleBinding(int main_ = -1, int primary_ = -1, int secondary_ = -1)
        : main(main_), primary(primary_), secondary(secondary_) {}
    CV_PROP_RW int main;       //!< object the hand manipulates
    CV_PROP_RW int primary;    //!< object main separates from
    CV_PROP_RW int secondary;  //!< object main joins
};

/** Result of the affordance check: status and the reason (which precondition failed). */
struct CV_EXPORTS Affordance {
    AffordanceStatus status = AFFORD_DENIED;  //!< allowed / denied / undecidable
    std::string reason;                       //!< human-readable reason, names objects and structures
};

/** Checks the SEC-level preconditions of @p action for the objects in @p roles (thesis 3.2.5):
layer 1 the roles' relations (primary touches main, secondary does not, same support for actions with
main support), layer 2 every Fig. 3.9 subgraph around main and, where relevant, around secondary.
Extra role objects the action does not use are ignored. CV_Error(StsBadArg) if an id is out of range. */
CV_EXPORTS Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles);
/** Same with precomputed objectLevels(). */
CV_EXPORTS Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles,
                                         const std::vector<int>& levels);
/** evaluateAffordance() for every action of the ontology, in ontology order. */
CV_EXPORTS std::vector<Affordance> affordAll(const Scene& scene, const Ontology& ontology, const RoleBinding& roles);

//! @}

}  // namespace sec
}  // namespace cv

#endif
