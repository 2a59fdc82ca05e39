// The support surface (thesis 3.2.2: "the table is always below the objects"): a RANSAC plane.
#ifndef OPENCV_SECPERC_SUPPORT_PLANE_HPP
#define OPENCV_SECPERC_SUPPORT_PLANE_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of fitSupportPlane(). */
struct CV_EXPORTS SupportPlaneParams {
    double ransacThreshold = 0.01;   //!< RANSAC inlier distance in metres (on the subsampled cloud)
    int maxIterations = 300;         //!< RANSAC iterations
    int subsample = 4;               //!< RANSAC runs on every subsample-th pixel in x and y (speed)
    double inlierSigmas = 3.0;       //!< per-pixel inlier band: inlierSigmas * sensor sigma(z) + disparity step
    double minInlierFraction = 0.1;  //!< of the valid points; fewer: CV_Error (no support in view)
};

/** A support plane and the pixels on it. */
struct CV_EXPORTS SupportPlane {
    cv::Vec4d coefficients;  //!< n.x + d = 0 in the camera frame, unit n pointing towards the camera
    cv::Mat mask;            //!< CV_8UC1, 255 where the pixel lies on the plane (per-pixel depth band)
    cv::Mat height;          //!< CV_32FC1 signed distance of every pixel above the plane (NaN if invalid)
    int inliers = 0;         //!< number of pixels in mask

    /** Signed height of a camera-frame point above the plane (positive on the camera's side). */
    double heightOf(const cv::Vec3f& p) const {
        return coefficients[0] * p[0] + coefficients[1] * p[1] + coefficients[2] * p[2] + coefficients[3];
    }
};

/** Width of the depth band a measurement at depth @p z (metres) scatters in for a Kinect-class sensor:
@p sigmas times the axial sigma (1.2 mm + 1.9 mm (z - 0.4 m)^2) plus one disparity step (z^2 / 348 m). Used
by the plane inlier test and the touching threshold. */
CV_EXPORTS double sensorBand(double z, double sigmas);

/** Fits the dominant plane of an organized cloud (PCL SACSegmentation, RANSAC, SACMODEL_PLANE) and marks
its pixels (deterministic: PCL seeds its RANSAC with a constant). CV_Error(StsBadArg) naming `points` on an empty, unorganized, non-CV_32FC3 or all-NaN cloud,
and if fewer than minInlierFraction of the valid points lie on the plane. */
CV_EXPORTS SupportPlane fitSupportPlane(const cv::Mat& points, const SupportPlaneParams& params = SupportPlaneParams());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
