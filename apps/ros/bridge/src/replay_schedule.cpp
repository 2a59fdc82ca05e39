// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/replay_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace rv {
namespace ros_bridge {

std::vector<ReplayEvent> buildReplaySchedule(const cv::omnidata::OmniSequence& sequence,
                                             const std::vector<cv::omnidata::ImuSample>& imu,
                                             const std::vector<WheelSpeeds>& wheels) {
    std::vector<ReplayEvent> events;
    events.reserve(sequence.frames.size() + imu.size() + wheels.size());
    for (size_t i = 0; i < sequence.frames.size(); ++i)
        if (!sequence.frames[i].image.empty()) events.push_back({sequence.frames[i].t, ReplayEvent::IMAGE, i});
    for (size_t i = 0; i < imu.size(); ++i) events.push_back({imu[i].t, ReplayEvent::IMU, i});
    for (size_t i = 0; i < wheels.size(); ++i) events.push_back({wheels[i].t, ReplayEvent::WHEELS, i});
    if (events.empty())
        CV_Error(cv::Error::StsBadArg,
                 "sequence '" + sequence.folder + "' has no images, IMU or wheel samples to replay");
    // Stream order IMU < WHEELS < IMAGE at equal times is why the enum is not in that order: rank it here.
    auto rank = [](ReplayEvent::Stream s) { return s == ReplayEvent::IMU ? 0 : s == ReplayEvent::WHEELS ? 1 : 2; };
    std::stable_sort(events.begin(), events.end(), [&](const ReplayEvent& a, const ReplayEvent& b) {
        return a.t != b.t ? a.t < b.t : rank(a.stream) < rank(b.stream);
    });
    return events;
}

double replayDelay(double t, double t0, double rate) {
    if (!(std::isfinite(rate) && rate > 0))
        CV_Error(cv::Error::StsBadArg, cv::format("replay rate %g must be > 0", rate));
    return (t - t0) / rate;
}

}  // namespace ros_bridge
}  // namespace rv
