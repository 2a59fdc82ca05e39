// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Puts the messages of the separate topics back into one time order before they reach a pipeline.
#ifndef RV_ROS_SENSOR_SYNC_HPP
#define RV_ROS_SENSOR_SYNC_HPP

#include "rv_ros/wheel_conversion.hpp"
#include "opencv2/omnidata/imu.hpp"

#include <deque>
#include <vector>

namespace rv {
namespace ros_bridge {

/** @brief A measurement of one of the streams, with the data of that stream filled in. */
struct SensorEvent {
    enum Stream { IMU, WHEELS, IMAGE };
    Stream stream = IMU;
    double t = 0;
    uint64_t stampNs = 0;         //!< the message's own stamp, carried through for the outputs (ns)
    cv::omnidata::ImuSample imu;  //!< IMU
    WheelSpeeds wheels;           //!< WHEELS
    cv::Mat image;                //!< IMAGE
};

/** @brief ROS delivers each topic in order but not the topics in order with each other, and the pipelines need
one time order (the IMU up to a frame before the frame). Events are held until every expected stream (and every
other stream seen so far) has reached their time (so nothing earlier can still come), then released oldest first, IMU before wheels before
images at equal times. Bounded: when more than maxPendingImages images or maxPendingSamples samples wait (a
stream stalled or ended), the oldest event is released anyway; flush() releases everything (the node calls it
when the topics fall silent). A sample older than what its stream already released is refused (counted). */
class SensorSync {
public:
    /** expected: the streams the node subscribes to (a stream not seen yet holds the others, within the limits).
    Throws StsBadArg for limits < 1. */
    explicit SensorSync(const std::vector<SensorEvent::Stream>& expected, int maxPendingImages = 3,
                        int maxPendingSamples = 400);

    /** Returns false (and counts it in refused()) for a non-finite time or one not after the stream's last. */
    bool push(const SensorEvent& event);
    /** Events now in time order (moved out). */
    std::vector<SensorEvent> pop();
    /** Everything still held, in time order. */
    std::vector<SensorEvent> flush();

    size_t refused() const { return refused_; }
    size_t pending() const { return queue_.size(); }

private:
    bool releasable(const SensorEvent& e) const;
    void insertSorted(const SensorEvent& e);
    std::deque<SensorEvent> queue_;  // sorted by (t, stream)
    double lastSeen_[3];             // newest time pushed per stream (-inf: expected, none yet; NaN: not expected)
    int pendingImages_ = 0;
    int maxPendingImages_, maxPendingSamples_;
    size_t refused_ = 0;
};

}  // namespace ros_bridge
}  // namespace rv

#endif
