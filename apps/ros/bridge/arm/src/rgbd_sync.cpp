// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/rgbd_sync.hpp"

namespace rv {
namespace ros_bridge {

RgbdSync::RgbdSync(int maxPending) : maxPending_(maxPending) { CV_CheckGE(maxPending, 1, "RgbdSync: maxPending"); }

RgbdParts* RgbdSync::slot(uint64_t stampNs, bool RgbdParts::*has) {
    if (released_ && stampNs <= lastReleased_) {
        ++dropped_;
        return nullptr;
    }
    RgbdParts& p = pending_[stampNs];
    p.stampNs = stampNs;
    if (p.*has) {  // the same part twice for one stamp
        ++dropped_;
        return nullptr;
    }
    p.*has = true;
    return &p;
}

void RgbdSync::settle(uint64_t stampNs) {
    const RgbdParts& p = pending_[stampNs];
    if (p.hasDepth && p.hasColour && p.hasCamera) {
        complete_ = p;
        ready_ = true;
        released_ = true;
        lastReleased_ = stampNs;
        // this stamp and every older one leave: the older ones lost a part
        auto end = pending_.upper_bound(stampNs);
        dropped_ += std::distance(pending_.begin(), end) - 1;
        pending_.erase(pending_.begin(), end);
    }
    while ((int)pending_.size() > maxPending_) {
        pending_.erase(pending_.begin());
        ++dropped_;
    }
}

bool RgbdSync::addDepth(uint64_t stampNs, const cv::Mat& depth) {
    RgbdParts* p = slot(stampNs, &RgbdParts::hasDepth);
    if (!p) return false;
    p->depth = depth;
    settle(stampNs);
    return true;
}

bool RgbdSync::addColour(uint64_t stampNs, const cv::Mat& colourBgr) {
    RgbdParts* p = slot(stampNs, &RgbdParts::hasColour);
    if (!p) return false;
    p->colour = colourBgr;
    settle(stampNs);
    return true;
}

bool RgbdSync::addCamera(uint64_t stampNs, const cv::secperc::PinholeCamera& camera) {
    RgbdParts* p = slot(stampNs, &RgbdParts::hasCamera);
    if (!p) return false;
    p->camera = camera;
    settle(stampNs);
    return true;
}

RgbdParts RgbdSync::take() {
    CV_Assert(ready_);
    ready_ = false;
    return std::move(complete_);
}

}  // namespace ros_bridge
}  // namespace rv
