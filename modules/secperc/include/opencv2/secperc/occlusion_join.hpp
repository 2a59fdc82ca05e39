// Segments seen on both sides of an occluder in front of them: pieces of one surface behind it.
#ifndef OPENCV_SECPERC_OCCLUSION_JOIN_HPP
#define OPENCV_SECPERC_OCCLUSION_JOIN_HPP

#include <opencv2/core.hpp>
#include <utility>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of occludedNeighbours(). */
struct CV_EXPORTS OcclusionJoinParams {
    int minCrossings = 3;        //!< image rows + columns that must cross from one segment to the other
    double maxGap = 0.05;        //!< largest 3-D distance (metres) of the two ends of a crossing: the widest gap an
                                 //!< occluder leaves in one surface (secperc_sim's gripper: 4 cm diameter + 1 cm)
    double frontMargin = 0.005;  //!< every occluder pixel of a crossing lies this much (metres) in front of the
                                 //!< straight line between its two ends
    int maxFringe = 2;           //!< unlabelled valid pixels (segment borders) a crossing may also pass
};

/** Pairs (a, b), a < b, of segment labels of @p labels (CV_32SC1, 0 = none) whose facing borders are separated
in the image only by occluder pixels (@p occluder, CV_8UC1, non-zero = occluder, e.g. the hand), invalid points
and at most params.maxFringe other unlabelled pixels, on at least params.minCrossings rows and columns, where
each such crossing passes at least one occluder pixel, every occluder pixel on it is at least params.frontMargin
in front of the straight 3-D line between the crossing's two ends (@p points, CV_32FC3, NaN = invalid; depth =
z), and those ends are at most params.maxGap apart in 3-D. Such segments can be one surface seen on both sides
of the occluder (push_apart: the gripper in front of main); segments far apart in depth behind it are not
paired. Occluder pixels that carry a label are not segments here. Sorted by (a, b). CV_Error(StsBadArg)
naming the argument on a wrong type or size or a bad parameter. */
CV_EXPORTS std::vector<std::pair<int, int>> occludedNeighbours(
    const cv::Mat& labels, const cv::Mat& points, const cv::Mat& occluder,
    const OcclusionJoinParams& params = OcclusionJoinParams());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
