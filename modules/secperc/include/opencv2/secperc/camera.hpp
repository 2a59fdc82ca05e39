// Pinhole RGB-D camera: intrinsics, their YAML file, depth image -> organized point cloud.
#ifndef OPENCV_SECPERC_CAMERA_HPP
#define OPENCV_SECPERC_CAMERA_HPP

#include <opencv2/core.hpp>
#include <string>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Pinhole intrinsics of an RGB-D sensor whose depth is registered to the colour image.

Camera frame: x right, y down, z along the optical axis (the convention of PCL's organized clouds). */
struct CV_EXPORTS PinholeCamera {
    int width = 640;    //!< image width in pixels
    int height = 480;   //!< image height in pixels
    double fx = 525.0;  //!< focal length x in pixels
    double fy = 525.0;  //!< focal length y in pixels
    double cx = 319.5;  //!< principal point x in pixels
    double cy = 239.5;  //!< principal point y in pixels

    /** The Kinect / Xtion 640x480 default (fx = fy = 525, centre 319.5, 239.5). */
    static PinholeCamera kinect() { return PinholeCamera(); }
    /** Largest image side (pixels) a camera may have: every image of the module (render, depth -> cloud)
        is allocated from these intrinsics, so a file saying 10^9 x 10^9 is refused, not allocated. */
    static constexpr int kMaxSide = 16384;
    /** Largest image (pixels, width x height) a camera may have: 64 Mpx. */
    static constexpr int64 kMaxPixels = int64(1) << 26;
    /** CV_Error(StsBadArg) naming @p source and the field if a size or focal length is not positive,
        a side exceeds kMaxSide or the image kMaxPixels, or the principal point lies outside the image. */
    void validate(const std::string& source = "camera") const;
    /** 3x3 camera matrix K. */
    cv::Matx33d matrix() const;
};

/** Reads intrinsics from YAML: keys `width`, `height`, `fx`, `fy`, `cx`, `cy` (or a 3x3 `camera_matrix`
with `rows`, `cols`, `data` and `image_width` / `image_height`, as OpenCV's calibration writes it, the
`!!opencv-matrix` tag included). Read with the sec YAML reader (cv::sec::detail::parseYaml), not
cv::FileStorage, whose OpenCV 4.6 parser hangs on some malformed text. CV_Error(StsBadArg) naming the file
and key (and line) on malformed YAML or a missing or bad entry, sizes not integers or past
PinholeCamera::kMaxSide / kMaxPixels; an empty @p filename gives PinholeCamera::kinect(). */
CV_EXPORTS PinholeCamera readCamera(const std::string& filename);
/** Writes the intrinsics in the `width height fx fy cx cy` form readCamera() reads. */
CV_EXPORTS void writeCamera(const std::string& filename, const PinholeCamera& camera);

/** Organized point cloud from a depth image: CV_32FC3 XYZ in metres in the camera frame, NaN where the
depth is 0 (no measurement) or not finite.
@param depth CV_16UC1 in millimetres (the PNG convention) or CV_32FC1 in metres, of the camera's size
@param camera intrinsics (validated) */
CV_EXPORTS cv::Mat depthToPoints(const cv::Mat& depth, const PinholeCamera& camera);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
