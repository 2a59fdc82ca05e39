// Incremental Semantic Event Chain: per-frame relations in, keyframes out, memory flat over time.
#ifndef OPENCV_SECPERC_CHAIN_BUILDER_HPP
#define OPENCV_SECPERC_CHAIN_BUILDER_HPP

#include <opencv2/sec/event_chain.hpp>
#include <deque>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Builds a cv::sec::SemanticEventChain frame by frame. Relations may be changed back to an earlier frame
within the last @p window frames (the minimum-duration filter dates a change to the first frame of its run);
older frames are final and only their keyframes are kept, so memory does not grow with the frame count. */
class CV_EXPORTS SecBuilder {
public:
    /** @p window >= 1: how many recent frames stay editable. */
    explicit SecBuilder(int window = 2);
    /** Adds an object, absent (A) in every frame so far; returns its id. */
    int addObject(const std::string& name);
    /** Object @p child was part of object @p parent until now (a segment that separated from it): in every kept
        frame, child gets parent's relations to the other objects and touches parent where parent was present. */
    void inheritObject(int child, int parent);
    /** Starts frame @p frame (increasing) with the relations of the previous frame. */
    void beginFrame(int frame);
    /** Sets relation (i, j) from frame @p since (clamped to the editable window) to the current frame. */
    void set(int i, int j, sec::Relation r, int since);
    /** Sets relation (i, j) from frame @p since to the current frame, finalised frames included (a keyframe is
        added at @p since when needed; keyframes that become equal to their predecessor are dropped): for a
        relation found to be wrong after the editable window has passed it. CV_Error(StsBadArg) naming i / j on
        ids out of range, or before the first frame. */
    void rewrite(int i, int j, sec::Relation r, int since);
    /** First frame of the current run of relation (i, j): the earliest frame from which it has been the current
        relation without a break (finalised keyframes included). CV_Error(StsBadArg) naming i / j on ids out of
        range, or before the first frame. */
    int runStart(int i, int j) const;
    /** Relations of the current frame. */
    const sec::SemanticEventMatrix& current() const;
    /** Object names in id order. */
    const std::vector<std::string>& names() const { return names_; }
    /** The chain so far: the first frame and every frame whose relations differ from the previous one. */
    sec::SemanticEventChain chain() const;
    /** Frame indices of chain()'s keyframes. */
    std::vector<int> keyframes() const;

private:
    void finalise(const std::pair<int, sec::SemanticEventMatrix>& frame);
    void checkPair(int i, int j, const char* caller) const;
    int window_;
    std::vector<std::string> names_;
    std::deque<std::pair<int, sec::SemanticEventMatrix>> recent_;
    std::vector<std::pair<int, sec::SemanticEventMatrix>> keyframes_;
};

//! @}

}  // namespace secperc
}  // namespace cv

#endif
