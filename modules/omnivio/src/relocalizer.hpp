// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The relocalisation of OmniVisualOdometry after a blackout (issue #17): the map of the last image before a frame
// gap, matched again once the camera is back, gives an absolute camera pose for the EKF.
#ifndef OPENCV_OMNIVIO_RELOCALIZER_HPP
#define OPENCV_OMNIVIO_RELOCALIZER_HPP

#include "opencv2/omnivio/visual_odometry.hpp"
#include "absolute_pose.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** What one relocalisation attempt found. */
struct Relocalization {
    AbsolutePose pose;  //!< camera pose in the map's (the EKF's world) frame, covariance from the bearings
    int predicted = 0;  //!< map points the prediction puts into the image
    int matched = 0;    //!< ... found again by the forward-backward flow
};

/** Keeps one image with the world points of some of its pixels (the map of the moment the camera went dark:
the VO's triangulated window features in the EKF's world frame) and finds the camera pose of a later image
against it: each point is projected with the predicted camera pose (the IMU-propagated EKF), tracked there by
pyramidal Lucas-Kanade from its pixel in the map image (forward-backward checked), and the bearings of the
matches give a P3P RANSAC pose (estimateAbsolutePose). Matching by flow from the old image rather than by
descriptors: the prediction after 2 s of IMU propagation is within the flow's pyramid reach, and it needs no
descriptor the tracker does not compute. */
class CV_EXPORTS Relocalizer {
public:
    /** camera must outlive the part; thresholdRad: the RANSAC angle; sigmaRad: the bearing noise; minInliers:
        what a pose needs (>= 6, and at least half of the matches). Throws StsBadArg for bad values. */
    Relocalizer(const omnicam::CameraModel& camera, double thresholdRad, double sigmaRad, int minInliers,
                int iterations);

    /** The map: image (CV_8UC1 or CV_8UC3, the camera's size) at time t and pixels[i] of world point points[i].
        Throws StsBadArg for sizes that differ, an empty or wrongly sized image. */
    void remember(double t, const Mat& image, const std::vector<Point2f>& pixels, const std::vector<Vec3d>& points);
    bool hasMap() const { return !points_.empty(); }
    double mapTime() const { return mapTime_; }
    size_t mapSize() const { return points_.size(); }
    void forget() { points_.clear(); }

    /** Matches image against the map with the predicted camera pose; true with out.pose when enough inliers. */
    bool relocalize(const Mat& image, const omnieval::StampedPose& predicted, Relocalization& out);

private:
    const Mat& grey(const Mat& image, Mat& buffer) const;
    void predictPixels(const omnieval::StampedPose& predicted);
    void matchByDescriptor(const Mat& image);

    const omnicam::CameraModel& camera_;
    double thresholdRad_, sigmaRad_;
    int minInliers_, iterations_;
    double mapTime_ = 0;
    Ptr<Feature2D> orb_;
    Mat currentGrey_, mapDescriptors_;
    std::vector<Vec3d> points_;
    // Per attempt (reused): the visible map points, their pixels and the matches' bearings and points.
    std::vector<int> visible_;
    std::vector<Point2f> to_;
    std::vector<KeyPoint> keypoints_;
    Mat descriptors_;
    std::vector<Vec3d> bearings_, matchedPoints_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
