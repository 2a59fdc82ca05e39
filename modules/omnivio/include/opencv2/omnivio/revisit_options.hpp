// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Map reuse on revisits (issue #13, FlyPi's figure-of-eight): the options of the anchor keyframe maps that
// OmniVisualOdometry keeps from early in a fused flight and relocalises against when the camera comes back.
#ifndef OPENCV_OMNIVIO_REVISIT_OPTIONS_HPP
#define OPENCV_OMNIVIO_REVISIT_OPTIONS_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Anchor maps for revisits (OmniVoOptions::revisit; off by default).

While the VO tracks and its poses are fused with the IMU, a frame becomes an anchor (its image, the pixels of the
window's well-triangulated features and their points in the EKF's world, the EKF's camera pose and covariance)
while the EKF's camera position and rotation sigmas are small, within anchorWindowSeconds of the first anchor,
and no anchor is within anchorSpacing. Later, when the
EKF's predicted camera is within nearDistance and nearAngleDeg of an anchor at least minAnchorAgeSeconds old, the
frame is matched against the anchor's map (ORB descriptors near the predicted pixels, P3P RANSAC on bearings) and
the absolute pose is an EKF update whose covariance adds the anchor's own covariance (carried to the current
camera) to the bearing noise: a causal loop closure in the filter's world frame. An update whose normalised
innovation squared exceeds chi2Gate is rejected (counted), so a wrong match cannot pull the filter. */
struct CV_EXPORTS RevisitOptions {
    bool enabled = false;                  //!< keep anchors and relocalise against them
    int maxAnchors = 12;                   //!< anchors kept (the first ones), [1, 1000]
    double anchorSpacing = 0.6;            //!< metres (> 0) between anchor camera centres
    double anchorMaxPositionSigma = 0.05;  //!< metres (> 0): a frame is an anchor only below this position sigma
    double anchorMaxRotationSigma =
        0.02;                  //!< radians (> 0): ... and below this sigma of the camera rotation (largest axis)
    int anchorMinPoints = 30;  //!< map points an anchor needs (>= 6)
    /** seconds (> 0) after the first anchor in which the others are taken: early in the flight, before the drift
        the revisits are to remove (the EKF's sigmas alone do not show it: on FlyPi's eight they stay near 0.04 m
        while the error grows to 0.1 m) */
    double anchorWindowSeconds = 4;
    double nearDistance = 0.5;       //!< metres (> 0): the predicted camera is near an anchor within this ...
    double nearAngleDeg = 30;        //!< ... and its rotation differs by less than this (degrees, (0, 180])
    double minAnchorAgeSeconds = 5;  //!< only anchors this old (>= 0) are matched: a revisit, not the same pass
    int attemptInterval = 3;         //!< frames (>= 1) between two attempts while near an anchor
    int minInliers = 12;             //!< RANSAC inliers (>= 6, and half of the matches) a pose needs
    double covarianceScale = 4;      //!< the bearing-noise covariance times this (> 0): map points are not exact
    double chi2Gate = 16.81;         //!< NIS gate of the 6-dof update (> 0; 16.81: 99 % of chi2(6))

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief What the revisit anchors did so far (OmniVisualOdometry::revisitStats()). */
struct CV_EXPORTS RevisitStats {
    int anchors = 0;      //!< anchors stored
    int attempts = 0;     //!< frames matched against an anchor
    int posed = 0;        //!< ... that gave a pose (enough inliers)
    int accepted = 0;     //!< ... whose update passed the NIS gate and was fused
    int rejected = 0;     //!< ... rejected by the NIS gate (or the EKF's own gate)
    double lastNis = -1;  //!< NIS of the last posed attempt
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
