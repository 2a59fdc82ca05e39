// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// RGB-D frames (cv::secperc::RgbdFrame) <-> sensor_msgs: organized PointCloud2 (x y z rgb [label]), depth and
// colour images, CameraInfo; for arm_node (input) and arm_sim_node (output).
#ifndef RV_ROS_RGBD_CONVERSION_HPP
#define RV_ROS_RGBD_CONVERSION_HPP

#include <opencv2/secperc/camera.hpp>
#include <opencv2/secperc/frame_io.hpp>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

namespace rv {
namespace ros_bridge {

/** @brief An organized PointCloud2 of @p frame (height = rows, width = cols, is_dense false: NaN where there is no
depth): float32 x y z (camera frame, metres), rgb as a float32 holding the bytes b g r 0 (PCL's packing) and, if
@p labels (CV_32SC1 of the frame's size) is given, a uint32 `label` field. Throws StsBadArg for a frame that is
not organized CV_32FC3 + CV_8UC3 or labels of another size or type. */
sensor_msgs::PointCloud2 toRgbdCloudMsg(const cv::secperc::RgbdFrame& frame, const cv::Mat& labels,
                                        const ros::Time& stamp, const std::string& frameId);

/** @brief The frame of an organized XYZ + RGB cloud: points CV_32FC3 (non-finite coordinates become NaN), colour
BGR. x, y, z must be float32; `rgb` or `rgba` float32 or uint32 (bytes b g r a, little-endian). Throws StsBadArg
naming what is wrong: an unorganized cloud (height < 2), a size above 8192, a missing or mistyped field, big-endian
data, a buffer that does not match the header. */
cv::secperc::RgbdFrame fromRgbdCloudMsg(const sensor_msgs::PointCloud2& msg);

/** @brief The `label` field (uint32 or int32) of an organized cloud as CV_32SC1, e.g. to read back what arm_node
published. Throws StsBadArg as fromRgbdCloudMsg for a bad layout or a missing label field. */
cv::Mat labelsOfCloudMsg(const sensor_msgs::PointCloud2& msg);

/** @brief A depth image: CV_16UC1 millimetres ("16UC1") or CV_32FC1 metres ("32FC1"), a copy. Throws StsBadArg
for another encoding or a bad geometry (imagePixels()). */
cv::Mat fromDepthImageMsg(const sensor_msgs::Image& msg);

/** @brief A colour image as BGR CV_8UC3 ("bgr8" copied, "rgb8" converted). Throws StsBadArg for another encoding
or a bad geometry. */
cv::Mat fromColourImageMsg(const sensor_msgs::Image& msg);

/** @brief CameraInfo of pinhole intrinsics (no distortion: plumb_bob with D = 0, R = I, P = [K | 0]). */
sensor_msgs::CameraInfo toCameraInfoMsg(const cv::secperc::PinholeCamera& camera, const ros::Time& stamp,
                                        const std::string& frameId);

/** @brief The intrinsics of a CameraInfo (K, width, height). Throws StsBadArg naming the field for intrinsics
PinholeCamera::validate() refuses, a skewed K, a non-zero distortion (the frames are not undistorted here) or
a binning / region of interest (not supported). */
cv::secperc::PinholeCamera fromCameraInfoMsg(const sensor_msgs::CameraInfo& msg);

/** @brief The frame of a registered depth image and a colour image of the same size taken with @p camera
(depth in the camera's size). Throws StsBadArg naming the sizes if they do not agree. */
cv::secperc::RgbdFrame rgbdFromImages(const cv::Mat& depth, const cv::Mat& colourBgr,
                                      const cv::secperc::PinholeCamera& camera);

}  // namespace ros_bridge
}  // namespace rv

#endif
