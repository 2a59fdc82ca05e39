// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_VISUAL_ODOMETRY_HPP
#define OPENCV_OMNIVIO_VISUAL_ODOMETRY_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include "opencv2/omnivio/feature_tracker.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"
#include "opencv2/omnivio/visual_inertial_initializer.hpp"
#include "opencv2/omnivio/point_cloud.hpp"
#include "opencv2/omnivio/revisit_options.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include <memory>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Tracking state of OmniVisualOdometry, reported per frame. */
enum class VoState {
    INITIALIZING,  //!< waiting for enough parallax to the reference frame (first start or after LOST)
    TRACKING,      //!< every frame gets a full pose update
    LOST           //!< this frame could not be tracked; the next frame starts a new initialisation
};

/** @brief "initializing", "tracking" or "lost". */
CV_EXPORTS std::string voStateName(VoState state);

/** @brief What happened in a frame besides the pose update (VoFrameResult::events). */
enum class VoEventType {
    DARK_FRAME_SKIPPED,   //!< the frame was too dark or blank to track (OmniVoOptions::darkFrameLevel)
    FRAME_GAP,            //!< the time since the last frame exceeded maxFrameGap: restarting
    WAITING_FOR_IMU,      //!< useImu: the EKF waits for its static initialisation
    IMU_NOT_AT_REST,      //!< ... and the IMU samples seen so far were not at rest
    INITIALIZED,          //!< the odometry (re)initialised in this frame
    LOST,                 //!< too few features or relative-pose inliers: the next frame starts over
    IMU_GAP,              //!< the IMU stream had a gap before this frame
    SCALE_RESTART,        //!< the fused scale left its allowed range: a new VO segment starts
    VO_UPDATE_GATED,      //!< the EKF's chi-square gate rejected this frame's VO pose
    FUSION_INCONSISTENT,  //!< maxGatedUpdates VO poses in a row were gated: a new VO segment starts
    FUSION_ABANDONED,     //!< maxFusionRestarts restarts within fusionRestartWindow: vision only from here
    FRAME_REJECTED,       //!< the frame's timestamp did not increase (repeated or going back): frame ignored
    IMU_SAMPLE_REJECTED,  //!< IMU samples since the last frame were dropped: time not increasing, or a rate or
                          //!< specific force beyond imuMaxGyro / imuMaxAcc (a spike); the message has the counts
    IMU_SATURATED,        //!< IMU samples since the last frame were at imuGyroRange / imuAccRange (clipped)
    RELOCALIZED,          //!< after a frame gap the frame was matched against the map before it: EKF pose update;
                          //!< also a revisit anchor stored, fused or rejected (OmniVoOptions::revisit)
    VI_ALIGNED            //!< the visual-inertial alignment of the segment passed (OmniVoOptions::visualInertialInit)
};

/** @brief The event type's name for logs and counts, the enumerator in lower case with '-': "dark-frame-skipped",
"frame-gap", "waiting-for-imu", "imu-not-at-rest", "initialized", "lost", "imu-gap", "scale-restart",
"vo-update-gated", "fusion-inconsistent", "fusion-abandoned", "frame-rejected", "imu-sample-rejected",
"imu-saturated", "relocalized" or "vi-aligned" ("unknown" for a value outside the enumeration). */
CV_EXPORTS std::string voEventTypeName(VoEventType type);

/** @brief What the odometry did with a frame, for users and logs (VoFrameResult::status; omnivo_run's status.csv).
Finer than VoState: it says where the pose comes from. */
enum class VoTrackingStatus {
    INITIALIZING,    //!< the first VO segment is not initialised yet: no pose (with the IMU: waiting for it)
    TRACKING,        //!< the VO posed this frame (fused with the IMU when it is used)
    LOST,            //!< the tracks were lost in this frame, or (without the IMU) no usable image: no VO pose
    IMU_BRIDGING,    //!< no usable image (dark, blank, over-exposed): the pose is the EKF's IMU propagation
    REINITIALIZING,  //!< after a loss, a new VO segment is initialising; with the IMU the pose is the EKF's
    REJECTED         //!< the frame's timestamp did not increase: nothing was done with it, no pose
};

