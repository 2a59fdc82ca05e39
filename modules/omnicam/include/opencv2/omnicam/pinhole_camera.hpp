// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_PINHOLE_CAMERA_HPP
#define OPENCV_OMNICAM_PINHOLE_CAMERA_HPP

#include "opencv2/omnicam/camera_model.hpp"

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Distortion-free pinhole camera: u = fx x/z + cx, v = fy y/z + cy; points need z > 0. */
class CV_EXPORTS PinholeCamera : public CameraModel {
public:
    /** @brief Builds the model; throws StsBadArg for non-positive focal lengths or an empty size. */
    PinholeCamera(double fx, double fy, double cx, double cy, Size size);

    bool project(const Vec3d& point, Point2d& pixel, Matx23d* jacobian = nullptr) const override;
    bool unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* jacobian = nullptr) const override;
    Size imageSize() const override { return size_; }
    std::string name() const override { return "pinhole"; }
    Ptr<CameraModel> clone() const override;

    /** @brief The 3x3 camera matrix. */
    Matx33d cameraMatrix() const;

private:
    double fx_, fy_, cx_, cy_;
    Size size_;
};

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
