// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// How the parts of OmniVisualOdometry report a frame: its events and the time of its stages (VoFrameResult).
#ifndef OPENCV_OMNIVIO_FRAME_REPORT_HPP
#define OPENCV_OMNIVIO_FRAME_REPORT_HPP

#include "opencv2/omnivio/visual_odometry.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** The frame's only event (replaces what an earlier stage of the frame reported). */
inline void setEvent(VoFrameResult& result, VoEventType type, const std::string& message) {
    result.events.assign(1, VoEvent{type, message});
}

/** One more event of the frame. */
inline void addEvent(VoFrameResult& result, VoEventType type, const std::string& message) {
    result.events.push_back(VoEvent{type, message});
}

/** Milliseconds since a getTickCount() tick (the per-stage timing of VoFrameResult). */
inline double msSince(int64 tick) { return (double)(getTickCount() - tick) * 1000.0 / getTickFrequency(); }

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