/** @brief "initializing", "tracking", "lost", "imu-bridging", "reinitialising" or "rejected". */
CV_EXPORTS std::string voTrackingStatusName(VoTrackingStatus status);

/** @brief One event of a frame: its type and a message with the numbers (e.g. "lost: 12 features in the motion
problem"). */
struct CV_EXPORTS VoEvent {
    VoEventType type = VoEventType::INITIALIZED;  //!< what happened
    std::string message;                          //!< human-readable, with the values involved
};

/** @brief Motion estimators of OmniVisualOdometry. */
enum class VoMethod {
    WINDOW,         //!< joint motion and depth over the last L frames (thesis 2.2.3), WindowEstimatorOptions::method
    FRAME_TO_FRAME  //!< plain baseline: two-view relative pose on bearings to the last keyframe + scale propagation
};

/** @brief Options of OmniVisualOdometry (validated by the constructor). */
struct CV_EXPORTS OmniVoOptions {
    FeatureTrackerOptions tracker;       //!< FAST + pyramidal Lucas-Kanade on the raw omni image
    WindowEstimatorOptions window;       //!< the N + 6 problem (method INVERSE or FORWARD, window length L)
    VoMethod method = VoMethod::WINDOW;  //!< WINDOW (thesis) or FRAME_TO_FRAME (baseline)

    double keyframeParallaxDeg = 2.0;   //!< a frame stays in the window when the median rotation-compensated
                                        //!< parallax to the newest kept frame exceeds this; else the next frame
                                        //!< replaces it (every frame still gets its pose)
    double keyframeFeatureRatio = 0.6;  //!< ... or when fewer than this fraction of the live tracks are in the
                                        //!< motion problem (new features need a kept frame to gather observations)
    /** @brief true: a feature whose first frame leaves the window keeps that frame's (fixed) pose as its anchor, so
    its point stays where that frame put it while the track lives (a local map). false: it is handed on to its next
    observation's ray, which passes each frame's rotation error on to the next and drifts more (the urban canyon
    measurements: doc/experiments.md). */
    bool keepAnchors = true;
    /** @brief Amortised window bundle adjustment, vision only: k > 0 = on the frame after every k-th newly kept
    keyframe the solve frees all window poses but the two oldest (WindowEstimator::refine, with
    window.refineIterations and window.anchorRay), the other frames run the N + 6 problem; every frame still gets
    its full pose update. 0 = never (unless window.refineWindowPoses, which refines on every frame). Default 1 (it
    brings the urban canyon's vision-only drift under 1 % of the path; README). Not run while the IMU is fused: the
    EKF has cloned the keyframe poses the refinement would move afterwards (with it the metric scale degrades;
    doc/experiments.md). Must be in [0, 1000]. */
    int refineKeyframeInterval = 1;
    double triangulationParallaxDeg = 0.5;  //!< a feature gets its first depth once its rays differ this much
    double initParallaxDeg = 2.0;           //!< initialisation waits for this median parallax to the reference frame
    int initMinInliers = 40;                //!< relative-pose RANSAC inliers needed to initialise
    double ransacThresholdPx = 1.0;         //!< RANSAC inlier threshold (pixels, converted to an angle)
    int ransacIterations = 200;             //!< RANSAC iterations
    int minTracks = 20;                     //!< fewer features in the motion problem: the frame is LOST
    double maxFrameGap = 0.5;               //!< seconds; a longer gap between frames restarts the initialisation
    double darkFrameLevel = 10;             //!< frames with mean or standard deviation (grey levels) below are skipped

