// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_IMU_EKF_HPP
#define OPENCV_OMNIVIO_IMU_EKF_HPP

#include "opencv2/omnidata/imu.hpp"
#include "opencv2/omnieval/trajectory.hpp"
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief One update attempt of ImuEkf (ImuEkf::lastUpdate(), ImuEkfOptions::updateObserver): its normalised
innovation squared r^T S^-1 r with S = H P H^T + R, the chi-square statistic of the gate. For a consistent filter
it is chi2(dof) distributed and white over the updates: the mean NIS over many updates lies in
omnieval::ChiSquareMean's interval of their summed dof (issue #19). */
struct CV_EXPORTS ImuEkfUpdate {
    int64 index = -1;  //!< running number of the update attempts since initialisation (0 = first); -1: none yet
    double t = 0;      //!< filter time of the update (s)
    double nis = -1;   //!< normalised innovation squared (before the gate decided)
    int dof = 0;       //!< measurement dimension: 6 for a VO pose, 3 while only its rotation is fused, m for update()
    bool accepted = false;  //!< false if the chi-square gate rejected it
};

/** @brief Options of ImuEkf. All sigmas are standard deviations; validate() names the first bad field. */
struct CV_EXPORTS ImuEkfOptions {
    omnidata::ImuNoise noise =
        omnidata::ImuNoise::preset("good");  //!< IMU noise densities used for the process noise Q
    Matx33d R_BC = Matx33d::eye();           //!< camera-to-body rotation (omni_sim: Flight::cameraToBody)
    Vec3d t_BC;                              //!< camera position in the body (IMU) frame (metres)
    double gravity = 9.81;                   //!< magnitude of gravity (m/s^2); world z points up
    double scaleRandomWalk = 1e-3;           //!< random walk of log(lambda) per sqrt(s): the monocular scale may drift
    double initialScaleSigma = 1.0;          //!< relative sigma of lambda (sigma of log(lambda)) when V is (re)set
    double initialPositionSigma = 0.0;       //!< sigma of the initial position (m); 0: the start defines the origin
    double initialVelocitySigma = 0.05;      //!< sigma of the initial velocity (m/s)
    double initialAttitudeSigma = 0.02;      //!< sigma of the initial roll and pitch (rad)
    double initialYawSigma = 0.0;            //!< sigma of the initial yaw (rad); 0: the start defines the heading
    double initialGyroBiasSigma = 0.01;      //!< sigma of the initial gyro bias (rad/s)
    double initialAccBiasSigma = 0.1;        //!< sigma of the initial accelerometer bias (m/s^2)
    double chi2Gate = 0.0;   //!< 0: off; else updates whose NIS exceeds it are rejected (22.46: 99.9 % for 6 dof)
    double maxImuGap = 0.1;  //!< IMU steps longer than this (s) are integrated but counted by ImuEkf::imuGaps()
    //! VO positions are fused once the camera is this many position sigmas (of the VO covariance) away from
    //! the origin of the vision frame; before, only VO rotations (no scale information near the origin)
    double minVisionBaseline = 50;
    //! Extra parameter states appended to the error state (e.g. the wheel calibration, WheelCalibrationOptions):
    //! their initial values; empty: none. Each is a constant with a random walk, additive error p = p_est + dp.
    std::vector<double> parameterInitial;
    std::vector<double> parameterSigma;       //!< prior sigma of each parameter (>= 0; same size as parameterInitial)
    std::vector<double> parameterRandomWalk;  //!< random walk of each parameter per sqrt(s) (>= 0; same size)
    /** @brief Estimate the camera-IMU time offset t_d online, as a state of the filter (Li and Mourikis 2014,
    OpenVINS' calib_dt_CAMtoIMU). Convention of estimateImuTimeOffset(): IMU time = camera time + t_d, so a
    camera frame given at the filter time t (its camera stamp, on the IMU's clock) shows the pose at t + t_d.
    false: t_d stays at initialTimeOffset. */
    bool estimateTimeOffset = false;
    double initialTimeOffset = 0;     //!< t_d at initialisation (s, |t_d| <= 0.2: the pose is extrapolated)
    double timeOffsetSigma = 0.03;    //!< prior sigma of t_d (s, in (0, 0.2]) when estimateTimeOffset
    double timeOffsetRandomWalk = 0;  //!< random walk of t_d per sqrt(s) (>= 0; 0: a constant)
    /** @brief Called after every update attempt (accepted or gated) with its NIS and dof, e.g. for a consistency
    check (issue #19); empty (default): nothing is called. Copies of the filter (the VO's restart checkpoints) call
    it too when they are updated. */
    std::function<void(const ImuEkfUpdate&)> updateObserver;

