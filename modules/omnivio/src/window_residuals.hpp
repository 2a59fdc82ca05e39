// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Ceres residuals of the window estimator (thesis 2.2.3) with analytic Jacobians. Internal header, also
// compiled into the tests that check the Jacobians against numeric derivatives.
#ifndef OPENCV_OMNIVIO_WINDOW_RESIDUALS_HPP
#define OPENCV_OMNIVIO_WINDOW_RESIDUALS_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include "so3.hpp"
#include <ceres/ceres.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace cv {
namespace omnivio {
namespace detail {

/** Pose parameter block: [qx qy qz qw cx cy cz], camera-to-world rotation and camera centre. */
typedef Eigen::Map<const Eigen::Quaterniond> ConstQuatMap;
typedef Eigen::Map<const Eigen::Vector3d> ConstVecMap;

/** Right-perturbed pose manifold: q <- q Exp(dtheta), c <- c + dc. The residuals return their Jacobians on the
    tangent directly in the first six ambient columns (the seventh is zero), so PlusJacobian is [I6; 0]. */
class PoseManifold : public ceres::Manifold {
public:
    int AmbientSize() const override { return 7; }
    int TangentSize() const override { return 6; }
    bool Plus(const double* x, const double* delta, double* out) const override {
        Eigen::Map<Eigen::Quaterniond> q(out);
        q = (ConstQuatMap(x) * expQuat(ConstVecMap(delta))).normalized();
        for (int i = 0; i < 3; ++i) out[4 + i] = x[4 + i] + delta[3 + i];
        return true;
    }
    bool PlusJacobian(const double*, double* J) const override {
        Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> M(J);
        M.setZero();
        M.topRows<6>().setIdentity();
        return true;
    }
    bool Minus(const double* y, const double* x, double* delta) const override {
        const Eigen::Quaterniond dq = ConstQuatMap(x).conjugate() * ConstQuatMap(y);
        const Eigen::AngleAxisd aa(dq.normalized());
        Eigen::Map<Eigen::Vector3d> dtheta(delta);
        dtheta = aa.angle() * aa.axis();
        for (int i = 0; i < 3; ++i) delta[3 + i] = y[4 + i] - x[4 + i];
        return true;
    }
    bool MinusJacobian(const double*, double* J) const override {
        Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> M(J);
        M.setZero();
        M.leftCols<6>().setIdentity();
        return true;
    }
};

/** The point of a feature in the observing camera, scaled by its inverse depth rho:
    p = R_o^T (rho (c_a - c_o) + R_a b_a). Projection and normalisation are invariant to the positive scale,
    so points at infinity (rho -> 0) stay well defined. Jacobians on the right-perturbed tangents, computed only
    for the poses the solver frees (most observations in the window have both poses fixed). */
struct ScaledPoint {
    Eigen::Vector3d p, dRho;