    bool useImu = false;  //!< fuse the IMU (feedImu) with the error-state EKF: metric poses
    ImuEkfOptions ekf;    //!< EKF noise, camera-to-body transform; the VO sets ekf.chi2Gate to
                          //!< 22.46 (99.9 % for 6 dof) if it is 0
    /** @brief true: each VO pose enters the EKF relative to the last keyframe (the newest frame kept fixed in
    the window), whose pose the EKF clones (ImuEkf::setVisionKeyframe): the VO's drift builds up in the filter
    as the sum of keyframe-to-keyframe errors. false: each VO pose is absolute in its segment (the camera at the
    VO's initialisation), with the drift allowance below as independent noise on every pose. */
    bool relativeVisionUpdates = true;
    //! ... from the moment the EKF knows the segment's scale to this relative sigma (before, the poses are taken
    //! absolute in the segment: a relative pose of a few centimetres linearised at a scale far off diverges)
    double relativeUpdateScaleSigma = 0.05;
    /** @brief Issue #19 (filter consistency): fuse only the VO poses of the frames the window keeps (keyframes);
    the other frames are output through the EKF's vision frame but not fused. Why: the VO poses of consecutive
    frames against the same keyframe share its map points, so their errors are strongly correlated, and fused as
    independent measurements they make the EKF overconfident (the NEES far above its chi-square interval while the
    NIS is below it; omnivo_consistency_bench, README). false (default): every frame is fused. */
    bool fuseKeyframesOnly = false;
    double visionDriftRate = 0.01;      //!< VO poses drift: the EKF adds (rate * path length since the reference
                                        //!< (keyframe or segment start))^2 to the position variance
    double visionRotationDrift = 3e-3;  //!< ... and (this * sqrt(frames since the reference))^2 rad^2 to the rotation's
    int maxGatedUpdates = 15;           //!< this many VO updates in a row rejected by the EKF gate restart the VO
    /** Fusion restarts (scale runaway or maxGatedUpdates gated VO updates) within fusionRestartWindow seconds
    after which the IMU is no longer fused and the run goes on vision-only (poses in the VO's own scale,
    continued from the last pose; OmniVisualOdometry::isFusingImu() then returns false and the frame's event
    says so; the options themselves never change after construction). Why: an
    IMU the EKF is wrong about (noise densities far off, a large accelerometer bias the initialisation
    cannot see) makes every restart dead-reckon with a wrong velocity, and the output drifts without bound.
    0: never give up. */
    int maxFusionRestarts = 3;
    double fusionRestartWindow = 10;  //!< seconds (> 0), see maxFusionRestarts
    /** A fusion restart starts the next VO segment from an IMU-only copy of the EKF taken 1-2 times this many
    seconds of accepted VO updates before (propagated with the IMU since, never updated by the VO), not from the
    EKF as the failing segment left it: a VO segment that breaks drags the EKF's velocity and scale with it for
    a few frames before the runaway check or the gate fires, and restarting from that state made the next
    segments' scales as wrong, so the restarts cascaded into abandoning a good IMU. 0: restart from the EKF's
    current state (the behaviour before 17 Dec). Updates given through updateEkf() since the copy are lost by a
    restart. */
    double restartCheckpointSeconds = 0.5;
    /** @brief Issue #19: each VO segment's scale, gravity direction, velocity and IMU biases come from a
    visual-inertial alignment (alignVisualInertial) of its keyframes of the first seconds with the IMU, not from
    the IMU's displacement over the VO initialisation. Until the alignment passes its checks the segment's poses
    are output through the provisional (displacement) scale and not fused; when it passes, the EKF restarts from
    the aligned state with the alignment's covariance (the segment's positions so far are re-scaled, so the
    output jumps once), and the frame's event is VI_ALIGNED. A segment still not aligned after viInitSeconds is
    fused with the provisional scale as with false (the behaviour before 17 Dec). The restart resets the EKF's
    parameter states (ImuEkfOptions::parameterInitial) to their priors. */
    bool visualInertialInit = false;
    double viInitSeconds = 6;  //!< seconds (> 0) a segment waits for its alignment, see visualInertialInit
    //! the alignment's options; its noise, R_BC, t_BC and gravity are replaced by those of ekf
    VisualInertialInitializerOptions viInit;
    /** After a frame gap (a blackout) while fusing, the frames of the next relocalizationSeconds until a new VO
    segment initialises are matched (Lucas-Kanade from the last image before the gap, started at the EKF's
    prediction) against the window's triangulated points of that image, and a P3P RANSAC pose on them is an
    absolute camera pose update of the EKF: the drift of the IMU-only propagation becomes observable and the new
    segment starts from the corrected state. 0: off (the behaviour before 17 Dec). Costs one copy of each tracked
    image while fusing. */
    double relocalizationSeconds = 1.0;
    int relocalizationMinInliers = 8;  //!< RANSAC inliers (and at least half of the matches) a relocalisation needs
    //! anchor keyframe maps relocalised against on revisits while fusing (issue #13); off by default
    RevisitOptions revisit;
    double imuInitSeconds = 0.05;      //!< IMU samples at rest averaged for the static initialisation (short:
                                       //!< a quadrotor that starts moving tilts before the accelerometer shows it)
    double visionCovarianceScale = 1;  //!< the window covariance is conditional on the fixed earlier poses and
                                       //!< ignores the anchor-ray noise; the EKF gets it times this factor

