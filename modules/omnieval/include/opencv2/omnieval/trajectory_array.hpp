// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_TRAJECTORY_ARRAY_HPP
#define OPENCV_OMNIEVAL_TRAJECTORY_ARRAY_HPP

#include "opencv2/omnieval/trajectory_eval.hpp"

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @name Trajectories as arrays
The array form of the trajectory functions, for OpenCV's Python binding generator (cv2.omnieval) and the
standalone robovision package, which both call exactly these: a trajectory is an (N, 8) array, one pose per
row "t x y z qx qy qz qw" (the columns of an rpg trajectory file), CV_64F or CV_32F, one channel (or an
(N, 1) array of 8 channels). Python sees each *Array function under the name in its CV_EXPORTS_AS.
@{ */

/** @brief The (N, 8) CV_64F array of a trajectory (empty Mat for an empty trajectory). */
CV_EXPORTS Mat trajectoryToMat(const Trajectory& trajectory);

/** @brief The trajectory of an (N, 8) array. Throws StsBadArg naming @p name and the value for another shape
or depth, a non-finite entry, a zero quaternion (row given) or timestamps that do not strictly increase;
quaternions are normalised. An empty array gives an empty trajectory. */
CV_EXPORTS Trajectory trajectoryFromMat(InputArray trajectory, const std::string& name = "trajectory");

/** @brief readTrajectory() into an (N, 8) CV_64F array. */
CV_EXPORTS_AS(readTrajectory) void readTrajectoryArray(const String& path, OutputArray trajectory);

/** @brief writeTrajectory() of an (N, 8) array (at least one pose: StsBadArg otherwise). */
CV_EXPORTS_AS(writeTrajectory)
void writeTrajectoryArray(const String& path, InputArray trajectory, const String& header = String());

/** @brief pathLength() of an (N, 8) array. */
CV_EXPORTS_AS(pathLength) double pathLengthArray(InputArray trajectory);

/** @brief alignPositions() of corresponding (N, 3) position arrays (CV_64F or CV_32F; or N x 1, 3 channels);
alignment by name (parseAlignment()). StsBadArg names the array of another shape. */
CV_EXPORTS_AS(alignPositions)
Similarity alignPositionsArray(InputArray est, InputArray gt, const String& alignment = "sim3");

/** @brief evaluateTrajectory() of two (N, 8) arrays, alignment by name ("sim3", "se3", "posyaw", "none"). */
CV_EXPORTS_AS(evaluateTrajectory)
TrajectoryErrors evaluateTrajectoryArray(InputArray gt, InputArray est, const String& alignment = "sim3",
                                         double maxDt = 0.02);

/** @brief The matched positions of an evaluation as (M, 3) CV_64F arrays: ground truth and the aligned estimate
(TrajectoryErrors::gtPositions, TrajectoryErrors::estAligned). */
CV_EXPORTS_W void matchedPositions(const TrajectoryErrors& errors, OutputArray gtPositions, OutputArray estAligned);

/** @} */

//! @}

}  // namespace omnieval
}  // namespace cv

#endif