    /** @brief Throws StsBadArg naming the field and its value if an option is out of range. */
    void validate() const;
};

/** @brief Nominal state of ImuEkf (body = IMU frame, world z up). */
struct CV_EXPORTS ImuEkfState {
    double t = 0;                 //!< filter time (s, IMU clock)
    Vec3d p;                      //!< body position in the world (m)
    Vec3d v;                      //!< body velocity in the world (m/s)
    Quatd q = Quatd(1, 0, 0, 0);  //!< body-to-world rotation
    Vec3d bg;                     //!< gyro bias (rad/s)
    Vec3d ba;                     //!< accelerometer bias (m/s^2)
    double scale = 1;             //!< visual scale lambda: vision units per metre (> 0)
};

/** @brief Error-state EKF fusing an IMU with 6-DoF visual odometry of unknown scale (thesis 2.2.3, Fig. 2.7 d;
results 2.3.7), in the style of Weiss' single-sensor fusion and OpenVINS.

**Models.** The IMU measures as synthesizeImu(): gyro = omega_B + b_g + n_g, acc = R_WB^T (a_W - g) + b_a + n_a
with g = (0, 0, -gravity); biases are random walks. Propagation integrates the samples with the trapezoidal
rule (exact rotation for the mean rate, trapezoidal world acceleration); the process noise of a step dt is
sigma^2 dt for the white noises and the bias walks (a sample of density sigma has variance sigma^2 / dt).

**Public error state** (16 values, this order, used by update() and covariance()):
- 0-2 dp: position error, world frame (p = p_est + dp);
- 3-5 dv: velocity error, world frame;
- 6-8 dtheta: attitude error in the body frame (R_WB = R_WB,est Exp(dtheta));
- 9-11 dbg, 12-14 dba: gyro and accelerometer bias errors;
- 15 dl: error of l = log(lambda), i.e. d lambda / lambda.

**Internals.** Once setVisionFrame() was called, the filter keeps the body position and velocity in the vision
frame V, in vision units (s = lambda R_VW (p_WB - p_WV), u = lambda R_VW v_WB), the scale lambda itself, and
the pose of V in the world as a stochastic clone (so V is only as certain as the estimate it was taken from,
and a VO restart does not make the world pose more certain). The VO position is then linear in the state and
the scale acts on the IMU side (ds/dt = u, du/dt = lambda R_VW a_W). The usual world-frame form
lambda R_VW (p_WB - p_WV), linearised at a position estimate that near the origin of V is mostly VO noise,
drives the scale estimate away (it collapsed from the true 0.37 to 0.15 in 0.3 s in the tests), and a
log(lambda) state overshot after VO restarts; update() and covariance() map to and from the public state.

**Vision measurement** (camera pose in V, V units): p_VC = lambda R_VW (p_WB + R_WB t_BC - p_WV),
R_VC = R_VW R_WB R_BC. Its 6x6 covariance is ordered rotation then position; the rotation noise is a camera
frame (right) perturbation: R_VC,measured = R_VC,true Exp(n), as with a Ceres right-multiplying manifold.
Positions are fused once the VO has moved ImuEkfOptions::minVisionBaseline position sigmas from the origin
of V (before, only rotations): near the origin they carry no scale information.

**Time offset** (ImuEkfOptions::estimateTimeOffset): a vision measurement of a frame stamped t_c (camera clock)
is the camera pose at t_c + t_d on the filter's (IMU) clock, extrapolated from the filter time t over
dt = t_c + t_d - t with the body's angular rate omega = gyro - b_g and its derivative (a line through the gyro
samples of the last 0.1 s) and the acceleration a_W of the last sample: R_WB dR, dR = Exp(omega dt +
omega' dt^2 / 2), p_WB + v_WB dt + a_W dt^2 / 2. Its Jacobian with respect to the error of t_d is the camera's
angular rate (rotation rows: R_BC^T omega) and linear velocity (position rows: lambda R_VW (v_WB + a_W dt +
R_WB dR (omega x t_BC))), as in Li and Mourikis, "Online temporal calibration for camera-IMU systems" (IJRR
2014) and OpenVINS. The vision frame V is anchored the same way (setVisionFrame(), setVisionKeyframe()), so
relative updates see the offset through the camera's motion since the keyframe. Feed the IMU up to t_c + t_d
before the update when t_d > 0 (omnivo_run does): the extrapolation is then a few milliseconds, not t_d. t_d is
an internal state after the core (and the vision frame clone) and before the parameter states; update(),
covariance() and the parameter accessors do not see it (timeOffset(), timeOffsetSigma()). bodyPose() and
cameraPose() are at the filter time, not extrapolated.

**Parameter states** (ImuEkfOptions::parameterInitial, e.g. the wheel calibration of WheelCalibrationOptions):
constants with a random walk appended after the public 16, with additive errors; they start uncorrelated with
their prior sigmas at initialisation, only update() with the wider H corrects them, and a vision frame move keeps
them and their correlations.
*/
class CV_EXPORTS ImuEkf {
public:
    /** @brief Size of the error state (see the class description for the order). */
    static constexpr int kErrorDim = 16;
    /** @brief First index of each block of the public error state (class description order), for building
    update() Jacobians and reading covariance() blocks without literal offsets. */
    static constexpr int kPositionIndex = 0;    //!< dp, 3 values
    static constexpr int kVelocityIndex = 3;    //!< dv, 3 values
    static constexpr int kAttitudeIndex = 6;    //!< dtheta (body frame), 3 values
    static constexpr int kGyroBiasIndex = 9;    //!< dbg, 3 values
    static constexpr int kAccelBiasIndex = 12;  //!< dba, 3 values
    static constexpr int kLogScaleIndex = 15;   //!< dl = d lambda / lambda, 1 value

