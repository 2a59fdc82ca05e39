// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Joins a depth image, a colour image and the camera info of one RGB-D frame, which arrive on three topics.
#ifndef RV_ROS_RGBD_SYNC_HPP
#define RV_ROS_RGBD_SYNC_HPP

#include <opencv2/secperc/camera.hpp>

#include <cstdint>
#include <map>

namespace rv {
namespace ros_bridge {

/** @brief The three parts of one frame, all with the stamp stampNs. */
struct RgbdParts {
    uint64_t stampNs = 0;               //!< the common stamp (ns)
    cv::Mat depth;                      //!< CV_16UC1 mm or CV_32FC1 m
    cv::Mat colour;                     //!< BGR CV_8UC3
    cv::secperc::PinholeCamera camera;  //!< intrinsics of both (registered depth)
    bool hasDepth = false, hasColour = false, hasCamera = false;
};

/** @brief Like SensorSync for the RGB-D topics: a frame is released when its three parts with exactly the same
stamp have arrived (a registered RGB-D driver stamps them alike); ROS may deliver the topics in any order. When a
stamp completes, the incomplete older ones are given up (a part was lost); at most maxPending stamps wait (the
oldest is given up first); a part at or before the last released stamp, or repeated, is refused. Given-up and
refused parts are counted in dropped(). */
class RgbdSync {
public:
    /** Throws StsBadArg for maxPending < 1. */
    explicit RgbdSync(int maxPending = 4);

    /** Returns false (counted) if the part is refused. */
    bool addDepth(uint64_t stampNs, const cv::Mat& depth);
    bool addColour(uint64_t stampNs, const cv::Mat& colourBgr);
    bool addCamera(uint64_t stampNs, const cv::secperc::PinholeCamera& camera);

    /** True if a complete frame waits; take() returns it (the newest complete one). */
    bool ready() const { return ready_; }
    RgbdParts take();

    size_t dropped() const { return dropped_; }
    size_t pending() const { return pending_.size(); }

private:
    RgbdParts* slot(uint64_t stampNs, bool RgbdParts::*has);
    void settle(uint64_t stampNs);
    std::map<uint64_t, RgbdParts> pending_;
    RgbdParts complete_;
    bool ready_ = false;
    bool released_ = false;
    uint64_t lastReleased_ = 0;
    int maxPending_;
    size_t dropped_ = 0;
};

}  // namespace ros_bridge
}  // namespace rv

#endif
