// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_VISUAL_INERTIAL_INITIALIZER_HPP
#define OPENCV_OMNIVIO_VISUAL_INERTIAL_INITIALIZER_HPP

#include "opencv2/omnidata/imu.hpp"
#include <string>
#include <vector>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief A camera pose of the up-to-scale visual odometry: the camera at time t (IMU clock) in the VO frame V. */
struct CV_EXPORTS ViKeyframe {
    double t = 0;                   //!< time (s, on the IMU's clock)
    Matx33d R_VC = Matx33d::eye();  //!< camera-to-V rotation
    Vec3d p_VC;                     //!< camera centre in V (vision units: lambda times metres, lambda unknown)
};

/** @brief Options of alignVisualInertial() and VisualInertialInitializer; validate() names the first bad field. */
struct CV_EXPORTS VisualInertialInitializerOptions {
    omnidata::ImuNoise noise = omnidata::ImuNoise::preset("good");  //!< noise densities (weights, covariance)
    Matx33d R_BC = Matx33d::eye();                                  //!< camera-to-body rotation
    Vec3d t_BC;                          //!< camera position in the body (IMU) frame (metres)
    double gravity = 9.81;               //!< magnitude of gravity (m/s^2, > 0)
    double minDuration = 1.0;            //!< keyframes must span at least this many seconds (> 0)
    int minKeyframes = 6;                //!< ... and number at least this many (>= 4)
    double visionPositionSigma = 0.003;  //!< sigma of a keyframe position (vision units, >= 0)
    double visionRotationSigma = 1e-3;   //!< sigma of a keyframe rotation (rad, > 0)
    //! Estimate the accelerometer bias with the gravity magnitude fixed (prior: accBiasPriorSigma around 0);
    //! false: held at 0
    bool estimateAccBias = true;
    double accBiasPriorSigma = 0.2;        //!< prior sigma of each accelerometer bias component (m/s^2, > 0)
    double maxScaleSigma = 0.02;           //!< a solution needs the scale's relative sigma below this (> 0)
    double maxGravityError = 0.1;          //!< ... and the unconstrained gravity's norm within this fraction of gravity
    double minConditionReciprocal = 1e-9;  //!< ... and the column-scaled system's reciprocal condition above this
    int refineIterations = 4;              //!< iterations of the gravity refinement on its sphere (>= 1)

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief What alignVisualInertial() found. */
enum class ViAlignmentStatus {
    OK,      //!< the solution passed every check: use it
    NOT_YET  //!< the window is too short or the motion does not make scale and gravity observable yet (reason)
};

/** @brief The visual-inertial alignment of a window of keyframes. With NOT_YET the numbers are the best guess so far
(possibly NaN) and must not be used to initialise a filter. */
struct CV_EXPORTS ViAlignment {
    ViAlignmentStatus status = ViAlignmentStatus::NOT_YET;
    std::string reason;             //!< why NOT_YET ("" for OK)
    double scale = 0;               //!< lambda: vision units per metre
    double scaleSigma = 0;          //!< relative sigma of lambda (sigma of log(lambda))
    Vec3d gravity;                  //!< gravity in V (m/s^2, pointing down; norm = options.gravity after refinement)
    double gravitySigma = 0;        //!< sigma of the gravity direction (rad, the larger tangent axis)
    Vec3d gyroBias;                 //!< gyro bias (rad/s, body frame)
    Vec3d gyroBiasSigma;            //!< its per-axis sigma
    Vec3d accBias;                  //!< accelerometer bias (m/s^2, body frame; 0 unless options.estimateAccBias)
    Vec3d accBiasSigma;             //!< its per-axis sigma (the prior's where the window does not see it)
    std::vector<Vec3d> velocities;  //!< body velocity in V (m/s) at each keyframe
    Matx33d lastVelocityCovariance = Matx33d::zeros();  //!< covariance of velocities.back() (m^2/s^2)
    double normalizedResidual = 0;                      //!< chi-square of the weighted residuals per degree of freedom
    double conditionReciprocal = 0;  //!< reciprocal condition number of the column-scaled linear system
};

/** @brief Visual-inertial alignment of up-to-scale VO keyframes with the IMU (the initialisation of VINS-Mono and
Mur-Artal and Tardos' visual-inertial ORB-SLAM, re-derived here): (a) the gyro bias from the keyframes' relative
rotations against the preintegrated gyro (Gauss-Newton); (b) accelerometer preintegration between consecutive
keyframes in the body frame of the first; (c) weighted linear least squares for the body velocities at every
keyframe, gravity in V and the metric scale, then the gravity refined on its sphere (2 tangent parameters per
iteration, magnitude options.gravity) together with the accelerometer bias (with its prior); (d) the checks:
enough keyframes and duration, the reciprocal condition of the column-scaled system (constant velocity and pure
rotation make the scale unobservable), a positive scale, an unconstrained gravity of about the right norm, and
the scale's relative sigma below options.maxScaleSigma. The covariance is the weighted problem's inverse
normal matrix, inflated by the normalised residual when that exceeds 1.

The model: body pose R_VB = R_VC R_BC^T, metric body position p_VC / lambda - R_VB t_BC; between keyframes k and
k + 1 (dt): p_k+1 = p_k + v_k dt + g dt^2 / 2 + R_VBk alpha_k, v_k+1 = v_k + g dt + R_VBk beta_k, with the
preintegrated (bias-corrected) IMU alpha, beta.
@param keyframes at least 3 keyframes in increasing time, finite.
@param imu IMU samples in increasing time covering [keyframes.front().t, keyframes.back().t].
@param options the options (validated).
Throws StsBadArg naming the argument for fewer than 3 keyframes, times not increasing, non-finite values, or
IMU samples that do not cover the keyframes. */
CV_EXPORTS ViAlignment alignVisualInertial(const std::vector<ViKeyframe>& keyframes,
                                           const std::vector<omnidata::ImuSample>& imu,
                                           const VisualInertialInitializerOptions& options);

/** @brief A growing window for alignVisualInertial(): IMU samples and VO keyframes are added as they come (keyframes
at least keyframeInterval apart), and tryAlign() attempts the alignment on the window so far. */
class CV_EXPORTS VisualInertialInitializer {
public:
    /** @brief keyframeInterval: minimum seconds between kept keyframes (>= 0). Throws StsBadArg for bad options. */
    explicit VisualInertialInitializer(const VisualInertialInitializerOptions& options = {},
                                       double keyframeInterval = 0.1);
    /** @brief Adds an IMU sample (ignored unless its time increases). */
    void addImu(const omnidata::ImuSample& sample);
    /** @brief Adds a keyframe; returns true if it was kept (at least keyframeInterval after the last kept one and
    covered by the IMU samples so far). */
    bool addKeyframe(const ViKeyframe& keyframe);
    /** @brief Seconds spanned by the kept keyframes. */
    double duration() const;
    /** @brief The kept keyframes. */
    const std::vector<ViKeyframe>& keyframes() const { return keyframes_; }
    /** @brief alignVisualInertial() on the window; NOT_YET while it has fewer than options.minKeyframes. */
    ViAlignment tryAlign() const;
    /** @brief Forgets the keyframes and samples (a new VO segment). */
    void clear();

private:
    VisualInertialInitializerOptions options_;
    double keyframeInterval_;
    std::vector<ViKeyframe> keyframes_;
    std::vector<omnidata::ImuSample> imu_;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
