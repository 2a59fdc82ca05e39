// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_TRAJECTORY_HPP
#define OPENCV_OMNIEVAL_TRAJECTORY_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/quaternion.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @brief A timestamped pose, body (or camera) to world. */
struct CV_EXPORTS StampedPose {
    double t = 0;                           //!< timestamp (seconds)
    Vec3d position;                         //!< translation, world frame (metres)
    Quatd orientation = Quatd(1, 0, 0, 0);  //!< unit quaternion, body to world

    /** @brief Rotation matrix of orientation. */
    Matx33d rotation() const;
    /** @brief Builds a pose from a rotation matrix (re-orthonormalised). */
    static StampedPose fromRotation(double t, const Vec3d& position, const Matx33d& R);
};

/** @brief A trajectory: poses with strictly increasing timestamps. */
typedef std::vector<StampedPose> Trajectory;

/** @brief Reads an rpg_trajectory_evaluation file: one pose per line, "t tx ty tz qx qy qz qw", '#'
comments and blank lines ignored. Throws StsBadArg for a missing file and StsParseError naming file, line
and entry for a wrong column count, a non-number, a zero quaternion or timestamps that do not strictly
increase; an empty file is an error. Quaternions are normalised. */
CV_EXPORTS Trajectory readTrajectory(const std::string& path);

/** @brief Writes the same format, each number as the shortest text that reads back to the same double (so
readTrajectory() gives back exactly these poses); an optional header is written as '#' comment lines. */
CV_EXPORTS void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                                const std::string& header = std::string());

/** @brief Sum of the distances between consecutive positions (metres). */
CV_EXPORTS double pathLength(const Trajectory& trajectory);

/** @brief Pairs every estimated pose with the ground-truth pose nearest in time, if within maxDt seconds.
@param gt ground truth, sorted by time.
@param est estimate, sorted by time.
@param maxDt largest accepted time difference (seconds, > 0).
@param gtMatched output ground-truth poses, one per match.
@param estMatched output estimated poses, one per match (same order). */
CV_EXPORTS void associate(const Trajectory& gt, const Trajectory& est, double maxDt, Trajectory& gtMatched,
                          Trajectory& estMatched);

//! @}

}  // namespace omnieval
}  // namespace cv

#endif
