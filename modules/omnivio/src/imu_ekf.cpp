// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Error-state EKF fusing an IMU with scale-free 6-DoF visual odometry (thesis 2.2.3, Fig. 2.7 d; 2.3.7).
// Layout after Weiss' single-sensor fusion (scale in the state, vision frame as states) and OpenVINS
// (stochastic cloning, discrete noise). Equations are given in the header and next to the code.
#include "precomp.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"
#include "option_check.hpp"
#include "so3.hpp"
#include <Eigen/Dense>
#include <deque>

namespace cv {
namespace omnivio {

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

// Error-state blocks (the header documents this order); the vision frame clone follows the core state.
enum : int {
    kP = 0,
    kV = 3,
    kTheta = 6,
    kBg = 9,
    kBa = 12,
    kScale = 15,
    kCore = 16,
    kVTheta = 16,
    kVP = 19,
    kWithVision = 22
};

// The vision pose at t + t_d is extrapolated to first order from the filter time: fine for offsets of a frame
// interval or two, not for seconds.
constexpr double kMaxTimeOffset = 0.2;
constexpr double kMaxExtrapolation = 0.25;  // from the filter time to a camera frame's time (s)
// Span of the gyro samples a straight line is fitted to for the angular rate and acceleration at the filter time
// (a noise-averaging span shorter than the motion's time scale; 0.1 s at 200 Hz: 20 samples).
constexpr double kRateHistory = 0.2;

using detail::expSO3;
using detail::logSO3;
using detail::rightJacobian;
using detail::skew;

using detail::toCv;
using detail::toEigen;
Quatd toCv(const Quaterniond& q) { return Quatd(q.w(), q.x(), q.y(), q.z()); }

bool finiteQuat(const Quatd& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/** Unit Eigen quaternion of q; throws naming `what` for a non-finite or zero quaternion. */
Quaterniond unitQuaternion(const Quatd& q, const char* what) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!finiteQuat(q) || !(n > 1e-9))
        CV_Error_(Error::StsBadArg,
                  ("%s must be a finite non-zero quaternion, got (%g, %g, %g, %g)", what, q.w, q.x, q.y, q.z));
    return Quaterniond(q.w / n, q.x / n, q.y / n, q.z / n);
}

void requireFinite3(const Vec3d& v, const char* what) {
    if (!detail::isFinite(v))
        CV_Error_(Error::StsBadArg, ("%s must be finite, got (%g, %g, %g)", what, v[0], v[1], v[2]));
}

/** Throws naming `what` unless M is finite, symmetric and positive definite. */
void requireCovariance(const MatrixXd& M, const char* what) {
    if (!M.allFinite()) CV_Error_(Error::StsBadArg, ("%s must be finite", what));
    const double tol = 1e-9 * std::max(1.0, M.cwiseAbs().maxCoeff());
    if ((M - M.transpose()).cwiseAbs().maxCoeff() > tol) CV_Error_(Error::StsBadArg, ("%s must be symmetric", what));
    Eigen::LLT<MatrixXd> llt(M);
    if (llt.info() != Eigen::Success)
        CV_Error_(Error::StsBadArg, ("%s must be positive definite (Cholesky failed)", what));
}

MatrixXd toEigen(const Mat& m, const char* what) {
    if (m.empty() || m.channels() != 1 || (m.depth() != CV_64F && m.depth() != CV_32F))
        CV_Error_(Error::StsBadArg, ("%s must be a non-empty single-channel CV_64F or CV_32F matrix", what));
    Mat d;
    m.convertTo(d, CV_64F);
    MatrixXd e(d.rows, d.cols);
    for (int r = 0; r < d.rows; ++r)
        for (int c = 0; c < d.cols; ++c) e(r, c) = d.at<double>(r, c);
    return e;
}

}  // namespace

