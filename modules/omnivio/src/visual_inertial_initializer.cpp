// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The visual-inertial alignment of issue #19 (scale, gravity, velocities and biases from a window of VO keyframes
// and the IMU), after the initialisers of VINS-Mono, OpenVINS and visual-inertial ORB-SLAM (re-derived, not copied).
#include "precomp.hpp"
#include "opencv2/omnivio/visual_inertial_initializer.hpp"
#include "option_check.hpp"
#include "so3.hpp"
#include <Eigen/Dense>
#include <opencv2/core/eigen.hpp>

namespace cv {
namespace omnivio {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

using detail::toCv;
using detail::toEigen;

/** The IMU between two keyframes, in the body frame of the first: rotation dR, velocity beta and position alpha
    increments (bias-corrected, gravity-free), and the exact (linear) derivatives of alpha and beta in the
    accelerometer bias. */
struct Preintegration {
    double dt = 0;
    Matrix3d dR = Matrix3d::Identity();
    Vector3d alpha = Vector3d::Zero(), beta = Vector3d::Zero();
    Matrix3d dAlphaDba = Matrix3d::Zero(), dBetaDba = Matrix3d::Zero();
};

/** The sample linearly interpolated at t (inside the samples' span). */
omnidata::ImuSample interpolate(const std::vector<omnidata::ImuSample>& imu, double t) {
    auto after =
        std::upper_bound(imu.begin(), imu.end(), t, [](double x, const omnidata::ImuSample& s) { return x < s.t; });
    if (after == imu.begin()) return imu.front();
    if (after == imu.end()) return imu.back();
    const omnidata::ImuSample& a = *(after - 1);
    const omnidata::ImuSample& b = *after;
    const double w = (t - a.t) / (b.t - a.t);
    omnidata::ImuSample s;
    s.t = t;
    s.gyro = a.gyro * (1 - w) + b.gyro * w;
    s.acc = a.acc * (1 - w) + b.acc * w;
    return s;
}

/** Integrates [t0, t1] with the midpoint of consecutive (interpolated) samples; bg, ba subtracted. The rotation
    of a step is taken at its middle, so the result is second order in the step. */
Preintegration preintegrate(const std::vector<omnidata::ImuSample>& imu, double t0, double t1, const Vector3d& bg,
                            const Vector3d& ba) {
    Preintegration p;
    p.dt = t1 - t0;
    omnidata::ImuSample prev = interpolate(imu, t0);
    auto next =
        std::upper_bound(imu.begin(), imu.end(), t0, [](double x, const omnidata::ImuSample& s) { return x < s.t; });
    while (prev.t < t1) {
        const omnidata::ImuSample cur = (next != imu.end() && next->t < t1) ? *next++ : interpolate(imu, t1);
        const double h = cur.t - prev.t;
        const Vector3d w = 0.5 * (toEigen(prev.gyro) + toEigen(cur.gyro)) - bg;
        const Vector3d f = 0.5 * (toEigen(prev.acc) + toEigen(cur.acc)) - ba;
        const Matrix3d Rmid = p.dR * detail::expSO3(0.5 * h * w);
        p.alpha += p.beta * h + 0.5 * h * h * Rmid * f;
        p.dAlphaDba += p.dBetaDba * h - 0.5 * h * h * Rmid;
        p.beta += h * Rmid * f;
        p.dBetaDba -= h * Rmid;
        p.dR = p.dR * detail::expSO3(h * w);
        prev = cur;
    }
    return p;
}

/** Body poses of the keyframes (R_VB; camera centres stay in vision units). */
std::vector<Matrix3d> bodyRotations(const std::vector<ViKeyframe>& kf, const Matrix3d& R_BC) {
    std::vector<Matrix3d> R(kf.size());
    for (size_t k = 0; k < kf.size(); ++k) R[k] = toEigen(kf[k].R_VC) * R_BC.transpose();
    return R;
}

/** Sum of squared rotation residuals Log(dR(bg)^T R_Bk^T R_Bk+1) and their Jacobian in bg (forward differences);
    Gauss-Newton steps from 0. Returns bg and writes its information matrix (unit weights). */
Vector3d estimateGyroBias(const std::vector<omnidata::ImuSample>& imu, const std::vector<ViKeyframe>& kf,
                          const std::vector<Matrix3d>& R, Matrix3d& information) {
    Vector3d bg = Vector3d::Zero();
    const double h = 1e-6;
    for (int iteration = 0; iteration < 3; ++iteration) {
        Matrix3d JtJ = Matrix3d::Zero();
        Vector3d Jtr = Vector3d::Zero();
        for (size_t k = 0; k + 1 < kf.size(); ++k) {
            const Matrix3d measured = R[k].transpose() * R[k + 1];
            auto residual = [&](const Vector3d& b) {
                return detail::logSO3(
                    Matrix3d(preintegrate(imu, kf[k].t, kf[k + 1].t, b, Vector3d::Zero()).dR.transpose() * measured));
            };
            const Vector3d r = residual(bg);
            Matrix3d J;
            for (int i = 0; i < 3; ++i) J.col(i) = (residual(bg + h * Vector3d::Unit(i)) - r) / h;
            JtJ += J.transpose() * J;
            Jtr += J.transpose() * r;
        }
        bg -= JtJ.ldlt().solve(Jtr);
        information = JtJ;
    }
    return bg;
}

/** The unknowns of one linear solve: the velocities (3 per keyframe), the gravity's parameters (g = g0 + B w: 3
    for the unconstrained first pass, 2 tangent ones on the sphere), the metres per vision unit s, and optionally
    the accelerometer bias (3). */
struct Layout {
    int keyframes, gravityParams;
    bool accBias;
    int gravity() const { return 3 * keyframes; }
    int scale() const { return gravity() + gravityParams; }
    int bias() const { return scale() + 1; }
    int size() const { return bias() + (accBias ? 3 : 0); }
};

struct LinearSolution {
    VectorXd x;
    MatrixXd covariance;
    double chi2 = 0;
    int dof = 0;
    double conditionReciprocal = 0;
};

/** Builds the whitened rows of the position and velocity constraints between consecutive keyframes (and the
    bias prior) and solves them by least squares on the column-scaled normal equations. */
LinearSolution solveAlignment(const std::vector<ViKeyframe>& kf, const std::vector<Matrix3d>& R,
                              const std::vector<Preintegration>& pre, const Layout& L, const Vector3d& g0,
                              const MatrixXd& B, double metresPerUnit, const VisualInertialInitializerOptions& o) {
    const int intervals = (int)kf.size() - 1;
    const int rows = 6 * intervals + (L.accBias ? 3 : 0);
    MatrixXd A = MatrixXd::Zero(rows, L.size());
    VectorXd b = VectorXd::Zero(rows);
    const Vector3d t_BC = toEigen(o.t_BC);
    const double sigmaA = o.noise.accNoise, sigmaRot = o.visionRotationSigma;
    const double sigmaP = std::isfinite(metresPerUnit) ? metresPerUnit * o.visionPositionSigma : 0.0;
    for (int k = 0; k < intervals; ++k) {
        const Preintegration& p = pre[k];
        const double dt = p.dt;
        const int r = 6 * k;
        const double wPos = 1.0 / std::sqrt(sigmaA * sigmaA * dt * dt * dt / 3 + 2 * sigmaP * sigmaP +
                                            std::pow(sigmaRot * p.alpha.norm(), 2) + 1e-12);
        const double wVel = 1.0 / std::sqrt(sigmaA * sigmaA * dt + std::pow(sigmaRot * p.beta.norm(), 2) + 1e-12);
        const Vector3d dp = toEigen(kf[k + 1].p_VC - kf[k].p_VC);
        A.block<3, 1>(r, L.scale()) = wPos * dp;
        A.block<3, 3>(r, 3 * k) = -wPos * dt * Matrix3d::Identity();
        A.block(r, L.gravity(), 3, L.gravityParams) = -wPos * 0.5 * dt * dt * B;
        b.segment<3>(r) = wPos * (R[k] * p.alpha + (R[k + 1] - R[k]) * t_BC + 0.5 * dt * dt * g0);
        A.block<3, 3>(r + 3, 3 * (k + 1)) = wVel * Matrix3d::Identity();
        A.block<3, 3>(r + 3, 3 * k) = -wVel * Matrix3d::Identity();
        A.block(r + 3, L.gravity(), 3, L.gravityParams) = -wVel * dt * B;
        b.segment<3>(r + 3) = wVel * (R[k] * p.beta + dt * g0);
        if (L.accBias) {
            A.block<3, 3>(r, L.bias()) = -wPos * R[k] * p.dAlphaDba;
            A.block<3, 3>(r + 3, L.bias()) = -wVel * R[k] * p.dBetaDba;
        }
    }
    if (L.accBias) A.block<3, 3>(6 * intervals, L.bias()) = Matrix3d::Identity() / o.accBiasPriorSigma;
    // Column scaling makes the condition number a property of the geometry, not of the units.
    VectorXd scaleOf(L.size());
    for (int c = 0; c < L.size(); ++c) {
        const double n = A.col(c).norm();
        scaleOf[c] = n > 0 ? 1.0 / n : 1.0;
    }
    const MatrixXd As = A * scaleOf.asDiagonal();
    const MatrixXd N = As.transpose() * As;
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(N);
    const VectorXd ev = eig.eigenvalues();
    LinearSolution s;
    s.conditionReciprocal = ev[ev.size() - 1] > 0 ? std::sqrt(std::max(ev[0], 0.0) / ev[ev.size() - 1]) : 0.0;
    const VectorXd inverseEv = ev.unaryExpr([](double e) { return e > 1e-300 ? 1.0 / e : 0.0; });
    const MatrixXd Ninv = eig.eigenvectors() * inverseEv.asDiagonal() * eig.eigenvectors().transpose();
    s.x = scaleOf.asDiagonal() * (Ninv * (As.transpose() * b));
    s.covariance = scaleOf.asDiagonal() * Ninv * scaleOf.asDiagonal();
    s.chi2 = (A * s.x - b).squaredNorm();
    s.dof = std::max(1, rows - L.size());
    return s;
}

/** Two unit vectors orthogonal to the unit vector n (the gravity direction's tangent plane). */
MatrixXd tangentBasis(const Vector3d& n) {
    const Vector3d helper = std::abs(n.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    const Vector3d b1 = n.cross(helper).normalized();
    MatrixXd B(3, 2);
    B.col(0) = b1;
    B.col(1) = n.cross(b1);
    return B;
}

void checkInputs(const std::vector<ViKeyframe>& keyframes, const std::vector<omnidata::ImuSample>& imu) {
    if (keyframes.size() < 3)
        CV_Error_(Error::StsBadArg, ("alignVisualInertial: keyframes needs at least 3, got %d", (int)keyframes.size()));
    for (size_t k = 0; k < keyframes.size(); ++k) {
        const ViKeyframe& f = keyframes[k];
        const bool finite = std::isfinite(f.t) && detail::isFinite(f.p_VC) && cv::checkRange(Mat(f.R_VC));
        if (!finite) CV_Error_(Error::StsBadArg, ("alignVisualInertial: keyframes[%d] is not finite", (int)k));
        if (k > 0 && !(f.t > keyframes[k - 1].t))
            CV_Error_(Error::StsBadArg,
                      ("alignVisualInertial: keyframes[%d].t = %.6f does not increase (previous %.6f)", (int)k, f.t,
                       keyframes[k - 1].t));
    }
    if (imu.empty()) CV_Error(Error::StsBadArg, "alignVisualInertial: imu is empty");
    for (size_t i = 0; i < imu.size(); ++i) {
        const omnidata::ImuSample& s = imu[i];
        if (!std::isfinite(s.t) || !detail::isFinite(s.gyro) || !detail::isFinite(s.acc))
            CV_Error_(Error::StsBadArg, ("alignVisualInertial: imu[%d] is not finite", (int)i));
        if (i > 0 && !(s.t > imu[i - 1].t))
            CV_Error_(Error::StsBadArg, ("alignVisualInertial: imu[%d].t = %.6f does not increase", (int)i, s.t));
    }
    if (imu.front().t > keyframes.front().t + 1e-9 || imu.back().t < keyframes.back().t - 1e-9)
        CV_Error_(Error::StsBadArg, ("alignVisualInertial: imu spans [%.6f, %.6f], not the keyframes' [%.6f, %.6f]",
                                     imu.front().t, imu.back().t, keyframes.front().t, keyframes.back().t));
}

ViAlignment notYet(ViAlignment a, const std::string& reason) {
    a.status = ViAlignmentStatus::NOT_YET;
    a.reason = reason;
    return a;
}

std::vector<Preintegration> preintegrateAll(const std::vector<omnidata::ImuSample>& imu,
                                            const std::vector<ViKeyframe>& kf, const Vector3d& bg) {
    std::vector<Preintegration> pre;
    for (size_t k = 0; k + 1 < kf.size(); ++k)
        pre.push_back(preintegrate(imu, kf[k].t, kf[k + 1].t, bg, Vector3d::Zero()));
    return pre;
}

}  // namespace

void VisualInertialInitializerOptions::validate() const {
    ImuEkfOptions imuPart;  // the same rules for the noise, the rig and gravity as the EKF's
    imuPart.noise = noise;
    imuPart.R_BC = R_BC;
    imuPart.t_BC = t_BC;
    imuPart.gravity = gravity;
    imuPart.validate();
    const detail::OptionCheck check("VisualInertialInitializerOptions");
    check.positive("minDuration", minDuration);
    check(minKeyframes >= 4, "minKeyframes", minKeyframes, ">= 4");
    check(std::isfinite(visionPositionSigma) && visionPositionSigma >= 0, "visionPositionSigma", visionPositionSigma,
          ">= 0");
    check.positive("visionRotationSigma", visionRotationSigma);
    check.positive("accBiasPriorSigma", accBiasPriorSigma);
    check.positive("maxScaleSigma", maxScaleSigma);
    check.positive("maxGravityError", maxGravityError);
    check(std::isfinite(minConditionReciprocal) && minConditionReciprocal >= 0, "minConditionReciprocal",
          minConditionReciprocal, ">= 0");
    check(refineIterations >= 1 && refineIterations <= 100, "refineIterations", refineIterations, "in [1, 100]");
}

ViAlignment alignVisualInertial(const std::vector<ViKeyframe>& keyframes, const std::vector<omnidata::ImuSample>& imu,
                                const VisualInertialInitializerOptions& o) {
    o.validate();
    checkInputs(keyframes, imu);
    ViAlignment a;
    const int n = (int)keyframes.size();
    const double duration = keyframes.back().t - keyframes.front().t;
    const std::vector<Matrix3d> R = bodyRotations(keyframes, toEigen(o.R_BC));

    // (a) gyro bias from the relative rotations.
    Matrix3d gyroInformation;
    const Vector3d bg = estimateGyroBias(imu, keyframes, R, gyroInformation);
    const double rotationSigma2 = 2 * o.visionRotationSigma * o.visionRotationSigma;
    const Vector3d bgVariance = (gyroInformation.inverse() * rotationSigma2).diagonal();
    a.gyroBias = toCv(bg);
    a.gyroBiasSigma = toCv(bgVariance.cwiseMax(0).cwiseSqrt());

    // (b) the accelerometer between consecutive keyframes with that bias.
    const std::vector<Preintegration> pre = preintegrateAll(imu, keyframes, bg);

    // (c) first pass: velocities, unconstrained gravity and scale, accelerometer bias held at 0.
    const Layout free{n, 3, false};
    LinearSolution s = solveAlignment(keyframes, R, pre, free, Vector3d::Zero(), Matrix3d::Identity(),
                                      std::numeric_limits<double>::quiet_NaN(), o);
    a.conditionReciprocal = s.conditionReciprocal;
    Vector3d g = s.x.segment<3>(free.gravity());
    double metresPerUnit = s.x[free.scale()];
    a.gravity = toCv(g);
    a.scale = 1.0 / metresPerUnit;
    if (n < o.minKeyframes || duration < o.minDuration)
        return notYet(a, format("window of %d keyframes over %.2f s (needs %d over %.2f s)", n, duration,
                                o.minKeyframes, o.minDuration));
    if (!(s.conditionReciprocal >= o.minConditionReciprocal))
        return notYet(a, format("degenerate motion: reciprocal condition %.3g < %.3g", s.conditionReciprocal,
                                o.minConditionReciprocal));
    if (!(metresPerUnit > 0)) return notYet(a, format("scale not positive (%.3g m per unit)", metresPerUnit));
    if (!(std::abs(g.norm() - o.gravity) <= o.maxGravityError * o.gravity))
        return notYet(a, format("gravity norm %.3f m/s^2, expected %.3f", g.norm(), o.gravity));

    // Refinement: gravity on its sphere (2 tangent parameters), with the accelerometer bias if estimated.
    const Layout sphere{n, 2, o.estimateAccBias};
    for (int iteration = 0; iteration < o.refineIterations; ++iteration) {
        const Vector3d g0 = g.normalized() * o.gravity;
        const MatrixXd B = tangentBasis(g.normalized());
        s = solveAlignment(keyframes, R, pre, sphere, g0, B, metresPerUnit, o);
        g = (g0 + B * s.x.segment<2>(sphere.gravity())).normalized() * o.gravity;
        metresPerUnit = s.x[sphere.scale()];
        if (!(metresPerUnit > 0))
            return notYet(a, format("refined scale not positive (%.3g m per unit)", metresPerUnit));
    }
    // (d) covariance, inflated when the residuals are larger than the noise model says.
    a.normalizedResidual = s.chi2 / s.dof;
    const MatrixXd P = s.covariance * std::max(1.0, a.normalizedResidual);
    a.scale = 1.0 / metresPerUnit;
    a.scaleSigma = std::sqrt(P(sphere.scale(), sphere.scale())) / metresPerUnit;
    a.gravity = toCv(g);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> gEig(P.block<2, 2>(sphere.gravity(), sphere.gravity()));
    a.gravitySigma = std::sqrt(std::max(gEig.eigenvalues()[1], 0.0)) / o.gravity;
    a.velocities.resize(n);
    for (int k = 0; k < n; ++k) a.velocities[k] = toCv(s.x.segment<3>(3 * k));
    cv::eigen2cv(Matrix3d(P.block<3, 3>(3 * (n - 1), 3 * (n - 1))), a.lastVelocityCovariance);
    if (sphere.accBias) {
        a.accBias = toCv(s.x.segment<3>(sphere.bias()));
        a.accBiasSigma = toCv(P.block<3, 3>(sphere.bias(), sphere.bias()).diagonal().cwiseSqrt());
    } else {
        a.accBiasSigma = Vec3d::all(0);
    }
    if (!(a.scaleSigma <= o.maxScaleSigma))
        return notYet(a, format("scale sigma %.2f %% > %.2f %%", 100 * a.scaleSigma, 100 * o.maxScaleSigma));
    a.status = ViAlignmentStatus::OK;
    a.reason.clear();
    return a;
}

VisualInertialInitializer::VisualInertialInitializer(const VisualInertialInitializerOptions& options,
                                                     double keyframeInterval)
    : options_(options), keyframeInterval_(keyframeInterval) {
    options_.validate();
    if (!(keyframeInterval >= 0 && std::isfinite(keyframeInterval)))
        CV_Error_(Error::StsBadArg,
                  ("VisualInertialInitializer: keyframeInterval must be >= 0, got %g", keyframeInterval));
}

void VisualInertialInitializer::addImu(const omnidata::ImuSample& sample) {
    if (!imu_.empty() && !(sample.t > imu_.back().t)) return;
    if (!std::isfinite(sample.t) || !detail::isFinite(sample.gyro) || !detail::isFinite(sample.acc)) return;
    imu_.push_back(sample);
}

bool VisualInertialInitializer::addKeyframe(const ViKeyframe& keyframe) {
    if (imu_.empty() || keyframe.t < imu_.front().t || keyframe.t > imu_.back().t) return false;
    if (!keyframes_.empty() &&
        !(keyframe.t >= keyframes_.back().t + keyframeInterval_ && keyframe.t > keyframes_.back().t))
        return false;
    keyframes_.push_back(keyframe);
    return true;
}

double VisualInertialInitializer::duration() const {
    return keyframes_.size() < 2 ? 0.0 : keyframes_.back().t - keyframes_.front().t;
}

ViAlignment VisualInertialInitializer::tryAlign() const {
    if ((int)keyframes_.size() < std::max(3, options_.minKeyframes)) {
        ViAlignment a;
        a.reason = format("%d keyframes (needs %d)", (int)keyframes_.size(), options_.minKeyframes);
        return a;
    }
    return alignVisualInertial(keyframes_, imu_, options_);
}

void VisualInertialInitializer::clear() {
    keyframes_.clear();
    imu_.clear();
}

}  // namespace omnivio
}  // namespace cv
