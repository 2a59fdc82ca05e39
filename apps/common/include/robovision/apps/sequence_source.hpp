// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_APPS_SEQUENCE_SOURCE_HPP
#define ROBOVISION_APPS_SEQUENCE_SOURCE_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnidata/sequence.hpp"
#include <cmath>
#include <string>
#include <vector>

namespace rv {
namespace apps {

/** @brief One item of a recorded run, in time order. */
struct SourceEvent {
    enum Kind { IMU, FRAME };
    Kind kind = IMU;              //!< which member holds the data
    cv::omnidata::ImuSample imu;  //!< the sample (kind IMU)
    size_t frameIndex = 0;        //!< index into sequence().frames (kind FRAME)
    double t = 0;                 //!< timestamp (s)
};

/** @brief Replays a sequence folder (omnidata::OmniSequence in the Multi-FoV layout, omni_sim's output, with
imu0/data.csv) as one time-ordered stream of IMU samples and frames, as a robot would receive them: the IMU
samples up to and including a frame's time come before the frame.

Defined behaviour for imperfect streams (each is also reported once in warnings()):
- the IMU ends before the last frame: frames later than the last IMU sample plus maxImuGap (imuEnd()) are still
  yielded; framesAfterImu() counts them so the app can stop there or go on vision-only;
- the IMU starts after the first frame, or has gaps longer than maxImuGap: reported, the stream is unchanged.
Throws StsBadArg (naming the folder) for a sequence without a calibration, without frames with images, or,
with requireImu, without imu0/data.csv; the IMU reader's StsParseError names file and line. */
class SequenceSource {
public:
    SequenceSource(const std::string& folder, bool requireImu, double maxImuGap = 0.1);

    /** @brief Next event in time order; false at the end. */
    bool next(SourceEvent& event);
    /** @brief Starts over from the beginning. */
    void rewind();

    /** @brief The sequence (frames, camera, mask, ground truth). */
    const cv::omnidata::OmniSequence& sequence() const { return seq_; }
    /** @brief The IMU samples (empty without imu0/data.csv). */
    const std::vector<cv::omnidata::ImuSample>& imu() const { return imu_; }
    /** @brief Loads a frame's image (grey); StsBadArg naming the file if it cannot be read. */
    cv::Mat image(size_t frameIndex) const { return seq_.image(frameIndex); }
    /** @brief Frames later than imuEnd() (0 if the IMU covers the run or there is no IMU). */
    size_t framesAfterImu() const { return framesAfterImu_; }
    /** @brief The last IMU sample's time plus maxImuGap (a frame up to this is within an ordinary gap); +inf
    without IMU samples. */
    double imuEnd() const { return imuEnd_; }
    /** @brief Human-readable notes on the streams (layout note, IMU ending early, starting late, gaps). */
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    void checkImu(double maxImuGap);
    cv::omnidata::OmniSequence seq_;
    std::vector<cv::omnidata::ImuSample> imu_;
    std::vector<std::string> warnings_;
    size_t nextImu_ = 0, nextFrame_ = 0, framesAfterImu_ = 0;
    double imuEnd_ = HUGE_VAL;
};

}  // namespace apps
}  // namespace rv

#endif
