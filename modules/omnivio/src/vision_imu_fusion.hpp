// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The vision-IMU fusion policy of OmniVisualOdometry (issue #16): the EKF, its vision frame moved onto the VO's
// keyframes (relative updates), the drift allowance, and the restarts when VO and IMU disagree.
#ifndef OPENCV_OMNIVIO_VISION_IMU_FUSION_HPP
#define OPENCV_OMNIVIO_VISION_IMU_FUSION_HPP

#include "opencv2/omnivio/visual_odometry.hpp"
#include "fusion_restart_policy.hpp"
#include "imu_checkpoint.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** What fusing one VO pose did. */
enum class FusionOutcome {
    FUSED,     //!< the EKF took the pose
    SKIPPED,   //!< not a keyframe with OmniVoOptions::fuseKeyframesOnly: the pose was not fused
    PENDING,   //!< the segment waits for its visual-inertial alignment (OmniVoOptions::visualInertialInit)
    GATED,     //!< the gate rejected it (fewer than maxGatedUpdates times in a row)
    RESTART,   //!< the scale ran away or the gate rejected too many in a row: the VO segment must restart
    ABANDONED  //!< ... and that restart was one too many: the fusion ended, vision only from here
};

/** Owns the error-state EKF of OmniVisualOdometry and decides how the VO's poses enter it. Each VO segment
(initialisation to loss) gets a vision frame; with relativeVisionUpdates each frame the window keeps becomes a
stochastic clone (the EKF's new vision frame) once the segment's scale is known well enough, and later poses are
fused relative to it. A restart falls back to an IMU-only checkpoint of the EKF (restartCheckpointSeconds). Fusing
stops for good after maxFusionRestarts restarts within fusionRestartWindow seconds. */
// CV_EXPORTS: the unit tests of the parts link it, and OpenCV's own build hides every symbol not exported.
class CV_EXPORTS VisionImuFusion {
public:
    /** options must outlive the part (the facade's own immutable copy). */
    explicit VisionImuFusion(const OmniVoOptions& options);

    /** The IMU is fused: options.useImu until the fusion is abandoned. */
    bool isFusing() const { return fusing_; }
    /** Fusing, but the EKF still waits for its static initialisation: no vision yet. */
    bool isWaitingForImu() const { return fusing_ && !ekf_.isInitialized(); }
    /** Fusing with an initialised EKF (it has a pose, even without vision). */
    bool isPropagating() const { return fusing_ && ekf_.isInitialized(); }
    /** The output pose is the EKF's (fusing and the current VO segment has a vision frame). */
    bool outputsEkfPose() const { return fusing_ && ekf_.hasVisionFrame(); }

    const ImuEkf& ekf() const { return ekf_; }
    /** For the static initialisation and for other sensors' updates (OmniVisualOdometry::updateEkf). */
    ImuEkf& ekf() { return ekf_; }

    /** Propagates an IMU sample; a gap it shows is reported with the next frame. */
    void propagate(const ImuSample& sample);
    /** Propagates to the frame time t and reports an IMU gap since the last frame. */
    void propagateTo(double t, VoFrameResult& result);

    /** The camera pose the EKF has now, at a VO reference frame: the metric baseline for the segment's scale. */
    void noteReferenceFrame();
    /** A VO segment starts at the current frame (baseline: the VO's reference-to-current distance): a new vision
        frame with the scale from the EKF's metric displacement since the reference frame. */
    void startSegment(double baseline);

    /** The camera rotation the gyro measured since the last frame, for the VO's prediction (the EKF's absolute
        attitude is not needed, so an EKF error cannot leak into the VO's initial guess); false if none. */
    bool rotationSinceLastFrame(Matx33d& R_prevCur) const;

    /** Fuses the VO pose (R, c) of the segment with its window covariance. keyframe: the window keeps this frame. */
    FusionOutcome fuseVisionPose(double t, const Matx33d& R, const Vec3d& c, const Matx66d& windowCovariance,
                                 bool keyframe, VoFrameResult& result);

    /** An absolute camera pose in the world (the relocalisation against the map before a blackout): an EKF update
        with covariance (rotation in the camera frame, right perturbation, then the centre; the map's frame is the
        EKF's estimate when the map was taken, so the update removes the drift accrued since). The reference
        camera of the coming segment moves with the correction (its metric baseline stays the IMU's), and the
        restart checkpoint restarts from the corrected state. False if the EKF's gate rejected it. */
    bool updateCameraPose(const Matx33d& R_WC, const Vec3d& c_W, const Matx66d& covariance);

    /** A segment pose in the output (world) frame through the EKF's vision frame and scale. */
    StampedPose outputPose(double t, const Matx33d& R, const Vec3d& c) const;
    /** A segment point in the output frame. */
    Vec3d outputPoint(const Vec3d& X) const;
    /** The EKF's camera pose covariance (rotation in the camera frame, position in the world). */
    Matx66d cameraCovariance() const;
    /** The EKF's visual scale (1 without a vision frame). */
    double scale() const { return ekf_.hasVisionFrame() ? ekf_.state().scale : 1.0; }
    /** Remembers the EKF's attitude at the end of a frame (for rotationSinceLastFrame). */
    void endFrame();

private:
    Vec3d toVisionFrame(const Vec3d& X) const { return visionKeyR_.t() * (X - visionKeyC_); }
    double cameraTime() const;
    Matx66d visionCovariance(const Matx66d& windowCovariance) const;
    void addDriftAllowance(const Vec3d& c, Matx66d& covariance);
    void moveVisionKeyframe(const Matx33d& R, const Vec3d& c, bool keyframe);
    FusionOutcome restart(double t, VoFrameResult& result);
    void fallBackToCheckpoint(VoFrameResult& result);
    bool waitForAlignment(const Matx33d& R, const Vec3d& c, VoFrameResult& result);
    void restartFromAlignment(const ViAlignment& a, const Matx33d& R, const Vec3d& c);
    bool useCheckpoint() const { return options_.restartCheckpointSeconds > 0; }

    const OmniVoOptions& options_;
    bool fusing_;
    ImuEkf ekf_;
    bool pendingImuGap_ = false;   // an IMU gap seen by propagate(), reported with the next frame
    double frameTime_ = 0;         // the stamp of the frame being fused (propagateTo())
    StampedPose referenceCamera_;  // the EKF's camera pose at the VO's reference frame
    // The EKF's vision frame in the VO segment's coordinates: the segment start, or with relativeVisionUpdates the
    // last keyframe the EKF cloned.
    Matx33d visionKeyR_ = Matx33d::eye();
    Vec3d visionKeyC_;
    bool relativeStarted_ = false;  // the segment's VO poses go to the EKF relative to keyframes
    double segmentScale_ = 1;       // EKF scale at the segment start
    // The drift allowance counts the VO's path and frames since the vision frame.
    double pathSinceVisionFrame_ = 0;
    int framesSinceVisionFrame_ = 0;
    Vec3d lastSegmentPosition_;
    int gatedInARow_ = 0;
    bool haveLastRotation_ = false;
    Matx33d lastCameraRotation_;
    FusionRestartPolicy restartPolicy_;
    ImuCheckpoint checkpoint_;  // what a restart falls back to (OmniVoOptions::restartCheckpointSeconds)
    // OmniVoOptions::visualInertialInit: the segment's keyframes and IMU while it waits for its alignment.
    VisualInertialInitializer aligner_;
    bool aligning_ = false;
    ImuSample lastSample_;  // the last IMU sample propagated (the aligned EKF starts from it)
    double alignStart_ = 0;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