    /** @brief A filter with the given options (validated; throws StsBadArg naming a bad field). */
    explicit ImuEkf(const ImuEkfOptions& options = ImuEkfOptions());
    ~ImuEkf();
    ImuEkf(const ImuEkf& other);             //!< deep copy
    ImuEkf& operator=(const ImuEkf& other);  //!< deep copy

    /** @brief Static initialisation from samples taken at rest: roll and pitch from the mean specific force,
    yaw 0, position and velocity 0, gyro bias = mean gyro, accelerometer bias 0, scale 1, time = time of the
    last sample (which is kept as the start of the next propagation step). Throws StsBadArg if samples is
    empty, not finite, or clearly not at rest (mean specific force off gravity by more than 10 %, gyro or
    accelerometer scatter above 0.1 rad/s or 1.5 m/s^2 RMS). */
    void initializeAtRest(const std::vector<omnidata::ImuSample>& samples);

    /** @brief Initialisation from a known state; the covariance comes from the initial* options. Throws
    StsBadArg for a non-finite field, a zero quaternion or a non-positive scale. */
    void initialize(const ImuEkfState& state);

    /** @brief True after initialize() or initializeAtRest(). */
    bool isInitialized() const;

    /** @brief Propagates to s.t with the IMU sample s. Times must increase strictly (the first sample after
    initialisation may carry the filter time); otherwise, or for a non-finite sample, throws StsBadArg.
    A step longer than maxImuGap is still integrated and counted by imuGaps(). */
    void propagate(const omnidata::ImuSample& s);

    /** @brief Propagates to time t >= the filter time holding the last IMU sample (use it to reach a camera
    frame between two IMU samples; the next propagate() interpolates from there). Needs one sample seen. */
    void propagateTo(double t);

    /** @brief Sets the vision frame V to the current camera pose estimate (call when the VO starts or
    restarts); the scale keeps its value (or takes initialScale if > 0) and its covariance is reset to
    initialScaleSigma without cross terms. V is the camera at cameraTime + timeOffset() (see updateVisionPose()). */
    void setVisionFrame(double initialScale = 0, double cameraTime = std::numeric_limits<double>::quiet_NaN());

