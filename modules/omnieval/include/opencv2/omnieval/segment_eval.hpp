// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_SEGMENT_EVAL_HPP
#define OPENCV_OMNIEVAL_SEGMENT_EVAL_HPP

#include "opencv2/omnieval/trajectory_eval.hpp"

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @brief The segment of each pose of an estimate: a visual odometry that loses its tracks without an IMU starts
a new segment with its own frame and scale (cv::omnivio::VoFrameResult::segment), so a whole-trajectory
alignment mixes them; each segment is evaluated on its own. */
struct CV_EXPORTS SegmentLabel {
    double t = 0;     //!< the pose's timestamp
    int segment = 0;  //!< its segment id (>= 0; -1: before the first segment, e.g. IMU-only poses)
};

/** @brief Reads "t segment" lines ('#' comments; omnivo_run's segments.txt); timestamps must increase and ids be
integers >= -1. Throws StsParseError naming file, line and entry. */
CV_EXPORTS std::vector<SegmentLabel> readSegmentLabels(const std::string& path);
/** @brief Writes the same layout. */
CV_EXPORTS void writeSegmentLabels(const std::string& path, const std::vector<SegmentLabel>& labels);

/** @brief The errors of one segment. */
struct CV_EXPORTS SegmentErrors {
    int segment = 0;          //!< segment id
    double start = 0;         //!< time of its first pose
    double end = 0;           //!< ... and of its last
    int poses = 0;            //!< estimated poses in it
    bool evaluated = false;   //!< false when fewer than 3 of its poses match the ground truth in time
    TrajectoryErrors errors;  //!< the segment aligned on its own (valid if evaluated)
};

/** @brief Evaluates each segment of est on its own (evaluateTrajectory with its own alignment). labels give the
segment of each pose of est (the same timestamps within 1e-6 s, in the same order; StsBadArg naming the first
mismatch otherwise). Segments are returned in the order of their first pose. */
CV_EXPORTS std::vector<SegmentErrors> evaluateSegments(const Trajectory& gt, const Trajectory& est,
                                                       const std::vector<SegmentLabel>& labels,
                                                       Alignment alignment = Alignment::SIM3, double maxDt = 0.02);

//! @}

}  // namespace omnieval
}  // namespace cv

#endif
