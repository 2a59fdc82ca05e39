// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef FLYPI_PIPELINE_HPP
#define FLYPI_PIPELINE_HPP

#include "flypi/config.hpp"
#include "flypi/imu_prefilter.hpp"
#include "opencv2/omnivio/visual_odometry.hpp"
#include <memory>
#include <string>
#include <vector>

namespace rv {
namespace apps {

/** @brief Milliseconds per stage of one frame (wall clock). */
struct FlyPiTiming {
    double imuFilterMs = 0;  //!< causal EPF on the IMU samples fed since the previous frame
    double imuFuseMs = 0;    //!< EKF propagation with those samples
    double voMs = 0;         //!< OmniVisualOdometry::feedImage (tracking, motion, EKF update)
    double totalMs = 0;      //!< the three above (the estimator's share of the frame)
    double cpuMs = 0;        //!< thread CPU time of the same work (what one core spends; robust to a shared host)
};

/** @brief The pipeline's answer to one frame. */
struct FlyPiFrameResult {
    double t = 0;                          //!< frame time (s)
    bool valid = false;                    //!< the poses hold an estimate (finite); false e.g. before the IMU start
    cv::omnieval::StampedPose cameraPose;  //!< camera-to-world (metres with the IMU fused)
    cv::omnieval::StampedPose bodyPose;    //!< body (IMU) to world
    cv::Vec3d velocity;                    //!< body velocity in the world (m/s; EKF with the IMU, else differenced)
    cv::Matx66d covariance;                //!< camera rotation (rad) then position (m), as OmniVisualOdometry gives it
    cv::omnivio::VoState voState = cv::omnivio::VoState::INITIALIZING;  //!< tracking state after this frame
    bool fusingImu = false;       //!< the EKF fuses the IMU (false before the static start or after abandon)
    bool hasVisionFrame = false;  //!< the EKF fuses the VO (it has a vision frame): scale and scaleSigma are set
    double scale = 1;             //!< the EKF's visual scale (VO units per metre; 1 without a vision frame)
    double scaleSigma = 0;        //!< its relative sigma (sigma of log(scale); 0 without a vision frame)
    int tracks = 0;               //!< live feature tracks
    FlyPiTiming timing;           //!< stage timing
    std::string events;           //!< the VO's events of this frame ("" if none)
};

/** @brief FlyPi's estimator of thesis Fig. 2.7, ROS-free and without file I/O (the ROS node and the file-mode
program both wrap it): IMU -> causal EPF (ImuPrefilter) -> OmniVisualOdometry with the error-state EKF -> body
pose, velocity, covariance, the triangulated point cloud.

Before the VO has initialised (it needs parallax, so the drone must move), the EKF predicts from the IMU alone
after its static start; those poses are valid but drift (see the README's take-off design).
@code
    FlyPiPipeline pipe(config, camera, mask);
    pipe.feedImu(sample);                       // every IMU sample, in time order
    const FlyPiFrameResult& r = pipe.feedImage(t, image);
@endcode */
class FlyPiPipeline {
public:
    /** @brief The camera is copied; mask: optional CV_8UC1 valid-pixel mask of its size. Throws StsBadArg for
    invalid options (named by the option structs). */
    FlyPiPipeline(const FlyPiConfig& config, const cv::omnicam::CameraModel& camera, const cv::Mat& mask = cv::Mat());
    ~FlyPiPipeline();

    /** @brief Adds a raw IMU sample (body frame; gyro rad/s, specific force m/s^2). Times must increase and values
    be finite (StsBadArg). The filtered sample goes to the EKF (it lags by the filter's latency). */
    void feedImu(const cv::omnidata::ImuSample& sample);
    /** @brief Processes a frame (CV_8UC1 or CV_8UC3 of the camera's size; times must increase). */
    const FlyPiFrameResult& feedImage(double t, const cv::Mat& image);

    /** @brief The IMU-only estimate without an image: the EKF's state after the last IMU sample, stamped t (valid
    once the EKF made its static start; the VO is not touched). For the phases that do not use the camera (on the
    floor, the first centimetres of a take-off, see the README). Returns lastResult() afterwards. */
    const FlyPiFrameResult& predict(double t);
    /** @brief Result of the last frame (or predict()). */
    const FlyPiFrameResult& lastResult() const;
    /** @brief The triangulated map (world frame of the poses). */
    const cv::omnivio::PointCloudBuffer& cloud() const;
    /** @brief What the VO's revisit anchors (vo.revisit) did so far: anchors, attempts, fused, rejected. */
    cv::omnivio::RevisitStats revisitStats() const;
    /** @brief The last sample the EPF put out (valid once hasFilteredImu()). */
    const cv::omnidata::ImuSample& filteredImu() const;
    bool hasFilteredImu() const;
    /** @brief Latency the IMU filter adds (s) at the given IMU rate: ImuPrefilterOptions::delaySamples / rate. */
    double imuFilterLatency(double imuRate) const;
    /** @brief The configuration. */
    const FlyPiConfig& config() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apps
}  // namespace rv

#endif
