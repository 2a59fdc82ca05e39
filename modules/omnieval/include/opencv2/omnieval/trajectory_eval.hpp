// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_TRAJECTORY_EVAL_HPP
#define OPENCV_OMNIEVAL_TRAJECTORY_EVAL_HPP

#include "opencv2/omnieval/trajectory.hpp"

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @brief How an estimate is aligned to ground truth before errors are computed (as rpg_trajectory_evaluation). */
enum class Alignment {
    SIM3,    //!< similarity (scale, rotation, translation), Umeyama 1991 - for monocular vision
    SE3,     //!< rigid (rotation, translation)
    POSYAW,  //!< translation and rotation about the gravity (z) axis - for visual-inertial estimates
    NONE     //!< no alignment
};

/** @brief Parses "sim3", "se3", "posyaw" or "none"; throws StsBadArg naming the value otherwise. */
CV_EXPORTS Alignment parseAlignment(const std::string& name);
/** @brief The name parseAlignment() reads. */
CV_EXPORTS std::string alignmentName(Alignment alignment);

/** @brief A similarity x -> scale R x + t. (Wrapped for Python: the fields are initialised in the constructor,
since OpenCV's binding generator cannot read default member initialisers of CV_PROP_RW fields.) */
struct CV_EXPORTS_W_SIMPLE Similarity {
    /** @brief The identity. */
    CV_WRAP Similarity() : scale(1), R(Matx33d::eye()) {}
    CV_PROP_RW double scale;  //!< scale factor
    CV_PROP_RW Matx33d R;     //!< rotation
    CV_PROP_RW Vec3d t;       //!< translation
    /** @brief Applies the transform to a point. */
    Vec3d apply(const Vec3d& x) const { return scale * (R * x) + t; }
};

/** @brief Least-squares alignment gt ~ S(est) of corresponding points (Umeyama's closed form for SIM3 and
SE3; closed-form yaw for POSYAW; identity for NONE). Throws StsBadArg for different sizes or fewer than
3 points (2 for POSYAW, 0 for NONE). */
CV_EXPORTS Similarity alignPositions(const std::vector<Vec3d>& est, const std::vector<Vec3d>& gt, Alignment alignment);

/** @brief Relative error over sub-trajectories of one length (rpg_trajectory_evaluation style). */
struct CV_EXPORTS_W_SIMPLE RelativeError {
    /** @brief All zero. */
    CV_WRAP RelativeError()
        : fraction(0), length_m(0), pairs(0), trans_rmse_m(0), trans_mean_m(0), trans_mean_pct(0), rot_rmse_deg(0) {}
    CV_PROP_RW double fraction;        //!< sub-trajectory length as a fraction of the path length
    CV_PROP_RW double length_m;        //!< sub-trajectory length (metres)
    CV_PROP_RW int pairs;              //!< number of sub-trajectories
    CV_PROP_RW double trans_rmse_m;    //!< RMSE of the relative translation error (metres)
    CV_PROP_RW double trans_mean_m;    //!< mean relative translation error (metres)
    CV_PROP_RW double trans_mean_pct;  //!< mean relative translation error in percent of length_m
    CV_PROP_RW double rot_rmse_deg;    //!< RMSE of the relative rotation error (degrees)
};

/** @brief All errors of one estimate against ground truth. The positions are read from Python with
matchedPositions() (the binding generator has no std::vector<Vec3d>). */
struct CV_EXPORTS_W_SIMPLE TrajectoryErrors {
    /** @brief No poses, all errors zero. */
    CV_WRAP TrajectoryErrors()
        : matched(0), ate_rmse_m(0), ate_rot_rmse_deg(0), final_displacement_m(0), path_length_m(0), scale_error(0) {}
    Alignment alignment = Alignment::SIM3;      //!< alignment used
    CV_PROP_RW Similarity transform;            //!< estimate-to-ground-truth alignment
    CV_PROP_RW int matched;                     //!< associated poses
    CV_PROP_RW double ate_rmse_m;               //!< absolute translation error, RMSE (metres)
    CV_PROP_RW double ate_rot_rmse_deg;         //!< absolute rotation error, RMSE (degrees)
    CV_PROP_RW double final_displacement_m;     //!< thesis "final displacement" (see evaluateTrajectory)
    CV_PROP_RW double path_length_m;            //!< ground-truth path length over the matched poses
    CV_PROP_RW double scale_error;              //!< 1/s - 1 with s the sim3 scale: +0.02 = estimate 2 % too large
    CV_PROP_RW std::vector<RelativeError> rpe;  //!< relative errors for 10, 20, 30, 40, 50 % of the path
    CV_PROP_RW std::vector<double> times;       //!< matched timestamps
    std::vector<Vec3d> gtPositions;             //!< matched ground-truth positions
    std::vector<Vec3d> estAligned;              //!< matched estimated positions after alignment
};

/** @brief Evaluates an estimate against ground truth.

Associates by timestamp (maxDt), aligns, then computes ATE, relative errors over sub-trajectories of 10-50 %
of the path (estimate scaled by the alignment scale), the scale error from a sim3 alignment, and the final
displacement: the distance between the ground-truth end and the estimated end after aligning the estimate
on the first pose (rotation and translation of the first pose; scale of the chosen alignment, 1 unless
SIM3). Throws StsBadArg if fewer than 3 poses match. */
CV_EXPORTS TrajectoryErrors evaluateTrajectory(const Trajectory& gt, const Trajectory& est,
                                               Alignment alignment = Alignment::SIM3, double maxDt = 0.02);

/** @brief JSON object with the keys ate_rmse_m, final_displacement_m, path_length_m, scale_error, rpe (and
align, matched_poses, ate_rot_rmse_deg, alignment_scale, final_displacement_pct). */
CV_EXPORTS_W std::string toJson(const TrajectoryErrors& errors, int indent = 0);

/** @brief Plot like thesis Fig. 2.17-2.19: x-y trajectories of ground truth and every estimate (left) and the
x, y, z errors of every estimate over time (right). Labels name the estimates (same size as results). */
CV_EXPORTS_W Mat plotTrajectories(const std::vector<TrajectoryErrors>& results, const std::vector<std::string>& labels,
                                  Size size = Size(1200, 600));

/** @brief The position error of each matched pose after alignment, |estAligned - gtPositions|, against the distance
travelled along the ground truth up to that pose: (metres, metres), one point per matched pose. */
CV_EXPORTS std::vector<Point2d> errorOverDistance(const TrajectoryErrors& errors);

/** @brief Plot of errorOverDistance() for every estimate (one curve each, labels as in plotTrajectories; StsBadArg
for no results, a label count that differs, or a size below 400x300). */
CV_EXPORTS_W Mat plotErrorOverDistance(const std::vector<TrajectoryErrors>& results,
                                       const std::vector<std::string>& labels, Size size = Size(900, 450));

//! @}

}  // namespace omnieval
}  // namespace cv

#endif