    int maxCloudPoints =
        200000;  //!< capacity of the point cloud (a ring: the oldest points are replaced), [1, kMaxCloudPoints]
    double cloudParallaxDeg = 3.0;  //!< a feature enters the cloud when it dies with at least this parallax
    /** @brief IMU samples whose rate norm exceeds this (rad/s) are dropped as spikes (IMU_SAMPLE_REJECTED): 35
    rad/s is beyond the 2000 deg/s full scale of common MEMS gyros. The EKF integrates over the hole. > 0. */
    double imuMaxGyro = 35;
    double imuMaxAcc = 160;  //!< ... and whose specific force norm exceeds this (m/s^2; 16 g full scale). > 0
    /** @brief The IMU's per-axis full scale (rad/s), 0 = unknown: samples at it are reported (IMU_SATURATED; the
    EKF still integrates them, so the VO updates must correct what the clipping hid). >= 0. */
    double imuGyroRange = 0;
    double imuAccRange = 0;  //!< the same for the accelerometer (m/s^2), 0 = unknown
    /** @brief Throws StsBadArg naming the first bad field (also validates the nested options). */
    void validate() const;
};

/** @brief Per-frame wall time of the stages of thesis Table 2.6 (milliseconds). */
struct CV_EXPORTS VoFrameTiming {
    double featuresMs = 0;  //!< FAST detection and bucketing
    double flowMs = 0;      //!< pyramid and forward-backward Lucas-Kanade
    double motionMs = 0;    //!< motion (and joint depth) estimation, or the two-view RANSAC
    double depthMs = 0;     //!< triangulation of new features, window and map bookkeeping, cloud
    double fusionMs = 0;    //!< EKF propagation and update
    double totalMs = 0;     //!< the whole feedImage() call
};

/** @brief What feedImage() did with a frame. */
struct CV_EXPORTS VoFrameResult {
    int64 frame = -1;                       //!< running frame number (0 = first frame fed)
    double t = 0;                           //!< timestamp
    VoState state = VoState::INITIALIZING;  //!< state after this frame
    bool poseValid = false;                 //!< pose holds an estimate for this frame
    omnieval::StampedPose pose;             //!< camera-to-world (VO units without IMU, metres with IMU)
    Matx66d covariance;                     //!< rotation (camera frame, rad) then position; VO units or metres
    int tracks = 0;                         //!< live feature tracks
    int inWindow = 0;                       //!< features in the motion problem
    int outliers = 0;                       //!< features removed as outliers in this frame
    double rmsPx = 0;                       //!< reprojection RMS after the solve
    double scale = 1;             //!< VO units per output unit: the EKF's lambda with the IMU, else the segment's
    VoFrameTiming timing;         //!< stage timing
    std::vector<VoEvent> events;  //!< what happened besides the pose update, in order (usually none)
    /** @brief Whether events holds an event of this type. */
    bool hasEvent(VoEventType type) const;
    /** @brief The events' messages joined by "; " ("" without events), as omnivo_run's timing.csv shows them. */
    std::string eventText() const;
    /** @brief Poses of earlier frames estimated only now (the frames between the reference frame and the frame
    that completed the initialisation), to be inserted in a trajectory. Empty on most frames. */
    std::vector<omnieval::StampedPose> backfill;
    VoTrackingStatus status = VoTrackingStatus::INITIALIZING;  //!< what was done with the frame (see the enum)
    /** @brief The VO segment of this frame's pose and backfill: 0 for the first initialisation, + 1 at every
    re-initialisation; -1 before the first. Without the IMU each segment has its own scale. */
    int segment = -1;
};

