// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNICAM_UNIFIED_CAMERA_HPP
#define OPENCV_OMNICAM_UNIFIED_CAMERA_HPP

#include "opencv2/omnicam/camera_model.hpp"

namespace cv {
namespace omnicam {

//! @addtogroup omnicam
//! @{

/** @brief Mei's unified omnidirectional model with radial-tangential distortion, as cv::omnidir uses it.

X_s = X / |X|; m = (x_s, y_s) / (z_s + xi); distortion (k1, k2, p1, p2); u = fx m_x' + s m_y' + cx,
v = fy m_y' + cy. unproject() undistorts by Newton iterations and lifts with the closed form
eta = (xi + sqrt(1 + (1 - xi^2) r^2)) / (1 + r^2), X_s = (eta x, eta y, eta - xi), so rays beyond 90
degrees keep their direction (cv::omnidir::undistortPoints returns x/z, y/z and flips them).
*/
class CV_EXPORTS UnifiedCamera : public CameraModel {
public:
    /** @brief Builds the model; throws StsBadArg for xi < 0, non-positive focal lengths or an empty size. */
    UnifiedCamera(double xi, double fx, double fy, double cx, double cy, Size size, double skew = 0,
                  Vec4d distortion = Vec4d());

    /** @brief From cv::omnidir parameters: K (3x3), D (1x4: k1 k2 p1 p2), xi (1x1 or scalar). */
    static UnifiedCamera fromOmnidir(InputArray K, InputArray D, InputArray xi, Size size);
    /** @brief To cv::omnidir parameters: K (3x3 CV_64F), D (1x4 CV_64F), xi (1x1 CV_64F). */
    void toOmnidir(OutputArray K, OutputArray D, OutputArray xi) const;

    bool project(const Vec3d& point, Point2d& pixel, Matx23d* jacobian = nullptr) const override;
    bool unproject(const Point2d& pixel, Vec3d& bearing, Matx32d* jacobian = nullptr) const override;
    Size imageSize() const override { return size_; }
    std::string name() const override { return "unified"; }
    Ptr<CameraModel> clone() const override;

    double xi() const { return xi_; }  //!< mirror parameter xi

private:
    double xi_, fx_, fy_, cx_, cy_, skew_;
    Vec4d dist_;
    Size size_;
    void distort(const Vec2d& m, Vec2d& md, Matx22d* J) const;
};

//! @}

}  // namespace omnicam
}  // namespace cv

#endif
