// The symbolic layer above the SEC planner (thesis 3.4.3, Fig. 3.22): rules over object properties.
#ifndef OPENCV_SEC_SYMBOLIC_HPP
#define OPENCV_SEC_SYMBOLIC_HPP

#include "opencv2/sec/planner.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** One rule, e.g. "cut happens on a cutting_surface" or "pour needs a container". */
struct CV_EXPORTS SymbolicRule {
    /** ON: the role object must lie on an object with the property; if not, the goal is preceded by
        "<via> <role object> <object with the property>" (the lowest id such object).
        IS: the role object itself must have the property; if not, the goal cannot be planned. */
    enum Kind { ON = 0, IS = 1 };
    std::string action;                  //!< action the rule constrains
    std::string role;                    //!< "main" or "secondary"
    Kind kind = IS;                      //!< ON or IS
    std::string property;                //!< property word, e.g. "cutting_surface"
    std::string via = "pick_and_place";  //!< action used to satisfy an ON rule
};

/** Rules read from YAML (key `rules`; see data/sec/rules.yml). */
class CV_EXPORTS SymbolicRules {
public:
    /** Reads a rules file; CV_Error(StsBadArg) naming file, key and entry. */
    static SymbolicRules load(const std::string& filename);
    /** Parses rules YAML held in memory; @p source names it in messages. */
    static SymbolicRules parse(const std::string& yamlText, const std::string& source);
    /** The rules in file order. */
    const std::vector<SymbolicRule>& rules() const { return rules_; }
    /** Expands a user goal into SEC-level goals (the last one is the user goal). Returns false and sets
        @p failure if an IS rule fails or no object has the property an ON rule asks for. */
    bool expand(const Scene& scene, const Ontology& ontology, const Goal& goal, std::vector<Goal>& goals,
                std::string& failure) const;

private:
    std::vector<SymbolicRule> rules_;
};

/** Plans a list of SEC-level goals one after the other from @p scene: the plan of each goal starts in
the scene the previous plan predicts. Returns one concatenated plan (best of each goal), or no plan if one
goal has none. expandedNodes and timeMs are summed. If @p stepsPerGoal is given it receives the number of
steps each goal contributes (its preparation steps plus its goal action). */
CV_EXPORTS PlanResult planSequence(const Scene& scene, const Ontology& ontology, const std::vector<Goal>& goals,
                                   const PlannerOptions& options = PlannerOptions(),
                                   std::vector<int>* stepsPerGoal = nullptr);

//! @}

}  // namespace sec
}  // namespace cv

#endif