    void compute(const Eigen::Matrix3d& Ra, const Eigen::Vector3d& ca, const Eigen::Matrix3d& Ro,
                 const Eigen::Vector3d& co, double inverseDepth, const Eigen::Vector3d& anchorBearing) {
        RoT_ = Ro.transpose();
        Ra_ = Ra;
        rho_ = inverseDepth;
        bearing_ = anchorBearing;
        dRho = RoT_ * (ca - co);
        p = rho_ * dRho + RoT_ * (Ra * anchorBearing);
    }
    /** The same from two pose blocks (quaternion x, y, z, w and position). */
    void compute(const double* anchor, const double* obs, double inverseDepth, const Eigen::Vector3d& anchorBearing) {
        compute(ConstQuatMap(anchor).toRotationMatrix(), ConstVecMap(anchor + 4), ConstQuatMap(obs).toRotationMatrix(),
                ConstVecMap(obs + 4), inverseDepth, anchorBearing);
    }
    void anchorJacobians(Eigen::Matrix3d& dRot, Eigen::Matrix3d& dPos) const {
        dRot = -RoT_ * Ra_ * skew(bearing_);
        dPos = rho_ * RoT_;
    }
    void observerJacobians(Eigen::Matrix3d& dRot, Eigen::Matrix3d& dPos) const {
        dRot = skew(p);
        dPos = -rho_ * RoT_;
    }

private:
    Eigen::Matrix3d RoT_, Ra_;
    Eigen::Vector3d bearing_;
    double rho_ = 0;
};

/** Writes d(residual)/d(pose) (rows x 7, the seventh column zero) from d(residual)/d(point) and the point's
    tangent Jacobians. */
template <int Rows>
void fillPoseJacobian(const Eigen::Matrix<double, Rows, 3>& dr_dp, const ScaledPoint& sp, bool anchor, double* out) {
    Eigen::Matrix3d dRot, dPos;
    if (anchor)
        sp.anchorJacobians(dRot, dPos);
    else
        sp.observerJacobians(dRot, dPos);
    Eigen::Map<Eigen::Matrix<double, Rows, 7, Eigen::RowMajor>> J(out);
    J.template leftCols<3>() = dr_dp * dRot;
    J.template middleCols<3>(3) = dr_dp * dPos;
    J.col(6).setZero();
}

/** Inverse estimation (thesis 2.2.3): image-space error of the predicted pixel, (pi(p) - u) / sigma. */
class PixelMeasurement {
public:
    static constexpr int kRows = 2;
    explicit PixelMeasurement(const CameraModel& camera) : camera_(camera) {}
    void set(const Point2f& pixel, double sigmaPx) {
        pixel_ = pixel;
        inv_ = 1.0 / sigmaPx;
    }
    /** Residual of the point p in the observing camera and, if dr is given, its derivative by p. */
    bool residual(const Eigen::Vector3d& p, double* r, Eigen::Matrix<double, 2, 3>* dr) const {
        Point2d uv;
        Matx23d Jp;
        if (!camera_.project(Vec3d(p.x(), p.y(), p.z()), uv, dr ? &Jp : nullptr)) return false;
        r[0] = (uv.x - pixel_.x) * inv_;
        r[1] = (uv.y - pixel_.y) * inv_;
        if (dr)
            *dr << Jp(0, 0) * inv_, Jp(0, 1) * inv_, Jp(0, 2) * inv_, Jp(1, 0) * inv_, Jp(1, 1) * inv_, Jp(1, 2) * inv_;
        return true;
    }

private:
    const CameraModel& camera_;
    Point2f pixel_;
    double inv_ = 1;
};

/** Forward estimation (thesis 2.2.3): world-space error divided by the depth. With the depth of the prediction
    d = |o - c| this is the difference of unit bearings, (p / |p| - b_o) / sigma (sigma in radians). */
class BearingMeasurement {
public:
    static constexpr int kRows = 3;
    void set(const Vec3d& observedBearing, double sigmaRad) {
        observed_ = Eigen::Vector3d(observedBearing[0], observedBearing[1], observedBearing[2]);
        inv_ = 1.0 / sigmaRad;
    }
    bool residual(const Eigen::Vector3d& p, double* r, Eigen::Matrix<double, 3, 3>* dr) const {
        const double n = p.norm();
        if (!(n > 1e-12)) return false;
        const Eigen::Vector3d u = p / n;
        Eigen::Map<Eigen::Vector3d> res(r);
        res = (u - observed_) * inv_;
        if (dr) *dr = (Eigen::Matrix3d::Identity() - u * u.transpose()) * (inv_ / n);
        return true;
    }

private:
    Eigen::Vector3d observed_;
    double inv_ = 1;
};

/** An observation of a feature in the window: the measurement M of the point ScaledPoint predicts from the
    anchor pose (7), the observing pose (7) and the inverse depth (1). */
template <class Measurement>
class ObservationResidual : public ceres::SizedCostFunction<Measurement::kRows, 7, 7, 1>, public Measurement {
public:
    static constexpr int kRows = Measurement::kRows;
    using Measurement::Measurement;
    void setBearing(const Vec3d& anchorBearing) {
        bearing_ = Eigen::Vector3d(anchorBearing[0], anchorBearing[1], anchorBearing[2]);
    }
    bool Evaluate(double const* const* x, double* r, double** J) const override {
        ScaledPoint sp;
        sp.compute(x[0], x[1], x[2][0], bearing_);
        Eigen::Matrix<double, kRows, 3> dr;
        if (!this->residual(sp.p, r, J ? &dr : nullptr)) return false;
        if (!J) return true;
        if (J[0]) fillPoseJacobian<kRows>(dr, sp, true, J[0]);
        if (J[1]) fillPoseJacobian<kRows>(dr, sp, false, J[1]);
        if (J[2]) {
            Eigen::Map<Eigen::Matrix<double, kRows, 1>> dRho(J[2]);
            dRho = dr * sp.dRho;
        }
        return true;
    }

private:
    Eigen::Vector3d bearing_;
};

/** The same observation when the solver keeps both poses fixed (most of the window: only the current pose is
    free in the thesis' N + 6 problem). The point is then affine in the inverse depth, p = rho a + b, with a and b
    computed once from the fixed poses, so an evaluation is a projection instead of two quaternion-to-matrix
    conversions and the pose algebra, and Ceres handles one parameter block instead of three. */
template <class Measurement>
class DepthOnlyResidual : public ceres::SizedCostFunction<Measurement::kRows, 1>, public Measurement {
public:
    static constexpr int kRows = Measurement::kRows;
    using Measurement::Measurement;
    void setPoses(const double* anchor, const double* obs, const Vec3d& anchorBearing) {
        ScaledPoint sp;
        sp.compute(anchor, obs, 0.0, Eigen::Vector3d(anchorBearing[0], anchorBearing[1], anchorBearing[2]));
        a_ = sp.dRho;
        b_ = sp.p;
    }
    bool Evaluate(double const* const* x, double* r, double** J) const override {
        Eigen::Matrix<double, kRows, 3> dr;
        if (!this->residual(x[0][0] * a_ + b_, r, J && J[0] ? &dr : nullptr)) return false;
        if (J && J[0]) {
            Eigen::Map<Eigen::Matrix<double, kRows, 1>> dRho(J[0]);
            dRho = dr * a_;
        }
        return true;
    }

private:
    Eigen::Vector3d a_, b_;
};

/** Ceres' HuberLoss folded into a residual, for blocks that hold several observations (Ceres applies a loss per
    block, the estimator wants it per observation). With s = |r|^2 and the threshold a (in sigma units), the Huber
    cost is rho(s) = s for s <= a^2 and 2 a sqrt(s) - a^2 beyond. Beyond a^2 the residual is scaled by
    sqrt(rho(s) / s), so |r'|^2 = rho(s) (the same cost), and the Jacobian by rho'(s) / sqrt(rho(s) / s), so
    J'^T r' = rho'(s) J^T r (the same gradient). Only the Gauss-Newton curvature of the observations beyond a^2
    differs from Ceres' own correction (by a factor in (1/2, 1]); the minimum is the same. */
inline void foldHuber(double a, int rows, double* r, double* J) {
    double s = 0;
    for (int i = 0; i < rows; ++i) s += r[i] * r[i];
    if (!(s > a * a)) return;
    const double root = std::sqrt(s), rhoValue = 2 * a * root - a * a, slope = a / root;
    const double rScale = std::sqrt(rhoValue / s), jScale = slope / rScale;
    for (int i = 0; i < rows; ++i) {
        r[i] *= rScale;
        if (J) J[i] *= jScale;
    }
}

/** All observations of one feature whose anchor and observing poses stay fixed, as one Ceres block in its inverse
    depth (the thesis' N + 6 problem: every observation but the current frame's). One block per feature instead
    of one per observation cuts Ceres' per-block work (evaluation set-up, checks, loss correction, Jacobian
    writes, problem construction) by the mean track length, and an evaluation reuses the point terms computed once
    from the fixed poses. The Huber loss is applied per observation inside (foldHuber). */
template <class Measurement>
class FixedPoseFeatureResidual : public ceres::CostFunction {
public:
    static constexpr int kRows = Measurement::kRows;
    typedef DepthOnlyResidual<Measurement> Term;
    /** Args construct the measurement (the camera for pixel residuals); kMaxTerms terms are allocated once. */
    template <class... Args>
    explicit FixedPoseFeatureResidual(int maxTerms, Args&&... args) {
        for (int k = 0; k < maxTerms; ++k) terms_.emplace_back(new Term(args...));
        mutable_parameter_block_sizes()->assign(1, 1);
        set_num_residuals(0);
    }
    /** Starts a new feature; huber is the loss threshold in sigma units (<= 0: no loss). */
    void reset(double huber) {
        used_ = 0;
        huber_ = huber;
        set_num_residuals(0);
    }
    /** Appends an observation; returns it so the caller sets its poses and measurement. */
    Term& add() {
        CV_Assert(used_ < (int)terms_.size());
        set_num_residuals(kRows * (used_ + 1));
        return *terms_[used_++];
    }
    int size() const { return used_; }
    const Term& term(int k) const { return *terms_[k]; }

