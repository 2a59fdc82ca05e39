// PDDL export of a planning task (thesis 3.4.3: the SEC domain in a domain definition language).
#ifndef OPENCV_SEC_PDDL_HPP
#define OPENCV_SEC_PDDL_HPP

#include "opencv2/sec/planner.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** PDDL domain and problem text for the same task planSec() solves.

Uses the requirements :strips :typing :negative-preconditions :disjunctive-preconditions
:universal-preconditions :existential-preconditions :conditional-effects (all within :adl). Relations are
the predicates (on ?x ?y) (x lies on y, from objectLevels()), (side ?x ?y) (touching at the same height)
and (support ?x); the Fig. 3.9 structures become quantified preconditions. Structure-changing actions
whose effect only detaches / attaches main are exported as operators; the goal action becomes an operator
that sets (goal-reached). Actions that create objects (cut) or move a load (pour) are exported only as
the goal operator (their effect is not modelled; see README). */
CV_EXPORTS void writePddl(const Scene& scene, const Ontology& ontology, const Goal& goal, std::string& domain,
                          std::string& problem);

//! @}

}  // namespace sec
}  // namespace cv

#endif