    /** @brief Moves the vision frame V onto the current camera pose estimate as a stochastic clone, keeping the
    scale and its correlations (the same VO run goes on). Call it after the update of a VO keyframe and give the
    next VO poses relative to that keyframe: the VO's drift then enters as the sum of its keyframe-to-keyframe
    errors, as it builds up, instead of as noise on absolute poses (relative updates, cf. Mourikis' stochastic
    cloning). The minVisionBaseline test keeps counting from the setVisionFrame() origin. Throws StsError before
    setVisionFrame(). cameraTime: as for updateVisionPose(). */
    void setVisionKeyframe(double cameraTime = std::numeric_limits<double>::quiet_NaN());

    /** @brief True once setVisionFrame() was called. */
    bool hasVisionFrame() const;

    /** @brief VO update at the current filter time (propagate to the frame time first).
    @param p_VC camera position in V (vision units).
    @param q_VC camera-to-V rotation (normalised here; must not be zero).
    @param covariance 6x6 covariance, rotation (rad^2) then position (vision units^2), symmetric positive
    definite.
    @param cameraTime the frame's camera stamp: the pose is that of the camera at cameraTime + timeOffset() on the
    filter's (IMU) clock, extrapolated from the filter time (at most 0.25 s away; otherwise StsBadArg). NaN
    (default): the filter time is the frame's stamp. Feeding the IMU up to the stamp plus timeOffset() before the
    update keeps the extrapolation short (a rate extrapolated 30 ms ahead biased t_d by 1-3 ms in the tests).
    @return false if the chi-square gate rejected it (counted by rejectedUpdates()). */
    bool updateVisionPose(const Vec3d& p_VC, const Quatd& q_VC, const Matx66d& covariance,
                          double cameraTime = std::numeric_limits<double>::quiet_NaN());

    /** @brief Generic EKF update for other sensors (e.g. wheel odometry).
    @param residual m x 1 (CV_64F) measurement minus prediction.
    @param H m x 16 Jacobian of the measurement with respect to the error state (class description order), or
    m x (16 + parameterCount()): the last columns on the parameter states (ImuEkfOptions::parameterInitial).
    @param R m x m measurement covariance, symmetric positive definite.
    @return false if gated. */
    bool update(const Mat& residual, const Mat& H, const Mat& R);

    /** @brief Current nominal state. */
    ImuEkfState state() const;
    /** @brief 16x16 covariance of the error state (class description order). */
    Matx<double, 16, 16> covariance() const;
    /** @brief Number of parameter states (ImuEkfOptions::parameterInitial; 0 before initialisation). */
    int parameterCount() const;
    /** @brief Current parameter estimates, parameterCount() x 1 CV_64F (empty if none). */
    Mat parameters() const;
    /** @brief Covariance of the parameter states, parameterCount() square CV_64F (empty if none). */
    Mat parameterCovariance() const;
    /** @brief The camera-IMU time offset t_d (s; IMU time = camera time + t_d): the estimate with
    ImuEkfOptions::estimateTimeOffset, else ImuEkfOptions::initialTimeOffset. */
    double timeOffset() const;
    /** @brief Sigma of the time offset estimate (s); 0 when it is not estimated or before initialisation. */
    double timeOffsetSigma() const;
    /** @brief Body (IMU) pose in the world at the filter time. */
    omnieval::StampedPose bodyPose() const;
    /** @brief Camera pose in the world at the filter time (body pose composed with R_BC, t_BC). */
    omnieval::StampedPose cameraPose() const;
    /** @brief Pose of the vision frame V in the world (identity before setVisionFrame()). */
    omnieval::StampedPose visionFrame() const;

    /** @brief Normalised innovation squared of the last update attempt (accepted or not); -1 before any. */
    double lastNis() const;
    /** @brief The last update attempt: NIS, dof, time, whether accepted, and its running index (index -1 before
    any since initialisation; a new index or time tells a caller polling after each frame that an update ran). */
    const ImuEkfUpdate& lastUpdate() const;
    /** @brief Number of updates rejected by the chi-square gate. */
    int rejectedUpdates() const;
    /** @brief Number of IMU steps longer than maxImuGap. */
    int imuGaps() const;
    /** @brief The options. */
    const ImuEkfOptions& options() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
