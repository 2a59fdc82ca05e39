// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_TIME_OFFSET_HPP
#define OPENCV_OMNIVIO_TIME_OFFSET_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnieval/trajectory.hpp"

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Result of estimateImuTimeOffset(). */
struct CV_EXPORTS ImuTimeOffset {
    double offset = 0;           //!< seconds the IMU clock runs ahead: IMU time = camera time + offset
    double residualRms = 0;      //!< RMS of the rate difference at the offset, after the gyro bias (rad/s)
    double rotationRateRms = 0;  //!< RMS of the camera's rotation rate (rad/s): the excitation
    int intervals = 0;           //!< camera frame intervals compared at the offset
};

/** @brief Estimates the time offset between a camera and an IMU from the rotation alone (as the start of Kalibr's
and OpenVINS' calibrations): the camera's mean rotation rate over each frame interval, from consecutive poses and
turned into the body frame by R_BC, is compared with the mean gyro rate over the same interval shifted by a
candidate offset; the offset with the least squared difference (the gyro bias, a constant, removed) on a grid of
0.5 ms over [-maxOffset, maxOffset] is refined by a parabola through its neighbours. Any camera poses will do
whose rotation is right up to a constant frame (a visual odometry run, the ground truth).

@param cameraPoses camera-to-world poses with increasing times (>= 10); intervals longer than 0.25 s (dropped
frames, a lost VO) are not used.
@param imu IMU samples with increasing times, covering the poses' time span shifted by the offset.
@param R_BC camera-to-body (IMU) rotation.
@param maxOffset largest offset searched (s, > 0).
@return the estimate. Throws StsBadArg naming the parameter for too few or non-increasing poses or samples, a
non-finite value, a maxOffset that is not positive, R_BC that is not a rotation, fewer than 10 intervals
overlapping the IMU at every candidate offset, or a camera that barely rotates (RMS rate below 0.05 rad/s: the
offset is not observable). */
CV_EXPORTS ImuTimeOffset estimateImuTimeOffset(const omnieval::Trajectory& cameraPoses,
                                               const std::vector<omnidata::ImuSample>& imu, const Matx33d& R_BC,
                                               double maxOffset = 0.1);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