/** @brief The commonly set options of OmniVisualOdometry as plain fields, for OpenCV's binding generator
(cv2.omnivio.VoParams) and the robovision package: toOptions() turns them into OmniVoOptions, every other option
at its default. The constructor copies the defaults of OmniVoOptions. */
struct CV_EXPORTS_W_SIMPLE VoParams {
    /** @brief The defaults of OmniVoOptions. */
    CV_WRAP VoParams();
    CV_PROP_RW String method;                 //!< "inverse" or "forward" (the window problem), or "frame-to-frame"
    CV_PROP_RW int windowLength;              //!< window frames L, [2, kMaxWindow] (WindowEstimatorOptions)
    CV_PROP_RW int maxFeatures;               //!< target number of live tracks (FeatureTrackerOptions)
    CV_PROP_RW double keyframeParallaxDeg;    //!< OmniVoOptions::keyframeParallaxDeg
    CV_PROP_RW double initParallaxDeg;        //!< OmniVoOptions::initParallaxDeg
    CV_PROP_RW int refineKeyframeInterval;    //!< OmniVoOptions::refineKeyframeInterval
    CV_PROP_RW bool keepAnchors;              //!< OmniVoOptions::keepAnchors
    CV_PROP_RW int minTracks;                 //!< OmniVoOptions::minTracks
    CV_PROP_RW double maxFrameGap;            //!< OmniVoOptions::maxFrameGap (seconds)
    CV_PROP_RW bool useImu;                   //!< fuse the IMU samples given to feedImu (OmniVoOptions::useImu)
    CV_PROP_RW String imuNoise;               //!< the EKF's IMU noise: an omnidata::ImuNoise preset name
    CV_PROP_RW Matx33d cameraToImuRotation;   //!< camera-to-IMU rotation (ImuEkfOptions::R_BC)
    CV_PROP_RW Vec3d cameraToImuTranslation;  //!< camera position in the IMU frame, metres (ImuEkfOptions::t_BC)
    /** @brief The options: these fields over the defaults, with WindowEstimatorOptions::minObservations at most
    windowLength. Throws StsBadArg naming the field for an unknown method or preset and for values
    OmniVoOptions::validate() rejects. */
    OmniVoOptions toOptions() const;
};

/** @brief What feedImage() did with a frame, as plain fields for the bindings (VoFrameResult in array form). */
struct CV_EXPORTS_W_SIMPLE VoFrameState {
    /** @brief An empty state (frame -1). */
    CV_WRAP VoFrameState();
    /** @brief The fields of a VoFrameResult. */
    explicit VoFrameState(const VoFrameResult& result);
    CV_PROP_RW int frame;       //!< running frame number (0 = first frame fed)
    CV_PROP_RW double t;        //!< timestamp
    CV_PROP_RW String state;    //!< "initializing", "tracking" or "lost" (voStateName)
    CV_PROP_RW String status;   //!< what was done with the frame (voTrackingStatusName of VoFrameResult::status)
    CV_PROP_RW int segment;     //!< VoFrameResult::segment: the VO segment of the pose, -1 before the first
    CV_PROP_RW bool poseValid;  //!< pose holds an estimate for this frame
    CV_PROP_RW Mat pose;        //!< 1 x 8 CV_64F "t x y z qx qy qz qw" if poseValid, else empty
    CV_PROP_RW Mat backfill;    //!< K x 8 CV_64F: VoFrameResult::backfill (empty on most frames)
    CV_PROP_RW int tracks;      //!< live feature tracks
    CV_PROP_RW int inWindow;    //!< features in the motion problem
    CV_PROP_RW double scale;    //!< VoFrameResult::scale
    CV_PROP_RW double totalMs;  //!< wall time of the feedImage() call (milliseconds)
    CV_PROP_RW std::vector<String> events;  //!< the messages of VoFrameResult::events, in order
};

