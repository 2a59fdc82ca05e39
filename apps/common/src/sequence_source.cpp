// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "robovision/apps/sequence_source.hpp"

#include <cstdio>

namespace rv {
namespace apps {

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

}  // namespace

SequenceSource::SequenceSource(const std::string& folder, bool requireImu, double maxImuGap)
    : seq_(cv::omnidata::OmniSequence::open(folder)) {
    if (!seq_.camera)
        CV_Error(cv::Error::StsBadArg, "sequence '" + folder + "' has no calibration (info/intrinsics.txt)");
    if (seq_.frames.empty() || seq_.frames.front().image.empty())
        CV_Error(cv::Error::StsBadArg, "sequence '" + folder + "' lists no images (info/images.txt)");
    if (requireImu && seq_.imuCsv.empty())
        CV_Error(cv::Error::StsBadArg, "sequence '" + folder + "' has no imu0/data.csv");
    if (!seq_.layoutNote.empty()) warnings_.push_back(seq_.layoutNote);
    if (!seq_.imuCsv.empty()) {
        imu_ = cv::omnidata::readImuCsv(seq_.imuCsv);
        checkImu(maxImuGap);
    }
}

void SequenceSource::checkImu(double maxImuGap) {
    if (imu_.empty()) {
        warnings_.push_back("imu0/data.csv holds no samples");
        return;
    }
    const double first = seq_.frames.front().t, last = seq_.frames.back().t;
    if (imu_.front().t > first)
        warnings_.push_back(
            format("the IMU starts at t = %.3f s, after the first frame (t = %.3f s)", imu_.front().t, first));
    imuEnd_ = imu_.back().t + maxImuGap;  // a frame this close after the last sample is a gap, not the end
    for (const cv::omnidata::SequenceFrame& f : seq_.frames) framesAfterImu_ += f.t > imuEnd_;
    if (framesAfterImu_ > 0)
        warnings_.push_back(
            format("the IMU ends early: last sample at t = %.3f s, last frame at t = %.3f s (%.0f frames "
                   "after the IMU)",
                   imu_.back().t, last, (double)framesAfterImu_));
    size_t gaps = 0;
    double longest = 0;
    for (size_t i = 1; i < imu_.size(); ++i) {
        const double dt = imu_[i].t - imu_[i - 1].t;
        if (dt > maxImuGap) {
            ++gaps;
            longest = std::max(longest, dt);
        }
    }
    if (gaps > 0)
        warnings_.push_back(
            format("the IMU has %.0f gaps longer than %.3f s (longest %.3f s)", (double)gaps, maxImuGap, longest));
}

bool SequenceSource::next(SourceEvent& e) {
    const bool imuLeft = nextImu_ < imu_.size(), frameLeft = nextFrame_ < seq_.frames.size();
    if (!imuLeft && !frameLeft) return false;
    if (imuLeft && (!frameLeft || imu_[nextImu_].t <= seq_.frames[nextFrame_].t)) {
        e.kind = SourceEvent::IMU;
        e.imu = imu_[nextImu_++];
        e.t = e.imu.t;
        return true;
    }
    e.kind = SourceEvent::FRAME;
    e.frameIndex = nextFrame_++;
    e.t = seq_.frames[e.frameIndex].t;
    return true;
}

void SequenceSource::rewind() { nextImu_ = nextFrame_ = 0; }

}  // namespace apps
}  // namespace rv
