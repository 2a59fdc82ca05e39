// The action ontology as data (thesis 3.2.1, 3.2.6, Tables 3.1-3.4).
#ifndef OPENCV_SEC_ONTOLOGY_HPP
#define OPENCV_SEC_ONTOLOGY_HPP

#include "opencv2/sec/subgraph.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** Set of allowed Fig. 3.9 structures as a bit mask (bit StructureType). */
typedef unsigned StructureSet;
/** Bit of one structure in a StructureSet. */
inline StructureSet structureBit(StructureType t) { return 1u << (unsigned)t; }

/** What an action does to the relations when simulated (postconditions, Table 3.4, made concrete).

The SEC-level postcondition table only says which Fig. 3.9 structure main ends in; to simulate a scene
forward the planner needs the relation changes, given here in terms of the object roles of 3.2.1. */
struct CV_EXPORTS ActionEffect {
    /** Which touching relations of main become N: none, all (main is lifted, e.g. pick and place) or
        only the one with primary (main is separated from primary, e.g. push apart). */
    enum Detach {
        DETACH_NONE = 0,    //!< main keeps all its relations
        DETACH_ALL = 1,     //!< main is lifted: all its T relations become N
        DETACH_PRIMARY = 2  //!< main is pushed away from primary (which must be beside it)
    };
    Detach detach = DETACH_NONE;   //!< which relations of main end
    bool attachSecondary = false;  //!< main ends touching secondary (main joins secondary)
    bool createPiece = false;      //!< a new object "<main>_piece" appears touching main and its supports
    bool loadToSecondary = false;  //!< the load (lowest-id absent object) appears touching secondary (pour)
};

/** One action of the ontology. */
struct CV_EXPORTS ActionDefinition {
    std::string name;                //!< snake_case thesis name: "pick_and_place", "cut", ...
    int number = 0;                  //!< row of Table 3.1/3.3 (27-30 for the additions), 0 if none
    int type = 0;                    //!< manipulation type of Table 3.1: 1 hand-only, 2 separation, 3 release
    std::string goal;                //!< goal category of Table 3.1: "r", "d", "t", "b", "c", "h", "d/r"
    std::string category;            //!< Table 3.2: "with_main_support", "without_main_support", "load_container"
    bool needsPrimary = false;       //!< role primary (3.2.1): initially touches main
    bool needsSecondary = false;     //!< role secondary (3.2.1): initially does not touch main
    StructureSet preMain = 0;        //!< Table 3.3, left: allowed structures around main
    bool secondaryRelevant = false;  //!< false where Table 3.3 has "n" for the secondary columns
    StructureSet preSecondary = 0;   //!< Table 3.3, right: allowed structures around secondary
    StructureSet postMain = 0;       //!< Table 3.4: possible structures of main after the action
    bool changesStructure = false;   //!< 3.2.6 flag "changes the SEC structure": expands the plan tree
    bool needsHighLevel = false;     //!< "n" of Table 3.8: needs object knowledge, undecidable on SEC level
    bool sameSupport = false;        //!< with main support (Table 3.2): secondary must stand on main's support
    int priority = 100;              //!< tie-break between actions giving the same step (lower first)
    ActionEffect effect;             //!< relation changes used by the simulator
};

/** The action ontology, read from YAML so users can add actions without recompiling. */
class CV_EXPORTS_W_SIMPLE Ontology {
public:
    /** Reads the ontology file (key `actions`, one map per action; see data/sec/ontology.yml).
        CV_Error(StsBadArg) naming file, key and entry on a missing or malformed field. */
    CV_WRAP static Ontology load(const std::string& filename);
    /** Parses ontology YAML held in memory; @p source names it in error messages. */
    CV_WRAP static Ontology parse(const std::string& yamlText, const std::string& source);
    /** All actions in file order. */
    const std::vector<ActionDefinition>& actions() const { return actions_; }
    /** Index of the action called @p name, or -1. */
    CV_WRAP int find(const std::string& name) const;
    /** The action called @p name; CV_Error(StsBadArg) naming @p name if unknown. */
    const ActionDefinition& get(const std::string& name) const;
    /** Adds an action (CV_Error if the name exists already). */
    void add(const ActionDefinition& action);

private:
    std::vector<ActionDefinition> actions_;
};

//! @}

}  // namespace sec
}  // namespace cv

#endif