void ImuEkfOptions::validate() const {
    const detail::OptionCheck requireOption("ImuEkfOptions");
    requireOption(std::isfinite(noise.gyroNoise) && noise.gyroNoise >= 0, "noise.gyroNoise", noise.gyroNoise, ">= 0");
    requireOption(std::isfinite(noise.gyroBiasWalk) && noise.gyroBiasWalk >= 0, "noise.gyroBiasWalk",
                  noise.gyroBiasWalk, ">= 0");
    requireOption(std::isfinite(noise.accNoise) && noise.accNoise >= 0, "noise.accNoise", noise.accNoise, ">= 0");
    requireOption(std::isfinite(noise.accBiasWalk) && noise.accBiasWalk >= 0, "noise.accBiasWalk", noise.accBiasWalk,
                  ">= 0");
    const Matrix3d R = toEigen(R_BC);
    const double orthoError = R.allFinite() ? (R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff() : 1e9;
    requireOption(orthoError < 1e-6, "R_BC", orthoError, "a rotation matrix (R^T R = I); orthogonality error");
    requireOption(R.determinant() > 0, "R_BC", R.determinant(), "a proper rotation; determinant");
    requireOption(detail::isFinite(t_BC), "t_BC", norm(t_BC), "finite; norm");
    requireOption(std::isfinite(gravity) && gravity > 0, "gravity", gravity, "> 0");
    requireOption(std::isfinite(scaleRandomWalk) && scaleRandomWalk >= 0, "scaleRandomWalk", scaleRandomWalk, ">= 0");
    requireOption(std::isfinite(initialScaleSigma) && initialScaleSigma > 0, "initialScaleSigma", initialScaleSigma,
                  "> 0");
    requireOption(std::isfinite(initialPositionSigma) && initialPositionSigma >= 0, "initialPositionSigma",
                  initialPositionSigma, ">= 0");
    requireOption(std::isfinite(initialVelocitySigma) && initialVelocitySigma >= 0, "initialVelocitySigma",
                  initialVelocitySigma, ">= 0");
    requireOption(std::isfinite(initialAttitudeSigma) && initialAttitudeSigma >= 0, "initialAttitudeSigma",
                  initialAttitudeSigma, ">= 0");
    requireOption(std::isfinite(initialYawSigma) && initialYawSigma >= 0, "initialYawSigma", initialYawSigma, ">= 0");
    requireOption(std::isfinite(initialGyroBiasSigma) && initialGyroBiasSigma >= 0, "initialGyroBiasSigma",
                  initialGyroBiasSigma, ">= 0");
    requireOption(std::isfinite(initialAccBiasSigma) && initialAccBiasSigma >= 0, "initialAccBiasSigma",
                  initialAccBiasSigma, ">= 0");
    requireOption(std::isfinite(chi2Gate) && chi2Gate >= 0, "chi2Gate", chi2Gate, ">= 0 (0 = off)");
    requireOption(std::isfinite(maxImuGap) && maxImuGap > 0, "maxImuGap", maxImuGap, "> 0");
    requireOption(std::isfinite(minVisionBaseline) && minVisionBaseline >= 0, "minVisionBaseline", minVisionBaseline,
                  ">= 0");
    const double n = (double)parameterInitial.size();
    requireOption(parameterSigma.size() == parameterInitial.size(), "parameterSigma", (double)parameterSigma.size(),
                  "as long as parameterInitial; its size");
    requireOption(parameterRandomWalk.size() == parameterInitial.size(), "parameterRandomWalk",
                  (double)parameterRandomWalk.size(), "as long as parameterInitial; its size");
    for (size_t i = 0; i < parameterInitial.size(); ++i) {
        requireOption(std::isfinite(parameterInitial[i]), "parameterInitial[i]", parameterInitial[i], "finite");
        requireOption(std::isfinite(parameterSigma[i]) && parameterSigma[i] >= 0, "parameterSigma[i]",
                      parameterSigma[i], ">= 0");
        requireOption(std::isfinite(parameterRandomWalk[i]) && parameterRandomWalk[i] >= 0, "parameterRandomWalk[i]",
                      parameterRandomWalk[i], ">= 0");
    }
    requireOption(n <= 64, "parameterInitial", n, "at most 64 entries; its size");
    requireOption(std::isfinite(initialTimeOffset) && std::abs(initialTimeOffset) <= kMaxTimeOffset,
                  "initialTimeOffset", initialTimeOffset, "within [-0.2, 0.2] s");
    requireOption(std::isfinite(timeOffsetSigma) && timeOffsetSigma > 0 && timeOffsetSigma <= kMaxTimeOffset,
                  "timeOffsetSigma", timeOffsetSigma, "in (0, 0.2] s");
    requireOption(std::isfinite(timeOffsetRandomWalk) && timeOffsetRandomWalk >= 0, "timeOffsetRandomWalk",
                  timeOffsetRandomWalk, ">= 0");
}

struct ImuEkf::Impl {
    ImuEkfOptions o;
    Matrix3d R_BC = Matrix3d::Identity();
    Vector3d t_BC = Vector3d::Zero();
    Vector3d g = Vector3d::Zero();

    bool initialized = false;
    double t = 0;
    // Body position s and velocity u in the vision frame V, in vision units (s = lambda R_VW (p_WB - p_WV),
    // u = lambda R_VW v_WB). Before the first setVisionFrame() V is the world and lambda is not used (1).
    // Keeping the scale on the IMU side makes the VO position measurement linear in s; a measurement
    // lambda R_VW (p_WB - p_WV) linearised at an estimate of p_WB that is itself mostly VO noise near the
    // origin of V drags the scale estimate down (measured: 0.37 -> 0.15 in 0.3 s at rest), see the tests.
    Vector3d s = Vector3d::Zero(), u = Vector3d::Zero(), bg = Vector3d::Zero(), ba = Vector3d::Zero();
    Quaterniond q = Quaterniond::Identity();
    // The visual scale lambda itself (not its log): u = lambda R_VW v, the IMU acceleration in V units and the
    // lever arm are then linear in it, so a restart with a far-off scale does not overshoot through exp().
    double lam = 1;

    bool hasVision = false;
    bool visionMoved = false;  // the VO has left its origin by minVisionBaseline sigmas: positions are fused
    // Pose of the current V in the segment's first vision frame V0 (V units), moved by setVisionKeyframe().
    Matrix3d R_V0V = Matrix3d::Identity();
    Vector3d p_V0V = Vector3d::Zero();
    Quaterniond q_WV = Quaterniond::Identity();
    Vector3d p_WV = Vector3d::Zero();

    MatrixXd P;  // kCore x kCore, or kWithVision x kWithVision once the vision frame is cloned; + the parameters
    // Extra states after the core, the last rows and columns of P: the time offset t_d (first, with
    // estimateTimeOffset), then the parameter states of ImuEkfOptions::parameterInitial. parWalk: their random walks.
    VectorXd par, parWalk;
    int timeOffsetSlot = -1;  // index of t_d in par, -1 when it is not estimated

    bool hasImu = false;
    ImuSample last;
    // The gyro samples of the last kRateHistory seconds: the angular rate and acceleration at the filter time
    // for the extrapolation to the camera's time (a rate held over 30 ms biased t_d by 3-4 ms in the tests).
    std::deque<ImuSample> recent;

    int rejected = 0, gaps = 0;
    double lastNis = -1;
    ImuEkfUpdate lastUpdate;  // the last update attempt (its index counts the attempts since initialisation)

    void requireInitialized(const char* caller) const {
        if (!initialized)
            CV_Error_(Error::StsError, ("ImuEkf::%s: the filter is not initialised (call initialize() or "
                                        "initializeAtRest() first)",
                                        caller));
    }

    /** Throws unless cameraTime is NaN (the filter time) or a stamp whose IMU-clock time cameraTime + t_d is
        within kMaxExtrapolation of the filter time. */
    void requireCameraTime(const char* caller, double cameraTime) const {
        if (std::isnan(cameraTime)) return;
        const double span = cameraTime + timeOffset() - t;
        if (!(std::abs(span) <= kMaxExtrapolation))
            CV_Error_(Error::StsBadArg, ("ImuEkf::%s: cameraTime %.9f + time offset %.6f is %.6f s from the filter "
                                         "time %.9f (at most %g s: propagate closer to the frame first)",
                                         caller, cameraTime, timeOffset(), span, t, kMaxExtrapolation));
    }

    /** The user's parameter states (ImuEkfOptions::parameterInitial): the tail of par. */
    int userParameterCount() const { return (int)par.size() - (timeOffsetSlot >= 0 ? 1 : 0); }
    double timeOffset() const { return timeOffsetSlot >= 0 ? par(timeOffsetSlot) : o.initialTimeOffset; }
    /** Column of t_d in P, -1 when it is not estimated. */
    int timeOffsetColumn() const { return timeOffsetSlot >= 0 ? (int)P.rows() - (int)par.size() + timeOffsetSlot : -1; }

    /** The body's motion from the filter time t over dt to the IMU-clock time of a camera frame stamped
        cameraTime (the filter time when not finite), cameraTime + t_d: rotation dR = Exp(omega dt + alpha dt^2 / 2)
        with the rate omega = gyro - b_g and its derivative alpha at the filter time (gyroLine()), the world
        acceleration aW of the last sample, and phi, the attitude error of R_WB dR (right perturbation) as a
        function of the error state (cols columns; t_d enters through dt, b_g through omega). */
    struct CameraTimeMotion {
        double dt = 0;
        Matrix3d dR;
        Vector3d omega, aW;
        MatrixXd phi;
    };
    CameraTimeMotion cameraTimeMotion(int cols, double cameraTime) const {
        CameraTimeMotion m;
        const double td = (std::isfinite(cameraTime) ? cameraTime : t) + timeOffset() - t;
        m.dt = td;
        Vector3d alpha = Vector3d::Zero();
        m.omega = Vector3d::Zero();
        if (hasImu) gyroLine(m.omega, alpha);
        m.omega -= bg;
        m.aW = hasImu ? Vector3d(q * (toEigen(last.acc) - ba) + g) : Vector3d::Zero();
        const Vector3d turn = m.omega * td + 0.5 * td * td * alpha;  // rotation vector over t_d
        const Matrix3d Jr = rightJacobian(turn);
        m.dR = expSO3(turn);
        m.phi = MatrixXd::Zero(3, cols);
        m.phi.middleCols<3>(kTheta) = m.dR.transpose();
        m.phi.middleCols<3>(kBg) = -td * Jr;
        if (timeOffsetColumn() >= 0) m.phi.col(timeOffsetColumn()) = Jr * (m.omega + td * alpha);
        return m;
    }

    /** Gyro rate w (bias included) and its derivative a at the filter time: a least-squares line through the
        recent samples (the last one alone, a = 0, with fewer than 3). */
    void gyroLine(Vector3d& w, Vector3d& a) const {
        const int n = (int)recent.size();
        if (n < 3) {
            w = toEigen(last.gyro);
            a.setZero();
            return;
        }
        double st = 0, stt = 0;
        Vector3d sw = Vector3d::Zero(), stw = Vector3d::Zero();
        for (const ImuSample& s : recent) {
            const double dt = s.t - t;  // relative to the filter time: the line's value at 0 is the rate now
            const Vector3d rate = toEigen(s.gyro);
            st += dt;
            stt += dt * dt;
            sw += rate;
            stw += dt * rate;
        }
        const double det = n * stt - st * st;
        a = (n * stw - st * sw) / det;
        w = (sw - a * st) / n;
    }

    /** Vision units per metre of the current frame (1 while V is the world). */
    double frameScale() const { return hasVision ? lam : 1.0; }
    Vector3d worldPosition() const { return p_WV + q_WV * s / frameScale(); }
    Vector3d worldVelocity() const { return q_WV * u / frameScale(); }

    /** Rows: world position error dp (0-2) and velocity error dv (3-5) as functions of the error state. */
    MatrixXd worldJacobian() const {
        const int n = (int)P.rows();
        MatrixXd J = MatrixXd::Zero(6, n);
        if (!hasVision) {
            J.block<3, 3>(0, kP).setIdentity();
            J.block<3, 3>(3, kV).setIdentity();
            return J;
        }
        // p = p_WV + R_WV Exp(dtheta_V) (s + ds) exp(-(l + dl)), likewise v with u.
        const double lambda = frameScale();
        const Matrix3d R_WV = q_WV.toRotationMatrix();
        J.block<3, 3>(0, kP) = R_WV / lambda;
        J.block<3, 3>(0, kVTheta) = -R_WV * skew(s) / lambda;
        J.block<3, 1>(0, kScale) = -R_WV * s / (lambda * lambda);
        J.block<3, 3>(0, kVP).setIdentity();
        J.block<3, 3>(3, kV) = R_WV / lambda;
        J.block<3, 3>(3, kVTheta) = -R_WV * skew(u) / lambda;
        J.block<3, 1>(3, kScale) = -R_WV * u / (lambda * lambda);
        return J;
    }

    /** The public 16-D error state (world dp, dv; header order) as a function of the internal one. */
    MatrixXd publicJacobian() const {
        MatrixXd J = MatrixXd::Zero(kCore, P.rows());
        J.topRows(6) = worldJacobian();
        J.block(kTheta, kTheta, kCore - kTheta, kCore - kTheta).setIdentity();
        J(kScale, kScale) = 1 / lam;  // public: error of log(lambda) = d lambda / lambda
        return J;
    }

    /** One integration step of length dt from measurements (w0, a0) at the filter time to (w1, a1) at t + dt. */
    void step(double dt, const Vector3d& w0, const Vector3d& a0, const Vector3d& w1, const Vector3d& a1) {
        if (dt <= 0) return;
        const Matrix3d R0 = q.toRotationMatrix();
        const Vector3d ab0 = a0 - ba, ab1 = a1 - ba;
        const Vector3d wMean = 0.5 * (w0 + w1) - bg;
        const Vector3d dTheta = wMean * dt;
        const Matrix3d dR = expSO3(dTheta);
        const Matrix3d R1 = R0 * dR;
        const Vector3d aW = 0.5 * (R0 * ab0 + R1 * ab1) + g;  // trapezoidal world acceleration
        const double lambda = frameScale();
        const Matrix3d toV = lambda * q_WV.toRotationMatrix().transpose();  // world metres -> V units
        const Vector3d aV = toV * aW;

        // Error-state transition of this step (first order in dt for the couplings).
        const int n = (int)P.rows();
        MatrixXd F = MatrixXd::Identity(n, n);
        const Matrix3d Jr = rightJacobian(dTheta);
        const Matrix3d dAdTheta = -0.5 * toV * (R0 * skew(ab0) + R1 * skew(ab1) * dR.transpose());  // d aV / d dtheta
        const Matrix3d dAdBg = 0.5 * toV * R1 * skew(ab1) * Jr * dt;                                // via R1
        const Matrix3d dAdBa = -0.5 * toV * (R0 + R1);
        F.block<3, 3>(kP, kV) = Matrix3d::Identity() * dt;
        F.block<3, 3>(kP, kTheta) = 0.5 * dt * dt * dAdTheta;
        F.block<3, 3>(kP, kBg) = 0.5 * dt * dt * dAdBg;
        F.block<3, 3>(kP, kBa) = 0.5 * dt * dt * dAdBa;
        F.block<3, 3>(kV, kTheta) = dt * dAdTheta;
        F.block<3, 3>(kV, kBg) = dt * dAdBg;
        F.block<3, 3>(kV, kBa) = dt * dAdBa;
        F.block<3, 3>(kTheta, kTheta) = dR.transpose();
        F.block<3, 3>(kTheta, kBg) = -Jr * dt;
        if (hasVision) {
            // aV = lambda Exp(-dtheta_V) R_VW aW: the scale and the tilt of V act on the IMU side.
            F.block<3, 1>(kP, kScale) = 0.5 * dt * dt * aV / lambda;
            F.block<3, 1>(kV, kScale) = dt * aV / lambda;
            F.block<3, 3>(kP, kVTheta) = 0.5 * dt * dt * skew(aV);
            F.block<3, 3>(kV, kVTheta) = dt * skew(aV);
        }

        // Discrete noise: a white-noise sample of density sigma has variance sigma^2 / dt and acts over dt.
        const double sa2 = o.noise.accNoise * o.noise.accNoise * lambda * lambda;  // in V units
        const double sg2 = o.noise.gyroNoise * o.noise.gyroNoise;
        MatrixXd Q = MatrixXd::Zero(n, n);
        Q.block<3, 3>(kP, kP) = Matrix3d::Identity() * (0.25 * sa2 * dt * dt * dt);
        Q.block<3, 3>(kP, kV) = Q.block<3, 3>(kV, kP) = Matrix3d::Identity() * (0.5 * sa2 * dt * dt);
        Q.block<3, 3>(kV, kV) = Matrix3d::Identity() * (sa2 * dt);
        Q.block<3, 3>(kTheta, kTheta) = Matrix3d::Identity() * (sg2 * dt);
        Q.block<3, 3>(kBg, kBg) = Matrix3d::Identity() * (o.noise.gyroBiasWalk * o.noise.gyroBiasWalk * dt);
        Q.block<3, 3>(kBa, kBa) = Matrix3d::Identity() * (o.noise.accBiasWalk * o.noise.accBiasWalk * dt);
        Q(kScale, kScale) = o.scaleRandomWalk * o.scaleRandomWalk * lam * lam * dt;  // walk of log(lambda)
        for (int i = 0; i < (int)par.size(); ++i)
            Q(n - par.size() + i, n - par.size() + i) = parWalk(i) * parWalk(i) * dt;
        P = F * P * F.transpose() + Q;

        s += u * dt + 0.5 * aV * dt * dt;
        u += aV * dt;
        q = Quaterniond(R1).normalized();
        t += dt;
    }

    /** Adds the error-state correction dx to the nominal state (attitudes: right perturbations). */
    void inject(const VectorXd& dx) {
        s += dx.segment<3>(kP);
        u += dx.segment<3>(kV);
        q = (q * Quaterniond(expSO3(dx.segment<3>(kTheta)))).normalized();
        bg += dx.segment<3>(kBg);
        ba += dx.segment<3>(kBa);
        // A correction may not make the scale non-positive: at most a tenfold shrink per update.
        lam = std::max(lam + dx(kScale), 0.1 * lam);
        if (hasVision) {
            q_WV = (q_WV * Quaterniond(expSO3(dx.segment<3>(kVTheta)))).normalized();
            p_WV += dx.segment<3>(kVP);
        }
        par += dx.tail(par.size());
    }

    /** Moves the vision frame V onto the current camera pose estimate at the camera's time t + t_d, as a
        stochastic clone: R_WV' = R_WB(t + t_d) R_BC, p_WV' = p_WB(t + t_d) + R_WB(t + t_d) t_BC (extrapolated as in
        cameraTimeMotion()), and the body at the filter time in V' units s' = lambda' R_V'W (p_WB - p_WV'),
        u' = lambda' R_V'W v_WB. The new error state is a linear function M of the old one (and, for a new VO run,
        of the error of its own independent scale l'): P' = M P M^T keeps the clone fully correlated with the
        body and with t_d. With newScale false the scale and all its correlations are kept (the same VO run goes
        on from a keyframe). The extra states (t_d, parameters) do not move with the frame. */
    void anchorVisionFrame(double lambda, bool newScale, double cameraTime) {
        const int n = (int)P.rows(), nExtra = (int)par.size(), nOldCore = n - nExtra;
        const MatrixXd Jw = worldJacobian();  // old dp, dv
        const Vector3d p = worldPosition(), v = worldVelocity();
        const CameraTimeMotion motion = cameraTimeMotion(n + 1, cameraTime);
        const double td = motion.dt;
        const Matrix3d R1 = q.toRotationMatrix() * motion.dR;  // body attitude at the camera's time
        const Matrix3d R_WVn = R1 * R_BC, R_VWn = R_WVn.transpose();
        const Vector3d p_WVn = p + v * td + 0.5 * td * td * motion.aW + R1 * t_BC;
        const Vector3d sn = lambda * R_VWn * (p - p_WVn), un = lambda * R_VWn * v;

        // Columns: the old error state, then dl' (the new run's scale; folded into dl when the scale is kept).
        const int scaleColumn = newScale ? n : (int)kScale;
        const MatrixXd dTheta_V = R_BC.transpose() * motion.phi;
        MatrixXd dp = MatrixXd::Zero(3, n + 1), dv = MatrixXd::Zero(3, n + 1);
        dp.leftCols(n) = Jw.topRows(3);
        dv.leftCols(n) = Jw.bottomRows(3);
        MatrixXd dp_V = dp + td * dv - R1 * skew(t_BC) * motion.phi;
        if (timeOffsetColumn() >= 0) dp_V.col(timeOffsetColumn()) += v + td * motion.aW;
        MatrixXd M = MatrixXd::Zero(kWithVision + nExtra, n + 1);
        M.middleRows(kP, 3) = lambda * R_VWn * (dp - dp_V) + skew(sn) * dTheta_V;
        M.block<3, 1>(kP, scaleColumn) += sn / lambda;
        M.middleRows(kV, 3) = lambda * R_VWn * dv + skew(un) * dTheta_V;
        M.block<3, 1>(kV, scaleColumn) += un / lambda;
        M.block(kTheta, kTheta, kScale - kTheta, kScale - kTheta).setIdentity();  // attitude and biases
        M(kScale, scaleColumn) = 1;
        M.middleRows(kVTheta, 3) = dTheta_V;
        M.middleRows(kVP, 3) = dp_V;
        M.block(kWithVision, nOldCore, nExtra, nExtra).setIdentity();
        MatrixXd Paug = MatrixXd::Zero(n + 1, n + 1);
        Paug.topLeftCorner(n, n) = P;
        if (newScale) Paug(n, n) = std::pow(o.initialScaleSigma * lambda, 2);
        P = M * Paug * M.transpose();
        P = 0.5 * (P + P.transpose());

        s = sn;
        u = un;
        q_WV = Quaterniond(R_WVn).normalized();
        p_WV = p_WVn;
        lam = lambda;
        hasVision = true;
    }

    /** Records the update attempt just made (lastNis) and tells the observer. */
    void noteUpdate(int dof, bool accepted) {
        lastUpdate.index += 1;
        lastUpdate.t = t;
        lastUpdate.nis = lastNis;
        lastUpdate.dof = dof;
        lastUpdate.accepted = accepted;
        if (o.updateObserver) o.updateObserver(lastUpdate);
    }

    /** EKF update with residual r (measurement minus prediction), Jacobian H (m x P.cols()) and noise Rm:
        Joseph form, chi-square gate on the normalised innovation squared. */
    bool applyUpdate(const VectorXd& r, const MatrixXd& H, const MatrixXd& Rm) {
        const MatrixXd PHt = P * H.transpose();
        const Eigen::LDLT<MatrixXd> ldlt(H * PHt + Rm);
        if (ldlt.info() != Eigen::Success) CV_Error(Error::StsError, "ImuEkf: innovation covariance is not invertible");
        lastNis = r.dot(ldlt.solve(r));
        const bool accepted = !(o.chi2Gate > 0 && !(lastNis <= o.chi2Gate));
        noteUpdate((int)r.size(), accepted);
        if (!accepted) {
            ++rejected;
            return false;
        }
        const MatrixXd K = ldlt.solve(PHt.transpose()).transpose();
        const MatrixXd IKH = MatrixXd::Identity(P.rows(), P.cols()) - K * H;
        P = IKH * P * IKH.transpose() + K * Rm * K.transpose();
        P = 0.5 * (P + P.transpose());
        inject(K * r);
        return true;
    }
};

ImuEkf::ImuEkf(const ImuEkfOptions& options) : impl_(new Impl) {
    options.validate();
    impl_->o = options;
    impl_->R_BC = toEigen(options.R_BC);
    impl_->t_BC = toEigen(options.t_BC);
    impl_->g = Vector3d(0, 0, -options.gravity);
}

ImuEkf::~ImuEkf() = default;
ImuEkf::ImuEkf(const ImuEkf& other) : impl_(new Impl(*other.impl_)) {}
ImuEkf& ImuEkf::operator=(const ImuEkf& other) {
    if (this != &other) *impl_ = *other.impl_;
    return *this;
}

void ImuEkf::initialize(const ImuEkfState& s) {
    Impl& m = *impl_;
    if (!std::isfinite(s.t)) CV_Error_(Error::StsBadArg, ("ImuEkf::initialize: state.t must be finite, got %g", s.t));
    requireFinite3(s.p, "ImuEkf::initialize: state.p");
    requireFinite3(s.v, "ImuEkf::initialize: state.v");
    requireFinite3(s.bg, "ImuEkf::initialize: state.bg");
    requireFinite3(s.ba, "ImuEkf::initialize: state.ba");
    const Quaterniond q = unitQuaternion(s.q, "ImuEkf::initialize: state.q");
    if (!(std::isfinite(s.scale) && s.scale > 0))
        CV_Error_(Error::StsBadArg, ("ImuEkf::initialize: state.scale must be > 0, got %g", s.scale));

    m.t = s.t;
    m.s = toEigen(s.p);  // V is the world until setVisionFrame()
    m.u = toEigen(s.v);
    m.q_WV = Quaterniond::Identity();
    m.p_WV = Vector3d::Zero();
    m.q = q;
    m.bg = toEigen(s.bg);
    m.ba = toEigen(s.ba);
    m.lam = s.scale;
    m.hasVision = false;
    m.hasImu = false;
    m.recent.clear();
    m.rejected = m.gaps = 0;
    m.lastNis = -1;
    m.lastUpdate = ImuEkfUpdate();

    const ImuEkfOptions& o = m.o;
    m.P = MatrixXd::Zero(kCore, kCore);
    m.P.block<3, 3>(kP, kP) = Matrix3d::Identity() * (o.initialPositionSigma * o.initialPositionSigma);
    m.P.block<3, 3>(kV, kV) = Matrix3d::Identity() * (o.initialVelocitySigma * o.initialVelocitySigma);
    // Roll/pitch and yaw sigmas are world-frame; the attitude error lives in the body frame.
    const Eigen::Vector3d attitudeVar(o.initialAttitudeSigma * o.initialAttitudeSigma,
                                      o.initialAttitudeSigma * o.initialAttitudeSigma,
                                      o.initialYawSigma * o.initialYawSigma);
    const Matrix3d R = q.toRotationMatrix();
    m.P.block<3, 3>(kTheta, kTheta) = R.transpose() * attitudeVar.asDiagonal() * R;
    m.P.block<3, 3>(kBg, kBg) = Matrix3d::Identity() * (o.initialGyroBiasSigma * o.initialGyroBiasSigma);
    m.P.block<3, 3>(kBa, kBa) = Matrix3d::Identity() * (o.initialAccBiasSigma * o.initialAccBiasSigma);
    m.P(kScale, kScale) = std::pow(o.initialScaleSigma * s.scale, 2);  // sigma of log(lambda), times lambda
    // The extra states: t_d (if estimated), then the user's parameters, each with its prior and random walk.
    std::vector<double> initial, sigma, walk;
    m.timeOffsetSlot = o.estimateTimeOffset ? 0 : -1;
    if (o.estimateTimeOffset) {
        initial.push_back(o.initialTimeOffset);
        sigma.push_back(o.timeOffsetSigma);
        walk.push_back(o.timeOffsetRandomWalk);
    }
    initial.insert(initial.end(), o.parameterInitial.begin(), o.parameterInitial.end());
    sigma.insert(sigma.end(), o.parameterSigma.begin(), o.parameterSigma.end());
    walk.insert(walk.end(), o.parameterRandomWalk.begin(), o.parameterRandomWalk.end());
    const int nExtra = (int)initial.size();
    m.par = Eigen::Map<const VectorXd>(initial.data(), nExtra);
    m.parWalk = Eigen::Map<const VectorXd>(walk.data(), nExtra);
    m.P.conservativeResize(kCore + nExtra, kCore + nExtra);
    m.P.rightCols(nExtra).setZero();
    m.P.bottomRows(nExtra).setZero();
    for (int i = 0; i < nExtra; ++i) m.P(kCore + i, kCore + i) = sigma[i] * sigma[i];
    m.initialized = true;
}

void ImuEkf::initializeAtRest(const std::vector<ImuSample>& samples) {
    if (samples.empty()) CV_Error(Error::StsBadArg, "ImuEkf::initializeAtRest: samples is empty");
    Vector3d wMean = Vector3d::Zero(), aMean = Vector3d::Zero();
    for (size_t i = 0; i < samples.size(); ++i) {
        const ImuSample& s = samples[i];
        if (!std::isfinite(s.t) || !detail::isFinite(s.gyro) || !detail::isFinite(s.acc))
            CV_Error_(Error::StsBadArg, ("ImuEkf::initializeAtRest: samples[%d] is not finite", (int)i));
        wMean += toEigen(s.gyro);
        aMean += toEigen(s.acc);
    }
    const double n = (double)samples.size();
    wMean /= n;
    aMean /= n;
    double wScatter = 0, aScatter = 0;
    for (const ImuSample& s : samples) {
        wScatter += (toEigen(s.gyro) - wMean).squaredNorm();
        aScatter += (toEigen(s.acc) - aMean).squaredNorm();
    }
    wScatter = std::sqrt(wScatter / (3 * n));
    aScatter = std::sqrt(aScatter / (3 * n));
    const double gravity = impl_->o.gravity;
    if (std::abs(aMean.norm() - gravity) > 0.1 * gravity || wScatter > 0.1 || aScatter > 1.5)
        CV_Error_(Error::StsBadArg, ("ImuEkf::initializeAtRest: samples are not at rest (mean |acc| %g m/s^2 vs "
                                     "gravity %g, gyro scatter %g rad/s, acc scatter %g m/s^2 RMS)",
                                     aMean.norm(), gravity, wScatter, aScatter));
    // At rest acc = R^T (0, 0, g): roll and pitch of R = Ry(pitch) Rx(roll) follow from its direction.
    const double roll = std::atan2(aMean.y(), aMean.z());
    const double pitch = std::atan2(-aMean.x(), std::hypot(aMean.y(), aMean.z()));
    const Quaterniond q(Eigen::AngleAxisd(pitch, Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Vector3d::UnitX()));
    ImuEkfState s;
    s.t = samples.back().t;
    s.q = toCv(q);
    s.bg = toCv(wMean);
    initialize(s);
    impl_->hasImu = true;
    impl_->last = samples.back();
}

bool ImuEkf::isInitialized() const { return impl_->initialized; }

void ImuEkf::propagate(const ImuSample& s) {
    Impl& m = *impl_;
    m.requireInitialized("propagate");
    if (!std::isfinite(s.t) || !detail::isFinite(s.gyro) || !detail::isFinite(s.acc))
        CV_Error_(Error::StsBadArg, ("ImuEkf::propagate: sample at t = %g is not finite", s.t));
    if (s.t < m.t || (m.hasImu && !(s.t > m.last.t)))
        CV_Error_(Error::StsBadArg, ("ImuEkf::propagate: sample time %.9f does not increase (filter time %.9f, last "
                                     "sample %.9f)",
                                     s.t, m.t, m.hasImu ? m.last.t : m.t));
    const Vector3d w1 = toEigen(s.gyro), a1 = toEigen(s.acc);
    Vector3d w0 = w1, a0 = a1;  // first sample: held back to the filter time
    if (m.hasImu) {
        if (s.t - m.last.t > m.o.maxImuGap) ++m.gaps;
        // Measurements at the filter time, interpolated if propagateTo() moved past the last sample.
        const double alpha = (m.t - m.last.t) / (s.t - m.last.t);
        w0 = (1 - alpha) * toEigen(m.last.gyro) + alpha * w1;
        a0 = (1 - alpha) * toEigen(m.last.acc) + alpha * a1;
    }
    m.step(s.t - m.t, w0, a0, w1, a1);
    m.t = s.t;  // exact, without the rounding of the sum
    m.last = s;
    m.recent.push_back(s);
    while (m.recent.size() > 2 && s.t - m.recent.front().t > kRateHistory) m.recent.pop_front();
    m.hasImu = true;
}

void ImuEkf::propagateTo(double t) {
    Impl& m = *impl_;
    m.requireInitialized("propagateTo");
    if (!m.hasImu) CV_Error(Error::StsError, "ImuEkf::propagateTo: no IMU sample yet (call propagate() first)");
    if (!std::isfinite(t) || t < m.t)
        CV_Error_(Error::StsBadArg,
                  ("ImuEkf::propagateTo: t = %.9f must be finite and >= the filter time %.9f", t, m.t));
    const Vector3d w = toEigen(m.last.gyro), a = toEigen(m.last.acc);
    m.step(t - m.t, w, a, w, a);
    m.t = t;
}

void ImuEkf::setVisionFrame(double initialScale, double cameraTime) {
    Impl& m = *impl_;
    m.requireInitialized("setVisionFrame");
    if (!(std::isfinite(initialScale) && initialScale >= 0))
        CV_Error_(Error::StsBadArg,
                  ("ImuEkf::setVisionFrame: initialScale must be >= 0 (0 = keep), got %g", initialScale));
    m.requireCameraTime("setVisionFrame", cameraTime);
    m.anchorVisionFrame(initialScale > 0 ? initialScale : m.lam, true, cameraTime);
    m.visionMoved = false;
    m.R_V0V.setIdentity();
    m.p_V0V.setZero();
}

void ImuEkf::setVisionKeyframe(double cameraTime) {
    Impl& m = *impl_;
    m.requireInitialized("setVisionKeyframe");
    if (!m.hasVision)
        CV_Error(Error::StsError, "ImuEkf::setVisionKeyframe: no vision frame (call setVisionFrame() first)");
    m.requireCameraTime("setVisionKeyframe", cameraTime);
    // Where the new frame sits in the segment's first one, for the minVisionBaseline test (an estimate is enough).
    const double lambda = m.frameScale();
    const Matrix3d R = m.q.toRotationMatrix(), R_VW = m.q_WV.toRotationMatrix().transpose();
    m.p_V0V += m.R_V0V * (m.s + lambda * R_VW * R * m.t_BC);
    m.R_V0V = m.R_V0V * (R_VW * R * m.R_BC);
    m.anchorVisionFrame(m.lam, false, cameraTime);
}

bool ImuEkf::hasVisionFrame() const { return impl_->hasVision; }

bool ImuEkf::updateVisionPose(const Vec3d& p_VC, const Quatd& q_VC, const Matx66d& covariance, double cameraTime) {
    Impl& m = *impl_;
    m.requireInitialized("updateVisionPose");
    if (!m.hasVision)
        CV_Error(Error::StsError, "ImuEkf::updateVisionPose: no vision frame (call setVisionFrame() first)");
    m.requireCameraTime("updateVisionPose", cameraTime);
    requireFinite3(p_VC, "ImuEkf::updateVisionPose: p_VC");
    const Matrix3d Rmeas = unitQuaternion(q_VC, "ImuEkf::updateVisionPose: q_VC").toRotationMatrix();
    MatrixXd Rm(6, 6);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) Rm(r, c) = covariance(r, c);
    requireCovariance(Rm, "ImuEkf::updateVisionPose: covariance");

    // The camera at its time t + t_d (t_d = 0 unless set or estimated): the body moved by u t_d + aV t_d^2 / 2
    // and turned by dR, so p_VC = s + u t_d + aV t_d^2 / 2 + lambda R_VW R_WB dR t_BC (linear in s and u),
    // R_VC = R_VW R_WB dR R_BC.
    const int n = (int)m.P.cols();
    const Impl::CameraTimeMotion motion = m.cameraTimeMotion(n, cameraTime);
    const double lambda = m.frameScale(), td = motion.dt;
    const Matrix3d R1 = m.q.toRotationMatrix() * motion.dR, R_VW = m.q_WV.toRotationMatrix().transpose();
    const Vector3d lever = lambda * R_VW * R1 * m.t_BC;
    const Vector3d aV = lambda * R_VW * motion.aW;
    const Vector3d drift = 0.5 * td * td * aV;           // the acceleration's part of the motion over t_d
    const Vector3d hp = m.s + m.u * td + drift + lever;  // predicted camera position in V
    const Matrix3d R_VC = R_VW * R1 * m.R_BC;            // predicted camera rotation in V

    VectorXd r(6);
    r.head<3>() = logSO3(R_VC.transpose() * Rmeas);  // camera-frame rotation residual
    r.tail<3>() = toEigen(p_VC) - hp;
    MatrixXd H = MatrixXd::Zero(6, n);
    H.topRows(3) = m.R_BC.transpose() * motion.phi;  // attitude, gyro bias and t_d through R_WB dR
    H.block<3, 3>(0, kVTheta) = -R_VC.transpose();
    H.bottomRows(3) = -lambda * R_VW * R1 * skew(m.t_BC) * motion.phi;  // the lever arm turns with R_WB dR
    H.block<3, 3>(3, kP).setIdentity();
    H.block<3, 3>(3, kV) = td * Matrix3d::Identity();
    H.block<3, 1>(3, kScale) = (lever + drift) / lambda;
    H.block<3, 3>(3, kVTheta) = skew(lever + drift);
    if (m.timeOffsetColumn() >= 0) H.block<3, 1>(3, m.timeOffsetColumn()) += m.u + td * aV;
    // Near the origin of V the VO position carries no scale information, and an EKF fed with it from a
    // far-off scale locks onto a wrong one (the accelerometer bias absorbs the difference). Until the VO has
    // moved minVisionBaseline position sigmas, only the rotation is fused; the velocity the IMU built up by then
    // makes the scale observable at once (like a VO restart in flight).
    const double positionSigma = std::sqrt(Rm.bottomRightCorner<3, 3>().trace() / 3);
    const Vector3d fromSegmentStart = m.p_V0V + m.R_V0V * toEigen(p_VC);
    if (!m.visionMoved && fromSegmentStart.norm() >= m.o.minVisionBaseline * positionSigma) m.visionMoved = true;
    if (!m.visionMoved) return m.applyUpdate(r.head<3>(), H.topRows(3), Rm.topLeftCorner<3, 3>());
    return m.applyUpdate(r, H, Rm);
}

