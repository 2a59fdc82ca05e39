// Scene graph, Semantic Event Matrix and the YAML scene format (thesis 3.2.2).
#ifndef OPENCV_SEC_SCENE_HPP
#define OPENCV_SEC_SCENE_HPP

#include <opencv2/core.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** Relation between two objects in a keyframe (thesis 3.2.2): touching, not touching, absent. */
/* A plain enum (not `: uint8_t`): OpenCV's binding parser reads no underlying type; the SEM stores
   relations as bytes anyway. */
enum Relation {
    REL_NOT_TOUCHING = 0,  //!< "N"
    REL_TOUCHING = 1,      //!< "T"
    REL_ABSENT = 2         //!< "A": one of the two objects is not (yet / any more) in the scene
};

/** The letter the thesis prints for a relation: 'N', 'T' or 'A'. */
CV_EXPORTS char relationLetter(Relation r);

/** One object of a scene. The id is the index in Scene::objects (thesis: ids on the SEM diagonal). */
struct CV_EXPORTS_W_SIMPLE Object {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** An unnamed object with id -1. */
    CV_WRAP Object() : id(-1) {}
    CV_PROP_RW int id;                               //!< index in the scene, printed on the SEM diagonal
    CV_PROP_RW std::string name;                     //!< unique name, e.g. "red_apple"
    CV_PROP_RW std::vector<std::string> properties;  //!< words for the symbolic layer: "container", "liquid", ...
    /** True if the object carries the property word. */
    CV_WRAP bool hasProperty(const std::string& word) const;
};

/** Semantic Event Matrix: symmetric n x n matrix of relations; the diagonal implicitly holds the ids.

Stored as a dense byte array so that equality and hashing (loop detection in the planner) are cheap.
*/
class CV_EXPORTS_W_SIMPLE SemanticEventMatrix {
public:
    /** Empty matrix of size 0. */
    CV_WRAP SemanticEventMatrix() {}
    /** n x n matrix with every off-diagonal relation set to @p fill. */
    CV_WRAP explicit SemanticEventMatrix(int n, Relation fill = REL_NOT_TOUCHING);
    /** Number of objects. */
    CV_WRAP int size() const { return n_; }
    /** Relation between objects i and j (i != j); CV_Error on an index out of range. */
    CV_WRAP Relation at(int i, int j) const;
    /** Sets the relation of i and j and of j and i (the SEM is symmetric). */
    CV_WRAP void set(int i, int j, Relation r);
    /** Adds one object (row and column) with every relation set to @p fill; returns its id. */
    int addObject(Relation fill);
    /** Number of pairs (i < j) whose relation differs from @p other (sizes must match). */
    CV_WRAP int countChanges(const SemanticEventMatrix& other) const;
    /** Row strings exactly as the thesis prints the matrices of 3.3.3, e.g. "0 N N T T". */
    CV_WRAP std::vector<std::string> rows() const;
    /** Raw bytes (row major, diagonal 0), for hashing. */
    const std::vector<uint8_t>& data() const { return data_; }
    /** Same size and same relations. */
    bool operator==(const SemanticEventMatrix& o) const { return n_ == o.n_ && data_ == o.data_; }
    /** Not operator==. */
    bool operator!=(const SemanticEventMatrix& o) const { return !(*this == o); }

private:
    int n_ = 0;
    std::vector<uint8_t> data_;
};

/** A scene: objects, which of them are supports (always below, thesis 3.2.4) and the current SEM. */
struct CV_EXPORTS_W_SIMPLE Scene {
    /* Defaults in constructors rather than member initialisers: OpenCV 4.6's Python binding parser
       reads `int x = 1;` as a property named "x = 1". */
    /** An empty scene (no objects). */
    CV_WRAP Scene() : touchingList(false) {}
    CV_PROP_RW std::vector<Object> objects;  //!< objects in id order
    CV_PROP_RW std::vector<int> supports;    //!< ids of supporting objects (table, ...), sorted
    CV_PROP_RW SemanticEventMatrix sem;      //!< current relations
    /** How the file gave the relations: true for the `touching` pair list, false for `sem` rows.
        writeScene() writes the same form back. */
    CV_PROP_RW bool touchingList;

    /** Number of objects. */
    CV_WRAP int size() const { return (int)objects.size(); }
    /** Id of the object called @p name, or -1. */
    CV_WRAP int find(const std::string& name) const;
    /** Id of the object called @p name; CV_Error(StsBadArg) naming @p what and the name if unknown. */
    CV_WRAP int require(const std::string& name, const std::string& what) const;
    /** True if @p id is one of the supports. */
    CV_WRAP bool isSupport(int id) const;
    /** True if every relation of @p id is A (the object is not in the scene, e.g. hidden sauce). */
    CV_WRAP bool isAbsent(int id) const;
    /** Name of an object id (CV_Error if out of range). */
    CV_WRAP const std::string& name(int id) const;
    /** Adds an object with every relation A; returns its id (used when an action creates a piece). */
    int addObject(const std::string& name, const std::vector<std::string>& properties = {});
    /** Checks the invariants (unique names, at least one support, sizes); CV_Error naming @p source. */
    CV_WRAP void validate(const std::string& source = "scene") const;
};

/** Reads a YAML scene (keys `objects`, `supports`, `sem` or `touching`, optional `properties`).
Rejects an asymmetric matrix, an unknown name, a duplicated name or a missing support with
CV_Error(StsBadArg) whose message names the file, the key and the entry. */
CV_EXPORTS_W Scene readScene(const std::string& filename);
/** Parses a scene from YAML text held in memory; @p source names it in error messages. */
CV_EXPORTS_W Scene parseScene(const std::string& yamlText, const std::string& source);
/** Writes a scene in the same YAML form readScene() reads; reading the result gives the same scene
and writing a scene that was read from a file written by this function produces the same bytes. */
CV_EXPORTS_W void writeScene(const std::string& filename, const Scene& scene);
/** The YAML text writeScene() would write. */
CV_EXPORTS_W std::string formatScene(const Scene& scene);

//! @}

}  // namespace sec
}  // namespace cv

#endif
