// Semantic Event Chain and Enriched Semantic Event Chain (thesis 3.2.2, 3.2.3, Eq. 3.2-3.5).
#ifndef OPENCV_SEC_EVENT_CHAIN_HPP
#define OPENCV_SEC_EVENT_CHAIN_HPP

#include "opencv2/sec/scene.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** A Semantic Event Chain: the list of SEMs at the keyframes where a relation changed (3.2.2). */
class CV_EXPORTS SemanticEventChain {
public:
    /** Chain over the given object names (the SEM size is the number of names). */
    explicit SemanticEventChain(const std::vector<std::string>& objectNames = {});
    /** Appends the SEM of a keyframe; CV_Error if its size differs from the object count or the
        keyframe index is not larger than the previous one. */
    void append(const SemanticEventMatrix& sem, int keyframe);
    /** Number of keyframes. */
    int length() const { return (int)sems_.size(); }
    /** SEM of keyframe number @p k (0-based position in the chain). */
    const SemanticEventMatrix& sem(int k) const;
    /** Camera frame index of keyframe number @p k. */
    int keyframe(int k) const;
    /** Total number of relation changes between consecutive SEMs ("length of the SEC", 3.2.6). */
    int relationChanges() const;
    /** The thesis short form (Fig. 3.5): one line per object pair whose relation changes, e.g.
        "main - hand: N T N" (ASCII hyphen), pairs in id order. */
    std::vector<std::string> shortForm() const;

private:
    std::vector<std::string> names_;
    std::vector<SemanticEventMatrix> sems_;
    std::vector<int> keyframes_;
};

/** One relation of an Enriched SEC: r and up to k unit pose vectors p_0..p_k (Eq. 3.5). */
struct CV_EXPORTS EnrichedRelation {
    Relation relation = REL_NOT_TOUCHING;  //!< r in {T, N, A}
    std::vector<cv::Vec3d> directions;     //!< unit vectors from the row object to the column object
};

/** Keyframe matrix K of an Enriched SEC (Eq. 3.3): relations with up to maxVectors unit pose vectors.

set() keeps the matrix consistent: the (j, i) entry holds the same relation and the negated vectors,
as in Eq. 3.2. */
class CV_EXPORTS EnrichedSemanticEventMatrix {
public:
    /** n x n matrix, all N without vectors; @p maxVectors is k of Eq. 3.5 (the thesis uses 8). */
    explicit EnrichedSemanticEventMatrix(int n = 0, int maxVectors = 8);
    /** Number of objects. */
    int size() const { return sem_.size(); }
    /** k: maximum number of pose vectors per relation. */
    int maxVectors() const { return maxVectors_; }
    /** Sets entry (i, j) and its mirror (j, i). CV_Error(StsBadArg) if more than maxVectors vectors are
        given or a vector is not of unit length (|p| = 1 within 1e-6, Eq. 3.5). */
    void set(int i, int j, Relation r, const std::vector<cv::Vec3d>& directions = {});
    /** Entry (i, j), i != j. */
    const EnrichedRelation& at(int i, int j) const;
    /** The plain SEM (relations only). */
    const SemanticEventMatrix& sem() const { return sem_; }

private:
    int maxVectors_ = 8;
    SemanticEventMatrix sem_;
    std::vector<EnrichedRelation> entries_;
};

/** Enriched Semantic Event Chain (3.2.3): the keyframe matrices K of Eq. 3.3 with their keyframe indices. */
class CV_EXPORTS EnrichedSemanticEventChain {
public:
    /** Chain over the given object names. */
    explicit EnrichedSemanticEventChain(const std::vector<std::string>& objectNames = {});
    /** Appends a keyframe matrix; CV_Error(StsBadArg) on a size mismatch or a keyframe index that does not
        increase. */
    void append(const EnrichedSemanticEventMatrix& k, int keyframe);
    /** Number of keyframes. */
    int length() const { return (int)matrices_.size(); }
    /** Keyframe matrix number @p k. */
    const EnrichedSemanticEventMatrix& matrix(int k) const;
    /** The plain SEC (relations only, same keyframes), e.g. for shortForm(). */
    SemanticEventChain plain() const;

private:
    std::vector<std::string> names_;
    std::vector<EnrichedSemanticEventMatrix> matrices_;
    std::vector<int> keyframes_;
};

//! @}

}  // namespace sec
}  // namespace cv

#endif