bool ImuEkf::update(const Mat& residual, const Mat& H, const Mat& R) {
    Impl& m = *impl_;
    m.requireInitialized("update");
    const MatrixXd r = toEigen(residual, "ImuEkf::update: residual");
    const MatrixXd h = toEigen(H, "ImuEkf::update: H");
    const MatrixXd n = toEigen(R, "ImuEkf::update: R");
    const int rows = (int)r.rows();
    if (r.cols() != 1)
        CV_Error_(Error::StsBadArg, ("ImuEkf::update: residual must be m x 1, got %d x %d", rows, (int)r.cols()));
    const int nPar = m.userParameterCount();
    if (h.rows() != rows || (h.cols() != kCore && h.cols() != kCore + nPar))
        CV_Error_(Error::StsBadArg,
                  ("ImuEkf::update: H must be %d x %d (or x %d with the parameter states), got %d x %d", rows,
                   (int)kCore, (int)kCore + nPar, (int)h.rows(), (int)h.cols()));
    if (n.rows() != rows || n.cols() != rows)
        CV_Error_(Error::StsBadArg,
                  ("ImuEkf::update: R must be %d x %d, got %d x %d", rows, rows, (int)n.rows(), (int)n.cols()));
    if (!r.allFinite()) CV_Error(Error::StsBadArg, "ImuEkf::update: residual must be finite");
    if (!h.allFinite()) CV_Error(Error::StsBadArg, "ImuEkf::update: H must be finite");
    requireCovariance(n, "ImuEkf::update: R");
    // H is on the public error state (world dp, dv); the chain rule maps it onto the internal one.
    MatrixXd internalH = h.leftCols(kCore) * m.publicJacobian();
    if (h.cols() > kCore) internalH.rightCols(nPar) += h.rightCols(nPar);
    return m.applyUpdate(r.col(0), internalH, n);
}

