// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Causal EPF on the IMU: the newest `history` samples are filtered, the output lags `delaySamples` behind.
#include "flypi/imu_prefilter.hpp"

#include <cmath>

namespace rv {
namespace apps {

namespace {

cv::Ptr<cv::epf::EdgePreservingFilter> makeFilter(int window, double threshold) {
    cv::epf::EdgePreservingParams p;
    p.windowSize = {window};
    p.threshold = threshold;
    // The default pre-smoothing kernel (5) must fit the short history; a 1-D signal needs no more than 3.
    p.smoothingKernel = 3;
    return cv::epf::createEdgePreservingFilter(p);
}

bool finite(const cv::Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

void ImuPrefilterOptions::validate() const {
    if (window < 3 || window % 2 == 0)
        CV_Error_(cv::Error::StsBadArg, ("ImuPrefilterOptions::window must be odd and >= 3, got %d", window));
    if (history < window || history > 1000)
        CV_Error_(cv::Error::StsBadArg,
                  ("ImuPrefilterOptions::history must be in [window = %d, 1000], got %d", window, history));
    if (delaySamples < 0 || delaySamples >= history)
        CV_Error_(cv::Error::StsBadArg,
                  ("ImuPrefilterOptions::delaySamples must be in [0, history), got %d", delaySamples));
    if (!(gyroThreshold > 0) || !std::isfinite(gyroThreshold))
        CV_Error_(cv::Error::StsBadArg, ("ImuPrefilterOptions::gyroThreshold must be > 0, got %g", gyroThreshold));
    if (!(accThreshold > 0) || !std::isfinite(accThreshold))
        CV_Error_(cv::Error::StsBadArg, ("ImuPrefilterOptions::accThreshold must be > 0, got %g", accThreshold));
}

ImuPrefilter::ImuPrefilter(const ImuPrefilterOptions& options) : options_(options) {
    options_.validate();
    if (options_.enabled) {
        gyroFilter_ = makeFilter(options_.window, options_.gyroThreshold);
        accFilter_ = makeFilter(options_.window, options_.accThreshold);
        gyro_.create(1, options_.history, CV_64FC3);
        acc_.create(1, options_.history, CV_64FC3);
    }
}

double ImuPrefilter::latencySeconds(double rate) const {
    CV_CheckGT(rate, 0.0, "ImuPrefilter::latencySeconds: rate");
    return options_.enabled ? options_.delaySamples / rate : 0.0;
}

bool ImuPrefilter::push(const cv::omnidata::ImuSample& s) {
    if (!std::isfinite(s.t) || !finite(s.gyro) || !finite(s.acc))
        CV_Error_(cv::Error::StsBadArg, ("ImuPrefilter::push: sample at t = %g is not finite", s.t));
    if (!(s.t > lastT_))
        CV_Error_(cv::Error::StsBadArg,
                  ("ImuPrefilter::push: t = %.9f does not increase (previous %.9f)", s.t, lastT_));
    lastT_ = s.t;
    if (!options_.enabled) {
        output_ = s;
        return true;
    }
    history_.push_back(s);
    const int n = options_.history;
    if ((int)history_.size() > n) history_.pop_front();
    const int k = (int)history_.size() - 1 - options_.delaySamples;  // the sample the output stands for
    if (k < 0) return false;
    if ((int)history_.size() < n) {  // warm-up: too few samples for the window, pass through (same lag)
        output_ = history_[k];
        return true;
    }
    for (int i = 0; i < n; ++i) {
        gyro_.at<cv::Vec3d>(0, i) = history_[i].gyro;
        acc_.at<cv::Vec3d>(0, i) = history_[i].acc;
    }
    gyroFilter_->apply(gyro_, gyroOut_);
    accFilter_->apply(acc_, accOut_);
    output_.t = history_[k].t;
    output_.gyro = gyroOut_.at<cv::Vec3d>(0, k);
    output_.acc = accOut_.at<cv::Vec3d>(0, k);
    return true;
}

}  // namespace apps
}  // namespace rv
