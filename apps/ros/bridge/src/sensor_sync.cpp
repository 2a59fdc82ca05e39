// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/sensor_sync.hpp"

#include <algorithm>
#include <cmath>

namespace rv {
namespace ros_bridge {

SensorSync::SensorSync(const std::vector<SensorEvent::Stream>& expected, int maxPendingImages, int maxPendingSamples)
    : maxPendingImages_(maxPendingImages), maxPendingSamples_(maxPendingSamples) {
    CV_CheckGE(maxPendingImages, 1, "SensorSync: maxPendingImages");
    CV_CheckGE(maxPendingSamples, 1, "SensorSync: maxPendingSamples");
    std::fill(lastSeen_, lastSeen_ + 3, std::nan(""));
    for (SensorEvent::Stream s : expected) lastSeen_[s] = -HUGE_VAL;
}

bool SensorSync::push(const SensorEvent& e) {
    const double last = lastSeen_[e.stream];
    if (!std::isfinite(e.t) || e.t <= last) {  // false for NaN last
        ++refused_;
        return false;
    }
    lastSeen_[e.stream] = e.t;
    insertSorted(e);
    if (e.stream == SensorEvent::IMAGE) ++pendingImages_;
    return true;
}

void SensorSync::insertSorted(const SensorEvent& e) {
    // The enum order IMU < WHEELS < IMAGE is the release order at equal times.
    auto after = std::upper_bound(queue_.begin(), queue_.end(), e, [](const SensorEvent& a, const SensorEvent& b) {
        return a.t != b.t ? a.t < b.t : a.stream < b.stream;
    });
    queue_.insert(after, e);
}

bool SensorSync::releasable(const SensorEvent& e) const {
    for (int s = 0; s < 3; ++s)
        if (!std::isnan(lastSeen_[s]) && lastSeen_[s] < e.t) return false;  // that stream may still send earlier data
    return true;
}

std::vector<SensorEvent> SensorSync::pop() {
    std::vector<SensorEvent> out;
    while (!queue_.empty()) {
        const int samples = (int)queue_.size() - pendingImages_;
        const bool overfull = pendingImages_ > maxPendingImages_ || samples > maxPendingSamples_;
        if (!overfull && !releasable(queue_.front())) break;
        if (queue_.front().stream == SensorEvent::IMAGE) --pendingImages_;
        out.push_back(std::move(queue_.front()));
        queue_.pop_front();
    }
    return out;
}

std::vector<SensorEvent> SensorSync::flush() {
    std::vector<SensorEvent> out(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
    queue_.clear();
    pendingImages_ = 0;
    return out;
}

}  // namespace ros_bridge
}  // namespace rv