ImuEkfState ImuEkf::state() const {
    const Impl& m = *impl_;
    ImuEkfState s;
    s.t = m.t;
    s.p = toCv(m.worldPosition());
    s.v = toCv(m.worldVelocity());
    s.q = toCv(m.q);
    s.bg = toCv(m.bg);
    s.ba = toCv(m.ba);
    s.scale = m.lam;
    return s;
}

Matx<double, 16, 16> ImuEkf::covariance() const {
    Matx<double, 16, 16> out;
    if (!impl_->initialized) return out;
    const MatrixXd J = impl_->publicJacobian();
    const MatrixXd P = J * impl_->P * J.transpose();
    for (int r = 0; r < kCore; ++r)
        for (int c = 0; c < kCore; ++c) out(r, c) = 0.5 * (P(r, c) + P(c, r));
    return out;
}

int ImuEkf::parameterCount() const { return impl_->userParameterCount(); }

Mat ImuEkf::parameters() const {
    const int n = impl_->userParameterCount();
    Mat out(n, 1, CV_64F);
    for (int i = 0; i < n; ++i) out.at<double>(i) = impl_->par(impl_->par.size() - n + i);
    return out;
}

double ImuEkf::timeOffset() const { return impl_->timeOffset(); }

double ImuEkf::timeOffsetSigma() const {
    const int c = impl_->initialized ? impl_->timeOffsetColumn() : -1;
    return c >= 0 ? std::sqrt(std::max(0.0, impl_->P(c, c))) : 0.0;
}

