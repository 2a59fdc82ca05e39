// Decomposition of a scene around a main object into the three subgraphs of Fig. 3.9 (thesis 3.2.4).
#ifndef OPENCV_SEC_SUBGRAPH_HPP
#define OPENCV_SEC_SUBGRAPH_HPP

#include "opencv2/sec/scene.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** The three subgraph types of Fig. 3.9. */
enum StructureType {
    STRUCT_ALONE = 0,  //!< Fig. 3.9a: main touches only its support(s)
    STRUCT_SIDE = 1,   //!< Fig. 3.9b: main touches another object that also stands on a support
    STRUCT_TOWER = 2   //!< Fig. 3.9c: another object lies on top of main
};

/** Short name used in files and messages: "alone", "side", "tower". */
CV_EXPORTS const char* structureName(StructureType t);
/** Inverse of structureName(); also accepts the figure letters "a", "b", "c"; returns -1 if unknown. */
CV_EXPORTS int parseStructure(const std::string& word);

/** One subgraph around a main object: main, its supports (below it) and up to one more object. */
struct CV_EXPORTS Subgraph {
    StructureType type = STRUCT_ALONE;  //!< Fig. 3.9 type
    int main = -1;                      //!< the object the decomposition is centred on
    int primary = -1;                   //!< the other object (-1 for STRUCT_ALONE)
    std::vector<int> supports;          //!< objects directly below main
};

/** Height of every object above the supports: 0 for supports, 1 for objects touching a support,
2 for objects on those, ... (breadth-first over T relations; thesis 3.2.4: supports are always below).
-1 for objects not connected to any support (absent or hanging; not analysed, 3.2.4). */
CV_EXPORTS std::vector<int> objectLevels(const Scene& scene);

/** Subgraphs around @p main (Fig. 3.9, 3.10): one STRUCT_ALONE subgraph if main touches only its
supports, otherwise one subgraph per touching object that is not below main: STRUCT_SIDE if that object is
at main's height (it stands on a support), STRUCT_TOWER if it is higher (it lies on main). Objects main does
not touch are disregarded (Fig. 3.10c). Returns an empty list if main is a support, absent or hanging.
CV_Error(StsBadArg) if @p main is not an object id of the scene. */
CV_EXPORTS std::vector<Subgraph> decomposeAround(const Scene& scene, int main);
/** Same with precomputed objectLevels() (the planner calls this in its inner loop). */
CV_EXPORTS std::vector<Subgraph> decomposeAround(const Scene& scene, int main, const std::vector<int>& levels);

//! @}

}  // namespace sec
}  // namespace cv

#endif
