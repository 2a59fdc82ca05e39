// Objects do not merge: a segment that holds two objects of the last frame is split between them.
#ifndef OPENCV_SECPERC_OBJECT_SPLIT_HPP
#define OPENCV_SECPERC_OBJECT_SPLIT_HPP

#include <opencv2/core.hpp>
#include <map>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of splitMergedObjects(). */
struct CV_EXPORTS ObjectSplitParams {
    double minShare = 0.2;       //!< an object of the last frame counts when it covered this share of the segment
    double minChromaGap = 0.01;  //!< objects closer in chromaticity cannot be told apart: no split
    int blur = 5;                //!< box filter side for the pixel chromaticity (odd, >= 1)
};

/** Largest label splitMergedObjects() accepts in its segments and previousObjects (its counts are dense). */
const int kMaxSplitLabel = 1 << 16;

/** Splits every segment of @p segments (CV_32S, 0 = none) whose pixels were, in the last frame, at least
@p params.minShare each of two or more objects of @p objectChroma (@p previousObjects: CV_32S, 1 + object id
per pixel, of the same size), between those objects: every pixel of the segment goes to the object of the
nearest chromaticity (b, g, r) / (b + g + r) of the blurred @p colour. The first object keeps the segment's
label, the others get new labels after the largest one. This is what keeps a placed object and its support
apart when LCCP joins them (flush stacked boxes). Returns the number of segments split. CV_Error(StsBadArg)
naming the argument on a wrong type or size, or a label above kMaxSplitLabel. */
CV_EXPORTS int splitMergedObjects(cv::Mat& segments, const cv::Mat& colour, const cv::Mat& previousObjects,
                                  const std::map<int, cv::Vec3f>& objectChroma,
                                  const ObjectSplitParams& params = ObjectSplitParams());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
