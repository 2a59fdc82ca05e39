// The files of a sequence evaluation: the ground truth secperc_sim writes and the perceived chain `secperc sec`
// writes (README "secperc_sim output", "secperc_eval").
#ifndef OPENCV_SECPERC_SEQUENCE_FILES_HPP
#define OPENCV_SECPERC_SEQUENCE_FILES_HPP

#include <opencv2/sec/affordance.hpp>
#include <opencv2/sec/event_chain.hpp>
#include <string>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** What secperc_sim's ground_truth.yml says about a sequence (the object geometry is not read). */
struct CV_EXPORTS GroundTruthSequence {
    std::vector<std::string> names;                   //!< objects in label order (label image value - 1)
    std::vector<int> supports;                        //!< ids of the supports
    int hand = -1;                                    //!< id of the hand, -1 if none
    std::vector<sec::SemanticEventMatrix> relations;  //!< SEM per frame
    std::vector<int> keyframes;                       //!< frames where the SEM changes (the first is 0)
    std::string action;                               //!< scripted action, empty for a still scene
    sec::RoleBinding roles;                           //!< its roles (ids)
    /** The true chain: relations at the keyframes. */
    sec::SemanticEventChain chain() const;
};

/** Reads secperc_sim's ground_truth.yml. CV_Error(StsBadArg) naming the file and the key on a missing,
unreadable or inconsistent file (a SEM of the wrong size, a keyframe or role out of range). */
CV_EXPORTS GroundTruthSequence readGroundTruth(const std::string& filename);

/** A perceived chain as `secperc sec` writes it (keys chain_objects and chain after the scene). */
struct CV_EXPORTS PerceivedChain {
    std::vector<std::string> names;  //!< perceived objects in id order ("table", "hand", "object_1", ...)
    sec::SemanticEventChain chain;   //!< the chain
    std::vector<int> keyframes;      //!< frame index of every keyframe
    /** Id of the object named "hand", -1 if none was perceived. */
    int hand() const;
};

/** The chain keys `secperc sec` appends to its scene file (readScene() ignores them). */
CV_EXPORTS std::string formatPerceivedChain(const std::vector<std::string>& names, const sec::SemanticEventChain& chain,
                                            const std::vector<int>& keyframes);

/** Reads the chain keys of a `secperc sec` output file. CV_Error(StsBadArg) naming the file and the key
on a missing or malformed file (no chain_objects, a SEM of the wrong size, keyframes not increasing). */
CV_EXPORTS PerceivedChain readPerceivedChain(const std::string& filename);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
