// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_SEQUENCE_HPP
#define OPENCV_OMNIDATA_SEQUENCE_HPP

#include "opencv2/omnicam/polynomial_camera.hpp"
#include "opencv2/omnieval/trajectory.hpp"

namespace cv {
namespace omnidata {

//! @addtogroup omnidata
//! @{

/** @brief One frame of a sequence in the Multi-FoV layout. */
struct CV_EXPORTS SequenceFrame {
    int id = 0;                  //!< frame id (img%04d_0.png; from 1 in the Multi-FoV layout)
    double t = 0;                //!< timestamp (s)
    std::string image;           //!< image path, absolute or relative to the sequence folder ("" if not rendered)
    std::string depth;           //!< depth map path (data/depth/img%04d_0.depth), "" if there is none
    bool hasPose = false;        //!< whether info/groundtruth.txt has this id
    omnieval::StampedPose pose;  //!< camera-to-world ground truth (if hasPose)
};

/** @brief A sequence folder in the Multi-FoV layout (Zhang et al., ICRA 2016), ours or a real download, as
public readers (mdso's MultiFovReader) read it:

    data/img/img%04d_0.png        images, ids from 1 (img0001_0.png)
    data/depth/img%04d_0.depth    optional ray-distance depth maps (text, whitespace-separated, H lines of W values)
    info/images.txt               "id timestamp img/img%04d_0.png" (path relative to data/; optional)
    info/groundtruth.txt          "id tx ty tz qx qy qz qw", camera to world, ids from 1
    info/intrinsics.txt           the omni camera: "width height", a0..a4, "cx cy" (readMultiFovIntrinsics)
    calib_results.txt             the same camera as an OCamCalib file (ours; read in preference: it holds the
                                  inverse polynomial too)
    info/mask.png                 optional valid-pixel mask (255 = mirror area)
    stamped_groundtruth.txt       rpg-style "t tx ty tz qx qy qz qw" (ours)
    imu0/data.csv                 EuRoC-style IMU (ours)
    wheels0/data.csv              wheel rim speeds of a ground robot (ours, readWheelCsv; optional)
    imu0/sensor.yaml              EuRoC-style IMU noise densities and rate (optional, readSensorYaml)
    cam0/sensor.yaml              EuRoC-style camera-to-body (IMU) transform T_BS (optional, readSensorYaml)

Sequences omni_sim wrote before issue #16 (ids from 0, info/intrinsics.txt in the OCamCalib layout) are still
read; OmniSequence::layoutNote then says so.
*/
class CV_EXPORTS OmniSequence {
public:
    /** @brief Reads a sequence folder. Needs info/images.txt or info/groundtruth.txt; the other files are
    optional. Throws StsBadArg for a missing folder and StsParseError naming file, line and entry for
    malformed files (wrong column count, non-numbers, duplicate ids, decreasing timestamps). */
    static OmniSequence open(const std::string& folder);

    std::string folder;                     //!< sequence root
    std::vector<SequenceFrame> frames;      //!< frames in file order (images.txt, else groundtruth ids)
    Ptr<omnicam::PolynomialCamera> camera;  //!< info/intrinsics.txt, empty if absent
    Mat mask;                               //!< info/mask.png, empty if absent
    std::string imuCsv;                     //!< path of imu0/data.csv, "" if absent
    std::string wheelCsv;                   //!< path of wheels0/data.csv (readWheelCsv), "" if absent
    std::string imuYaml;                    //!< path of imu0/sensor.yaml, "" if absent
    std::string cameraYaml;                 //!< path of cam0/sensor.yaml, "" if absent
    std::string calibrationFile;            //!< the file camera was read from ("" if none)
    /** What the reader accepted that is not the Multi-FoV layout ("" for a folder in it): frame ids from 0 or
    an info/intrinsics.txt in the OCamCalib layout, as omni_sim wrote them before issue #16. Tools print it. */
    std::string layoutNote;

    /** @brief Loads a frame image (throws StsBadArg naming the file if unreadable). */
    Mat image(size_t index, int flags = 0) const;
    /** @brief Loads a frame's depth map (CV_32F, H x W ray distances); throws StsBadArg if the frame has none
    and StsParseError naming file and line if rows differ in length or the size is not the camera's. */
    Mat depth(size_t index) const;
    /** @brief Ground-truth poses of the frames that have one, with timestamps. */
    omnieval::Trajectory groundTruth() const;
};

/** @brief Writes a sequence folder in the same layout; frames are added one by one, the index files at the end. */
class CV_EXPORTS SequenceWriter {
public:
    /** @brief Prepares folder (must exist) and its data/img, info sub-folders. */
    explicit SequenceWriter(const std::string& folder);
    /** @brief Adds a frame (ids from 1 in the Multi-FoV layout; throws StsBadArg for id < 0). image may be empty
    (ground truth only); depth (CV_32F ray distances) optional. */
    void addFrame(int id, double t, const omnieval::StampedPose& cameraToWorld, const Mat& image = Mat(),
                  const Mat& depth = Mat());
    /** @brief Writes info/images.txt (if images were added), info/groundtruth.txt and stamped_groundtruth.txt. */
    void finish();
    /** @brief Path below the sequence folder. */
    std::string path(const std::string& relative) const;

private:
    std::string folder_;
    std::vector<SequenceFrame> frames_;
};

//! @}

}  // namespace omnidata
}  // namespace cv

#endif
