// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The vision-only output of OmniVisualOdometry (issue #16): one similarity per VO segment into the output frame,
// chosen so that a new segment continues the last one's motion.
#ifndef OPENCV_OMNIVIO_OUTPUT_TRAJECTORY_HPP
#define OPENCV_OMNIVIO_OUTPUT_TRAJECTORY_HPP

#include "opencv2/omnivio/visual_odometry.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Without the IMU, each VO segment (initialisation to loss) has its own coordinates and unit; this part maps
them into one output trajectory: the first segment is the output frame, and a later one starts where the last
output poses' motion predicts. It also keeps those last poses (the baseline continues from them). */
// CV_EXPORTS: the unit tests of the parts link it, and OpenCV's own build hides every symbol not exported.
class CV_EXPORTS OutputTrajectory {
public:
    /** A vision-only segment starts (segment frame = the current camera, the reference frame ref at distance
        baseline, initialised at time t). */
    void startSegment(double t, const WindowFrame& ref, double baseline);
    /** A segment starts in the EKF's frame (the IMU is fused): a later vision-only segment continues. */
    void startFusedSegment() { firstSegment_ = false; }

    /** A segment pose in the output frame. */
    StampedPose pose(double t, const Matx33d& R, const Vec3d& c) const {
        return StampedPose::fromRotation(t, segment_.s * (segment_.R * c) + segment_.t, segment_.R * R);
    }
    /** A segment point in the output frame. */
    Vec3d point(const Vec3d& X) const { return segment_.s * (segment_.R * X) + segment_.t; }
    /** A segment pose covariance (rotation in the camera frame, position in the segment) in the output frame. */
    Matx66d covariance(const Matx66d& segmentCovariance) const;
    /** Output units per segment unit, inverted (the VO scale of VoFrameResult::scale). */
    double scale() const { return 1.0 / segment_.s; }

    /** Remembers a posed frame's output pose. */
    void record(const StampedPose& pose) {
        previous_ = last_;
        last_ = pose;
        ++posedFrames_;
    }
    /** Forgets the motion of the last poses (after the fusion was abandoned the fused velocity is what went wrong;
        the next segment starts with the VO's own unit). */
    void forgetMotion() { posedFrames_ = 0; }
    /** Where a restarted baseline continues: the last pose and the length of the last step (false: no motion). */
    bool lastStep(Matx33d& R, Vec3d& c, double& stepLength) const;

private:
    struct Similarity {
        Matx33d R = Matx33d::eye();
        Vec3d t;
        double s = 1;
    };
    Similarity segment_;  // segment -> output
    bool firstSegment_ = true;
    StampedPose last_, previous_;  // the last two output poses
    int posedFrames_ = 0;          // since the start or forgetMotion()
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
