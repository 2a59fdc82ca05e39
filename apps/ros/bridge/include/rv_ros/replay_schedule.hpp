// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The time-ordered list of messages sequence_player publishes (ROS-free, so it is tested without a master).
#ifndef RV_ROS_REPLAY_SCHEDULE_HPP
#define RV_ROS_REPLAY_SCHEDULE_HPP

#include "rv_ros/wheel_conversion.hpp"
#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnidata/sequence.hpp"

#include <vector>

namespace rv {
namespace ros_bridge {

/** @brief One message to publish: which stream and the index of the item in it. */
struct ReplayEvent {
    enum Stream { IMAGE, IMU, WHEELS };
    double t = 0;  //!< sequence time (s)
    Stream stream = IMAGE;
    size_t index = 0;  //!< frame index (OmniSequence::frames), IMU sample or wheel sample index
};

/** @brief Merges the frames that have an image, the IMU samples and the wheel samples into one list sorted by
time; at equal times IMU comes before wheels before images (a node then has the inertial data up to the frame
when the frame arrives). Throws StsBadArg when there is nothing to replay (no frame with an image and no IMU). */
std::vector<ReplayEvent> buildReplaySchedule(const cv::omnidata::OmniSequence& sequence,
                                             const std::vector<cv::omnidata::ImuSample>& imu,
                                             const std::vector<WheelSpeeds>& wheels);

/** @brief Wall-clock offset (s) from the start of the replay at which an event at sequence time t is due:
(t - t0) / rate. Throws StsBadArg for a rate that is not finite and > 0. */
double replayDelay(double t, double t0, double rate);

}  // namespace ros_bridge
}  // namespace rv

#endif
