// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The initialiser of OmniVisualOdometry (issue #16): the EKF's static initialisation from the IMU samples at rest,
// and the VO's bootstrap, a two-view model between a reference frame and the current one that seeds the window.
#ifndef OPENCV_OMNIVIO_VO_INITIALIZER_HPP
#define OPENCV_OMNIVIO_VO_INITIALIZER_HPP

#include "opencv2/omnivio/visual_odometry.hpp"
#include "feature_window.hpp"
#include "vision_imu_fusion.hpp"

namespace cv {
namespace omnivio {
namespace detail {

/** Bootstraps the odometry. IMU: collects imuInitSeconds of samples and initialises the EKF at rest (sliding on
while the robot moves). Vision: the first frame of a segment is the reference; each later frame replaces the
second one until the 5-point model between the two has initParallaxDeg of median parallax and enough inliers;
then the window holds the two posed frames (segment frame = the current camera, unit baseline) and the
triangulated inliers. */
// CV_EXPORTS: the unit tests of the parts link it, and OpenCV's own build hides every symbol not exported.
class CV_EXPORTS VoInitializer {
public:
    /** options must outlive the part; radiansPerPixel converts ransacThresholdPx to a ray angle. */
    VoInitializer(const OmniVoOptions& options, double radiansPerPixel);

    /** Buffers an IMU sample for the EKF's static initialisation and tries it once imuInitSeconds are there. */
    void feedImu(const ImuSample& sample, ImuEkf& ekf);
    /** Reports that the vision waits for the IMU (and whether the IMU was found moving). */
    void reportWaitingForImu(VoFrameResult& result) const;

    /** Empties the window and makes this frame the reference of a new initialisation. */
    void restartFrom(const TrackedFrame& frame, FeatureWindow& window, VisionImuFusion& fusion) const;

    /** One initialisation attempt with this frame. true: the window holds the two posed frames and the initial
        map (outliers removed from the window, their ids in outlierIds; inliers the number of triangulated
        features); false: not yet (this frame may have become the reference). Sets the motion time of result. */
    bool tryInitialize(const TrackedFrame& frame, FeatureWindow& window, VisionImuFusion& fusion,
                       std::vector<int64>& outlierIds, int& triangulated, VoFrameResult& result);

private:
    void collectCorrespondences(const FeatureWindow& window);
    bool findTwoViewModel(RelativePose& model, VoFrameResult& result);
    double medianParallax(const RelativePose& model);
    int triangulateInliers(const RelativePose& model, FeatureWindow& window);

    const OmniVoOptions& options_;
    const double threshold_;  // RANSAC threshold as a ray angle (radians)
    std::vector<ImuSample> imuAtRest_;
    bool imuNotAtRest_ = false;
    // Reference <-> current correspondences (rays) and their features' index in the window.
    std::vector<Vec3d> referenceRays_, currentRays_;
    std::vector<int> featureIndex_;
    std::vector<double> angles_;
};

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