    bool Evaluate(double const* const* x, double* r, double** J) const override {
        double* Jrho = (J && J[0]) ? J[0] : nullptr;
        for (int k = 0; k < used_; ++k) {
            double* Jk = Jrho ? Jrho + kRows * k : nullptr;
            double* JkArray[1] = {Jk};
            if (!terms_[k]->Evaluate(x, r + kRows * k, Jk ? JkArray : nullptr)) return false;
            if (huber_ > 0) foldHuber(huber_, kRows, r + kRows * k, Jk);
        }
        return true;
    }

private:
    std::vector<std::unique_ptr<Term>> terms_;
    int used_ = 0;
    double huber_ = 0;
};

typedef ObservationResidual<PixelMeasurement> ReprojectionResidual;
typedef ObservationResidual<BearingMeasurement> BearingResidual;
typedef DepthOnlyResidual<PixelMeasurement> DepthReprojectionResidual;
typedef DepthOnlyResidual<BearingMeasurement> DepthBearingResidual;
typedef FixedPoseFeatureResidual<PixelMeasurement> FixedPoseReprojectionResidual;
typedef FixedPoseFeatureResidual<BearingMeasurement> FixedPoseBearingResidual;

/** Pose block of a window frame. */
inline void packPose(const Matx33d& R, const Vec3d& c, double* x) {
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = R(i, j);
    Eigen::Map<Eigen::Quaterniond> q(x);
    q = Eigen::Quaterniond(M).normalized();
    for (int i = 0; i < 3; ++i) x[4 + i] = c[i];
}

inline void unpackPose(const double* x, Matx33d& R, Vec3d& c) {
    const Eigen::Matrix3d M = ConstQuatMap(x).normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = M(i, j);
    c = Vec3d(x[4], x[5], x[6]);
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

#endif
