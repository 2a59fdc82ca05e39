// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The restart part of the VO's vision-IMU fusion policy (issue #16: a named part of OmniVisualOdometry).
#ifndef OPENCV_OMNIVIO_FUSION_RESTART_POLICY_HPP
#define OPENCV_OMNIVIO_FUSION_RESTART_POLICY_HPP

namespace cv {
namespace omnivio {
namespace detail {

/** Counts fusion restarts (scale runaway, too many gated VO updates) in bursts: a restart more than `window`
seconds after the burst's first starts a new burst. The fusion is abandoned when a burst reaches `maxRestarts`
restarts (0: never), see OmniVoOptions::maxFusionRestarts and fusionRestartWindow. */
class FusionRestartPolicy {
public:
    FusionRestartPolicy(int maxRestarts, double window) : maxRestarts_(maxRestarts), window_(window) {}
    /** Notes a restart at time t; true if the fusion is to be abandoned now. */
    bool noteRestart(double t) {
        if (restarts_ == 0 || t - burstStart_ > window_) {
            restarts_ = 0;
            burstStart_ = t;
        }
        ++restarts_;
        return maxRestarts_ != 0 && restarts_ >= maxRestarts_;
    }
    int restarts() const { return restarts_; }                       //!< in the current burst
    double burstSeconds(double t) const { return t - burstStart_; }  //!< since the burst's first restart

private:
    int maxRestarts_;
    double window_;
    int restarts_ = 0;
    double burstStart_ = 0;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
