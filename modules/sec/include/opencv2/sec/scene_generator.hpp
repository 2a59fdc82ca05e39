// Generated cluttered scenes for benchmarks and tests of the planner's cost growth.
#ifndef OPENCV_SEC_SCENE_GENERATOR_HPP
#define OPENCV_SEC_SCENE_GENERATOR_HPP

#include "opencv2/sec/scene.hpp"

namespace cv {
namespace sec {

//! @addtogroup sec
//! @{

/** A cluttered table scene with towers, for the task "pick_and_place board plate".

Objects: `table` (the support, id 0), `board` (1), `plate` (2), then @p piledOnBoard objects `pile_<k>`
stacked on the board in towers of height two (pile_0 on the board, pile_1 on pile_0, pile_2 on the board, ...),
so the shortest plan has piledOnBoard + 1 actions, then clutter objects `clutter_<k>` until @p numObjects:
each stands on the table, on an earlier clutter object (a tower) or beside one, drawn with cv::RNG(@p seed).
CV_Error(StsBadArg) if numObjects < 3 + piledOnBoard or piledOnBoard < 0. */
CV_EXPORTS Scene makeClutteredScene(int numObjects, int piledOnBoard, uint64 seed = 1);

//! @}

}  // namespace sec
}  // namespace cv

#endif
