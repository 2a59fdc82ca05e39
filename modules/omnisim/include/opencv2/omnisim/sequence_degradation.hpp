// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_SEQUENCE_DEGRADATION_HPP
#define OPENCV_OMNISIM_SEQUENCE_DEGRADATION_HPP

#include "opencv2/omnidata/imu.hpp"
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief The degraded-sensor cases of issue #17 (what SequenceDegradation does to a sequence). */
enum class DegradationCase {
    NONE,                     //!< the sequence as it is
    BLACK_FRAMES,             //!< frames in the window replaced by black images (probability `rate` each)
    BLANK_FRAMES,             //!< ... by a uniform grey image (a camera delivering a blank buffer)
    OVEREXPOSED_FRAMES,       //!< ... by the frame over-exposed (gain 4, offset +100, saturated)
    LENS_COVERED,             //!< every frame in the window dark (grey level 3 with sensor noise sigma 2)
    DROPPED_FRAMES,           //!< frames in the window dropped (probability `rate` each)
    DUPLICATE_TIMESTAMPS,     //!< frames in the window get the previous frame's timestamp (probability `rate`)
    NONMONOTONIC_TIMESTAMPS,  //!< frames in the window get a timestamp 1.5 frame periods back (probability `rate`)
    IMU_GAP,                  //!< no IMU samples in the window
    IMU_SPIKES,               //!< IMU samples in the window get an impulse (probability `rate`; spikeGyro, spikeAcc)
    IMU_SATURATION,           //!< IMU samples in the window clipped per axis to gyroRange, accRange
    CLOCK_JUMP                //!< IMU stamps from `start` on are late by clockJump seconds (a camera-IMU clock jump)
};

/** @brief Parses "none", "black", "blank", "overexposed", "lens-covered", "dropped", "duplicate-timestamps",
"nonmonotonic-timestamps", "imu-gap", "imu-spikes", "imu-saturation" or "clock-jump"; StsBadArg naming the value
otherwise. */
CV_EXPORTS DegradationCase parseDegradationCase(const std::string& name);
/** @brief The name parseDegradationCase() reads. */
CV_EXPORTS std::string degradationCaseName(DegradationCase c);
/** @brief Every case but NONE, in the order of the enum. */
CV_EXPORTS std::vector<DegradationCase> allDegradationCases();

/** @brief Parameters of one degradation. The degradation acts on the time window [start, start + duration) of
the sequence's clock (the frame or IMU timestamp), except CLOCK_JUMP, which shifts every IMU sample from start on. */
struct CV_EXPORTS DegradationOptions {
    DegradationCase kind = DegradationCase::NONE;  //!< what to do
    uint64 seed = 0;                               //!< the random draws (which frames, noise, spike directions)
    double start = 3;                              //!< seconds (>= 0)
    double duration = 2;                           //!< seconds (> 0)
    double rate = 0.2;                             //!< probability per frame or IMU sample, in (0, 1]
    double spikeGyro = 50;                         //!< rad/s added in a random direction (IMU_SPIKES)
    double spikeAcc = 300;                         //!< m/s^2 added in a random direction (IMU_SPIKES)
    /** @brief rad/s per axis (IMU_SATURATION), > 0. Small by default: the office flight's rates stay below 0.32
    rad/s in its first 5 s, so that this clips (a unit configured for a range far too small). */
    double gyroRange = 0.2;
    double accRange = 20;    //!< m/s^2 per axis (IMU_SATURATION), > 0 (about 2 g)
    double clockJump = 0.1;  //!< seconds the IMU stamps jump forward (CLOCK_JUMP), > 0
    /** @brief Throws StsBadArg naming the first bad field. */
    void validate() const;
};

/** @brief Degrades a rendered or recorded sequence, deterministically from DegradationOptions::seed: the same
options and inputs give the same output, frame by frame, whatever order the frames are asked in.

Camera frames: frameTimes() gives the timestamps as the degraded camera delivers them (DUPLICATE_TIMESTAMPS,
NONMONOTONIC_TIMESTAMPS), keepFrame() whether a frame is delivered at all (DROPPED_FRAMES), degradeImage() the
image (BLACK_FRAMES, BLANK_FRAMES, OVEREXPOSED_FRAMES, LENS_COVERED). imu() degrades an IMU stream (IMU_GAP,
IMU_SPIKES, IMU_SATURATION, CLOCK_JUMP). A case leaves the other stream untouched.
@code
    SequenceDegradation d(options);
    const std::vector<double> times = d.frameTimes(originalTimes);
    for (i ...) if (d.keepFrame(i, originalTimes[i])) { Mat img = image(i); d.degradeImage(i, originalTimes[i], img);
                                                        vo.feedImage(times[i], img); }
@endcode
*/
class CV_EXPORTS SequenceDegradation {
public:
    /** @brief Validates the options. */
    explicit SequenceDegradation(const DegradationOptions& options);
    const DegradationOptions& options() const { return options_; }

    /** @brief The camera timestamps as delivered (same length; times must increase, StsBadArg otherwise). */
    std::vector<double> frameTimes(const std::vector<double>& times) const;
    /** @brief Whether frame `index` at (original) time t is delivered. */
    bool keepFrame(int index, double t) const;
    /** @brief Degrades the image of frame `index` at time t in place (CV_8UC1 or CV_8UC3; StsBadArg otherwise);
    returns whether it changed it. */
    bool degradeImage(int index, double t, Mat& image) const;
    /** @brief The IMU samples as the degraded IMU delivers them (times must increase, StsBadArg otherwise). */
    std::vector<omnidata::ImuSample> imu(const std::vector<omnidata::ImuSample>& samples) const;

    /** @brief Whether the case changes timestamps so that they no longer increase (a sequence folder cannot hold
    them: OmniSequence rejects decreasing or repeated timestamps). */
    bool breaksTimestampOrder() const;

private:
    bool inWindow(double t) const;
    RNG rngFor(int index, uint64 stream) const;
    bool drawn(int index, uint64 stream) const;
    DegradationOptions options_;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
