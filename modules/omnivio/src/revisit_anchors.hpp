// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Map reuse on revisits (issue #13): anchor keyframe maps from early in a fused flight, the test that the
// predicted camera is near one, the relocalisation against it and the covariance and NIS of the update.
#ifndef OPENCV_OMNIVIO_REVISIT_ANCHORS_HPP
#define OPENCV_OMNIVIO_REVISIT_ANCHORS_HPP

#include "opencv2/omnivio/revisit_options.hpp"
#include "relocalizer.hpp"
#include <memory>

namespace cv {
namespace omnivio {
namespace detail {

/** An absolute camera pose measured against an anchor, with the covariance of the update (bearing noise scaled
    by RevisitOptions::covarianceScale plus the anchor's own covariance carried to this camera). */
struct RevisitMeasurement {
    Matx33d R_WC = Matx33d::eye();
    Vec3d c_W;
    Matx66d covariance;
    int anchor = -1, inliers = 0, matched = 0;
};

/** The covariance (rotation in the camera frame, then the centre in the world) that an error of the anchor's
    pose gives the pose of a camera relocalised against the anchor's map: the map moves rigidly with the anchor,
    so its rotation error turns the current camera by the same world rotation and moves its centre by that
    rotation times the lever from the anchor's centre. */
CV_EXPORTS Matx66d anchorCovarianceAt(const omnieval::StampedPose& anchor, const Matx66d& anchorCovariance,
                                      const omnieval::StampedPose& current);

/** Normalised innovation squared of an absolute camera pose (R_WC, c_W) with covariance measured against the
    prediction with covariance predictedCovariance (both: rotation in the camera frame, right perturbation, then
    the centre), the residual of VisionImuFusion::updateCameraPose. Throws StsBadArg if S is not invertible. */
CV_EXPORTS double poseNis(const omnieval::StampedPose& predicted, const Matx66d& predictedCovariance,
                          const Matx33d& R_WC, const Vec3d& c_W, const Matx66d& covariance);

/** The anchors of RevisitOptions: which frame becomes one, which one the predicted camera is near, and the
    relocalisation against it (one Relocalizer per anchor: its map descriptors are computed once). */
class CV_EXPORTS RevisitAnchors {
public:
    /** camera must outlive the part (options are copied); thresholdRad, sigmaRad, iterations: the Relocalizer's. */
    RevisitAnchors(const omnicam::CameraModel& camera, const RevisitOptions& options, double thresholdRad,
                   double sigmaRad, int iterations);

    /** True if a frame at this camera pose (its t the frame time) with this covariance should become an anchor:
        fewer than maxAnchors, the sigmas below the limits, within anchorWindowSeconds of the first anchor, no
        anchor within anchorSpacing. */
    bool wantsAnchor(const omnieval::StampedPose& camera, const Matx66d& covariance) const;
    /** Stores an anchor (image, pixels[i] of world point points[i]); false (nothing stored) if fewer than
        anchorMinPoints of them have an ORB corner. Throws like Relocalizer::remember. */
    bool addAnchor(const Mat& image, const omnieval::StampedPose& camera, const Matx66d& covariance,
                   const std::vector<Point2f>& pixels, const std::vector<Vec3d>& points);
    /** The nearest anchor at least minAnchorAgeSeconds older than predicted.t within nearDistance and
        nearAngleDeg of the predicted camera, or -1. */
    int nearAnchor(const omnieval::StampedPose& predicted) const;
    /** True (and the attempt counted) if attemptInterval frames passed since the last attempt. */
    bool attemptDue(int64 frame);
    /** Matches image against the anchor's map from the predicted pose; true with out if enough inliers. */
    bool relocalize(int anchor, const Mat& image, const omnieval::StampedPose& predicted, RevisitMeasurement& out);
    /** The gate's decision on a posed attempt, counted; fused: the EKF took the update. */
    bool passesGate(double nis) const { return nis >= 0 && nis <= options_.chi2Gate; }
    void count(double nis, bool fused);

    size_t size() const { return anchors_.size(); }
    const omnieval::StampedPose& anchorPose(int anchor) const { return anchors_.at(anchor).camera; }
    const RevisitStats& stats() const { return stats_; }

private:
    struct Anchor {
        omnieval::StampedPose camera;
        Matx66d covariance;
        std::unique_ptr<Relocalizer> map;
    };

    const omnicam::CameraModel& camera_;
    const RevisitOptions options_;
    double thresholdRad_, sigmaRad_;
    int iterations_;
    std::vector<Anchor> anchors_;
    int64 lastAttempt_ = std::numeric_limits<int64>::min() / 2;  // no attempt yet
    RevisitStats stats_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
