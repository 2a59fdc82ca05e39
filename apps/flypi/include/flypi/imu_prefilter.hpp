// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_IMU_PREFILTER_HPP
#define FLYPI_IMU_PREFILTER_HPP

#include "opencv2/epf.hpp"
#include "opencv2/omnidata/imu.hpp"
#include <deque>

namespace rv {
namespace apps {

/** @brief Options of the causal EPF on the IMU streams (thesis chapter 4). */
struct ImuPrefilterOptions {
    bool enabled = true;          //!< false: samples pass through unchanged (no latency)
    int window = 5;               //!< EPF window diameter d (odd, >= 3), in samples
    int history = 15;             //!< samples the filter sees each time (odd or even, >= window): the newest ones
    int delaySamples = 0;         //!< output the filtered value this many samples behind the newest one
                                  //!< (0: the newest, latency-free; (window - 1) / 2: a centred window)
    double gyroThreshold = 0.05;  //!< EPF threshold tau of the gyro (rad/s), > 0
    double accThreshold = 0.6;    //!< EPF threshold tau of the accelerometer (m/s^2), > 0
    /** @brief Throws StsBadArg naming the first bad field. */
    void validate() const;
};

/** @brief Causal edge-preserving filter on the IMU: each new sample is filtered together with the last history - 1
samples (cv::epf, gyro and accelerometer as two 3-channel 1-D signals, each with its own threshold), and the
output is the filtered sample delaySamples behind the newest one, so the filter never looks into the future.
The latency it adds is delaySamples sample periods (plus its compute time); until history samples have been seen
the samples pass through unchanged.
@code
    ImuPrefilter f(options);
    if (f.push(raw)) vo.feedImu(f.output().t, f.output().gyro, f.output().acc);
@endcode */
class ImuPrefilter {
public:
    explicit ImuPrefilter(const ImuPrefilterOptions& options = ImuPrefilterOptions());
    /** @brief Adds a sample; returns true if output() holds a new filtered sample. Throws StsBadArg for a non-finite
    sample or a timestamp that does not increase. */
    bool push(const cv::omnidata::ImuSample& sample);
    /** @brief The last filtered sample (valid after push() returned true). */
    const cv::omnidata::ImuSample& output() const { return output_; }
    /** @brief Latency (s) at a given IMU rate: delaySamples / rate (0 if disabled). */
    double latencySeconds(double rate) const;
    const ImuPrefilterOptions& options() const { return options_; }

private:
    ImuPrefilterOptions options_;
    std::deque<cv::omnidata::ImuSample> history_;
    cv::Ptr<cv::epf::EdgePreservingFilter> gyroFilter_, accFilter_;
    cv::Mat gyro_, acc_, gyroOut_, accOut_;
    cv::omnidata::ImuSample output_;
    double lastT_ = -HUGE_VAL;
};

}  // namespace apps
}  // namespace rv

#endif
