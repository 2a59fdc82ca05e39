// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_SEQUENCE_ODOMETRY_HPP
#define OPENCV_OMNIVIO_SEQUENCE_ODOMETRY_HPP

#include "opencv2/omnivio/visual_odometry.hpp"

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Adds the poses a frame estimated to a trajectory: its backfill, then its pose if valid, each only if
later than the trajectory's last pose (the estimate omnivo_run writes). */
CV_EXPORTS void appendFramePoses(const VoFrameResult& result, omnieval::Trajectory& trajectory);

/** @brief Runs OmniVisualOdometry over a sequence folder in the Multi-FoV layout (omnidata::OmniSequence):
its calibration and mask, every listed image (the first @p maxFrames if > 0) at its timestamp and, with
params.useImu, the samples of imu0/data.csv up to each frame (the rig: params.cameraToImu*).
@param sequence the sequence folder.
@param trajectory output (N, 8) CV_64F estimate "t x y z qx qy qz qw", camera to world (appendFramePoses; empty
if the odometry never initialised).
@param states output: one VoFrameState per frame fed.
@param params the odometry's parameters.
@param maxFrames frames to run (<= 0: all).
Throws StsBadArg naming the folder for a sequence without calibration, without images, or without
imu0/data.csv when params.useImu, and the errors of OmniSequence::open and OmniVisualOdometry. */
CV_EXPORTS_W void runVisualOdometry(const String& sequence, OutputArray trajectory,
                                    CV_OUT std::vector<VoFrameState>& states, const VoParams& params = VoParams(),
                                    int maxFrames = -1);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
