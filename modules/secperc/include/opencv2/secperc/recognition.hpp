// Action recognition: a perceived SEC against the actions of the ontology, with roles and a similarity.
#ifndef OPENCV_SECPERC_RECOGNITION_HPP
#define OPENCV_SECPERC_RECOGNITION_HPP

#include <opencv2/sec/affordance.hpp>
#include <opencv2/sec/event_chain.hpp>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** One recognised action with its object roles. */
struct CV_EXPORTS Recognition {
    std::string action;      //!< ontology name
    sec::RoleBinding roles;  //!< main / primary / secondary ids in the chain's objects
    double similarity = 0;   //!< fraction of object pairs (hand excluded) whose final relation the action's
                             //!< simulated effect predicts
    bool afforded = false;   //!< cv::sec::evaluateAffordance() allows it on the first keyframe's scene
};

/** Matches @p chain (objects @p names, supports @p supports, the hand @p hand) against the ontology.

For every candidate action and every binding of its roles: main is an object the hand touches in some
keyframe; the role rules of Table 3.2 must hold (pick and place: secondary = what main stood on at the start;
put on top: secondary is not a support and main did not touch it; take down: main stood on no support;
push apart: primary touched main; actions "without main support" need a keyframe where main touches only the
hand, those "with main support" none). The first keyframe (without the hand) is simulated forward with the
action (cv::sec::simulateAction) and compared with the last. Returns all bindings best first (similarity, then
the ontology priority, then afforded first). CV_Error(StsBadArg) naming the parameter if the hand or a support
is out of range, a candidate is not in the ontology, or the chain is empty. */
CV_EXPORTS std::vector<Recognition> recogniseAction(const sec::SemanticEventChain& chain,
                                                    const std::vector<std::string>& names,
                                                    const std::vector<int>& supports, int hand,
                                                    const sec::Ontology& ontology,
                                                    const std::vector<std::string>& candidates);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