/** @brief Visual odometry on raw omnidirectional images with optional IMU fusion (thesis 2.2.3, Fig. 2.7).

Pipeline per frame: FAST corners bucketed over the valid mirror area and tracked with pyramidal Lucas-Kanade and a
forward-backward check; bearings from the calibrated model; initialisation by 5-point RANSAC on bearings to a
reference frame; then every frame the joint motion-and-depth problem over the last L frames (WindowEstimator,
inverse or forward formulation) with outlier removal, triangulation of new features and a bounded point cloud.
With useImu an error-state EKF (ImuEkf) propagates with the IMU and fuses each VO pose with its covariance, which
makes the scale metric. A lost frame (too few features, failed solve, frame gap) restarts the initialisation; the
trajectory continues from the last pose and speed. Memory is bounded (fixed-capacity tables, ring-buffer cloud).

Usage, in the style of a VIO facade:
@code
    OmniVisualOdometry vo(camera, options, mask);
    for (...) { vo.feedImu(t, gyro, acc); ... const VoFrameResult& r = vo.feedImage(t, image); }
    vo.cloud().writePly("cloud.ply");
@endcode
*/
class CV_EXPORTS_W OmniVisualOdometry {
public:
    /** @brief The camera is copied. mask: optional CV_8UC1 valid-pixel mask of the camera's image size. */
    OmniVisualOdometry(const omnicam::CameraModel& camera, const OmniVoOptions& options = OmniVoOptions(),
                       const Mat& mask = Mat());
    ~OmniVisualOdometry();

    /** @brief The factory of the bindings: an odometry on a copy of @p camera (StsNullPtr if empty) with
    params.toOptions() and the optional CV_8UC1 mask. */
    CV_WRAP static Ptr<OmniVisualOdometry> create(const Ptr<omnicam::CameraModel>& camera,
                                                  const VoParams& params = VoParams(), InputArray mask = noArray());

    /** @brief feedImage() returning its result as a VoFrameState (the bindings' feedImage). */
    CV_WRAP_AS(feedImage) VoFrameState feedImageState(double t, InputArray image);

    /** @brief cloud() as an (N, 3) CV_32F array of world points (the bindings' cloud). */
    CV_WRAP_AS(cloud) void cloudPoints(OutputArray points) const;

    /** @brief voStateName(state()) (the bindings' state). */
    CV_WRAP_AS(state) String stateName() const;

    /** @brief Processes a frame. A timestamp that does not increase is rejected without an exception: the result
    has status REJECTED and a FRAME_REJECTED event, and the odometry's state is unchanged. A non-finite t is
    StsBadArg; the image must be CV_8UC1/CV_8UC3 of the camera's size (StsBadSize / StsUnsupportedFormat). Dark,
    blank or over-exposed frames are skipped and reported (with the IMU the EKF bridges them). */
    const VoFrameResult& feedImage(double t, const Mat& image);

    /** @brief Adds an IMU sample (body frame; gyro rad/s, specific force m/s^2). Ignored unless useImu. A sample
    whose time does not increase, or beyond imuMaxGyro / imuMaxAcc, is dropped and reported with the next frame
    (IMU_SAMPLE_REJECTED); non-finite values are StsBadArg. */
    CV_WRAP void feedImu(double t, const Vec3d& gyro, const Vec3d& acc);

    /** @brief Fuses another sensor's measurement (e.g. wheelVelocityMeasurement) into the EKF at its current time,
    the last IMU sample fed; the caller linearises it at ekf().state(). See ImuEkf::update for the arguments.
    @return false without an update if the IMU is not being fused (useImu off or the fusion abandoned) or the
    EKF is not initialised yet, and false if its chi-square gate rejected the measurement. */
    bool updateEkf(const Mat& residual, const Mat& H, const Mat& R);

    /** @brief State after the last frame. */
    VoState state() const;
    /** @brief Result of the last frame. */
    const VoFrameResult& lastResult() const;
    /** @brief Current camera-to-world pose and its covariance (see VoFrameResult). */
    omnieval::StampedPose pose() const;
    Matx66d poseCovariance() const;
    /** @brief The EKF (only meaningful with useImu). */
    const ImuEkf& ekf() const;
    /** @brief Triangulated features in the world frame of pose(). */
    const PointCloudBuffer& cloud() const;
    /** @brief The options given at construction (never changed by the odometry). */
    const OmniVoOptions& options() const;
    /** @brief Whether the IMU is being fused: options().useImu until the fusion is abandoned
    (OmniVoOptions::maxFusionRestarts), false from then on. */
    bool isFusingImu() const;
    /** @brief What the revisit anchors (OmniVoOptions::revisit) did so far. */
    RevisitStats revisitStats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
