// Scoring perceived SECs against the simulator's ground truth (the benchmark of the module README).
#ifndef OPENCV_SECPERC_EVALUATION_HPP
#define OPENCV_SECPERC_EVALUATION_HPP

#include <opencv2/sec/event_chain.hpp>
#include <map>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Accumulates pixel overlaps between perceived objects and ground-truth labels over a sequence, then
assigns each perceived object the ground-truth object it overlaps most. */
class CV_EXPORTS ObjectMatcher {
public:
    /** Adds one frame: @p estimated CV_32S 1 + perceived id (0 = none), @p truth CV_32S 1 + true id. */
    void add(const cv::Mat& estimated, const cv::Mat& truth);
    /** True id of every perceived id in [0, estimatedCount), -1 if it never overlapped anything. */
    std::vector<int> assignment(int estimatedCount) const;

private:
    std::map<std::pair<int, int>, long> overlap_;
};

/** How a perceived chain compares with the true one. */
struct CV_EXPORTS ChainScore {
    bool equal = false;             //!< same keyframe count and every SEM equal after mapping the objects
    int trueKeyframes = 0;          //!< keyframes of the truth
    int estimatedKeyframes = 0;     //!< keyframes perceived
    double meanKeyframeOffset = 0;  //!< mean |frame difference| of corresponding keyframes (when counts agree)
    long truePositives = 0;         //!< frame-pairs touching in both (per frame, over all true object pairs)
    long falsePositives = 0;        //!< perceived touching, truly not
    long falseNegatives = 0;        //!< truly touching, perceived not
};

/** Compares per-frame relations (@p truth[f], @p estimated[f]: SEMs after frame f, estimated ones
possibly smaller when objects appeared later) and the two chains, through @p trueIdOf (perceived id -> true
id). True objects without a perceived counterpart count as perceived absent. */
CV_EXPORTS ChainScore compareChains(const sec::SemanticEventChain& truthChain, const std::vector<int>& truthKeyframes,
                                    const std::vector<sec::SemanticEventMatrix>& truth,
                                    const sec::SemanticEventChain& estimatedChain,
                                    const std::vector<int>& estimatedKeyframes,
                                    const std::vector<sec::SemanticEventMatrix>& estimated,
                                    const std::vector<int>& trueIdOf);

/** The per-frame SEMs a chain stands for: frame f holds the SEM of the last keyframe at or before f (the
SEM of the first keyframe before it). CV_Error(StsBadArg) if the chain is empty or the keyframe count differs. */
CV_EXPORTS std::vector<sec::SemanticEventMatrix> chainFrames(const sec::SemanticEventChain& chain,
                                                             const std::vector<int>& keyframes, int frames);

/** Segmentation quality summed over frames (add() one frame at a time). */
struct CV_EXPORTS SegmentationScore {
    long trueObjects = 0;     //!< (frame, true object) instances with at least one pixel
    double iouSum = 0;        //!< sum over them of the best IoU with any estimated segment
    long overSegmented = 0;   //!< instances split: at least two segments each hold >= minShare of its pixels
    long underSegmented = 0;  //!< (frame, segment) instances holding >= minShare of two or more true objects
    long segments = 0;        //!< (frame, estimated segment) instances
    /** Mean best IoU, 0 if there is no true object. */
    double meanIoU() const { return trueObjects ? iouSum / trueObjects : 0.0; }
    /** Adds frame @p estimated (CV_32S, 0 = none) against @p truth (CV_32S, 0 = background); labels are
        any positive integers. CV_Error(StsBadArg) naming the argument on a wrong type or size or a
        @p minShare outside (0, 0.5]. */
    void add(const cv::Mat& estimated, const cv::Mat& truth, double minShare = 0.1);
};

//! @}

}  // namespace secperc
}  // namespace cv

#endif