Mat ImuEkf::parameterCovariance() const {
    const int n = impl_->userParameterCount();
    Mat out(n, n, CV_64F);
    const MatrixXd block = impl_->P.bottomRightCorner(n, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) out.at<double>(r, c) = block(r, c);
    return out;
}

StampedPose ImuEkf::bodyPose() const {
    StampedPose pose;
    pose.t = impl_->t;
    pose.position = toCv(impl_->worldPosition());
    pose.orientation = toCv(impl_->q);
    return pose;
}

StampedPose ImuEkf::cameraPose() const {
    const Impl& m = *impl_;
    StampedPose pose;
    pose.t = m.t;
    pose.position = toCv(Vector3d(m.worldPosition() + m.q * m.t_BC));
    pose.orientation = toCv(Quaterniond(m.q.toRotationMatrix() * m.R_BC).normalized());
    return pose;
}

StampedPose ImuEkf::visionFrame() const {
    StampedPose pose;
    pose.t = impl_->t;
    pose.position = toCv(impl_->p_WV);
    pose.orientation = toCv(impl_->q_WV);
    return pose;
}

double ImuEkf::lastNis() const { return impl_->lastNis; }
const ImuEkfUpdate& ImuEkf::lastUpdate() const { return impl_->lastUpdate; }
int ImuEkf::rejectedUpdates() const { return impl_->rejected; }
int ImuEkf::imuGaps() const { return impl_->gaps; }
const ImuEkfOptions& ImuEkf::options() const { return impl_->o; }

}  // namespace omnivio
}  // namespace cv
