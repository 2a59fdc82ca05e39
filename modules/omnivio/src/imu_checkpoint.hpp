// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The IMU-only checkpoint of the VO's vision-IMU fusion (issue #15/#17: what a fusion restart falls back to).
#ifndef OPENCV_OMNIVIO_IMU_CHECKPOINT_HPP
#define OPENCV_OMNIVIO_IMU_CHECKPOINT_HPP

#include "opencv2/omnivio/imu_ekf.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Two copies of the fusion's EKF taken while its VO updates were accepted, at least `period` seconds apart,
then propagated with every IMU sample but never updated by the VO. A VO segment that breaks (its scale drifts)
drags the EKF's velocity and scale along the scale-velocity ambiguity for a few frames before the runaway check
or the gate notices; the next segment would start from that state, its initial scale (the EKF's metric
displacement) would be as wrong, and the restarts cascade until the fusion is abandoned although the IMU is
fine. older() predates the last `period` seconds of updates: the state to restart from. With an IMU the filter
is wrong about (a bias it cannot see) the checkpoint is as wrong, and the restarts still end the fusion. */
class ImuCheckpoint {
public:
    /** period: seconds between the two copies (> 0). */
    explicit ImuCheckpoint(double period) : period_(period) {}

    /** Both copies become ekf (a new start: the first VO segment, or the state just restored). */
    void reset(const ImuEkf& ekf) {
        older_ = ekf;
        newer_ = ekf;
        newerTime_ = ekf.state().t;
        valid_ = true;
    }
    /** After an accepted VO update: the newer copy is renewed once it is `period` old, the older takes its place. */
    void noteHealthy(const ImuEkf& ekf) {
        if (!valid_) return reset(ekf);
        if (ekf.state().t - newerTime_ < period_) return;
        std::swap(older_, newer_);
        newer_ = ekf;
        newerTime_ = ekf.state().t;
    }
    void propagate(const ImuSample& sample) {
        if (!valid_) return;
        older_.propagate(sample);
        newer_.propagate(sample);
    }
    void propagateTo(double t) {
        if (!valid_) return;
        if (t > older_.state().t) older_.propagateTo(t);
        if (t > newer_.state().t) newer_.propagateTo(t);
    }
    bool valid() const { return valid_; }
    /** The copy taken `period` to 2 `period` seconds of updates ago (IMU-only since). */
    const ImuEkf& older() const { return older_; }

private:
    double period_;
    bool valid_ = false;
    double newerTime_ = 0;
    ImuEkf older_, newer_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
