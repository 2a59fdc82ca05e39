// RGB-D frame readers and writers: depth PNG + colour + intrinsics, PCD, PLY and the MANIAC layout.
#ifndef OPENCV_SECPERC_FRAME_IO_HPP
#define OPENCV_SECPERC_FRAME_IO_HPP

#include "opencv2/secperc/camera.hpp"

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** One RGB-D frame as the pipeline consumes it. */
struct CV_EXPORTS RgbdFrame {
    cv::Mat points;  //!< organized CV_32FC3 XYZ in metres, camera frame, NaN = no measurement
    cv::Mat colour;  //!< CV_8UC3 BGR of the same size (black if the source had no colour)
    cv::Mat labels;  //!< CV_32SC1 ground-truth labels if the source has them (MANIAC), else empty
};

/** Checks that @p frame holds an organized CV_32FC3 cloud (height > 1) and, if given, a CV_8UC3 colour
and CV_32S labels of the same size; CV_Error(StsBadArg) naming @p what otherwise. */
CV_EXPORTS void checkOrganizedFrame(const RgbdFrame& frame, const std::string& what = "frame");

/** Reads a 16-bit depth PNG (millimetres), a colour image and pinhole intrinsics (readCamera(); empty
@p intrinsicsFile = Kinect default). CV_Error(StsBadArg) naming the file that is missing or unreadable, a
depth that is not 16-bit single channel, or depth and colour of different sizes. */
CV_EXPORTS RgbdFrame readDepthFrame(const std::string& depthFile, const std::string& colourFile,
                                    const std::string& intrinsicsFile = std::string());

/** Reads a PCD file through pcl::io (PointXYZRGB or PointXYZ, organized or not). An unorganized cloud
comes back as a 1 x N frame. CV_Error(StsBadArg) naming the file if it is missing or unreadable. */
CV_EXPORTS RgbdFrame readPcd(const std::string& filename);
/** Writes an organized or 1 x N frame as binary PCD (PointXYZRGB) through pcl::io. */
CV_EXPORTS void writePcd(const std::string& filename, const RgbdFrame& frame);
/** Reads a PLY point cloud (vertices x y z [red green blue]) through pcl::io; organized if the file
stores width/height (PCL's obj_info), else 1 x N. CV_Error(StsBadArg) naming the file on failure. */
CV_EXPORTS RgbdFrame readPly(const std::string& filename);
/** Writes a frame as binary PLY (PointXYZRGB) through pcl::io, keeping the organization. */
CV_EXPORTS void writePly(const std::string& filename, const RgbdFrame& frame);

/** Reads frame @p index of a MANIAC-style folder: `NNNNN_pc.pcd` (organized cloud) and
`NNNNN_left-labels.dat` (text matrix of integer labels, one image row per line, blank-separated).
CV_Error(StsBadArg) naming the file if one is missing, not organized, or the label matrix does not match
the cloud's size. */
CV_EXPORTS RgbdFrame readManiacFrame(const std::string& folder, int index);
/** Writes frame @p index in the MANIAC layout (the labels must be set). */
CV_EXPORTS void writeManiacFrame(const std::string& folder, int index, const RgbdFrame& frame);
/** Indices of the frames of a MANIAC-style folder, sorted; CV_Error(StsBadArg) naming the folder if it
holds none (not a sequence). */
CV_EXPORTS std::vector<int> listManiacFrames(const std::string& folder);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
