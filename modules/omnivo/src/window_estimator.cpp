// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Joint motion and depth estimation over the last L frames (thesis 2.2.3, the N + 6 problem) with Ceres.
#include "precomp.hpp"
#include "opencv2/omnivo/window_estimator.hpp"
#include "window_residuals.hpp"

#include <Eigen/Cholesky>
#include <opencv2/core/eigen.hpp>

namespace cv {
namespace omnivo {

MotionMethod parseMotionMethod(const std::string& name) {
    if (name == "inverse") return MotionMethod::INVERSE;
    if (name == "forward") return MotionMethod::FORWARD;
    CV_Error_(Error::StsBadArg, ("method must be inverse or forward, got '%s'", name.c_str()));
}

std::string motionMethodName(MotionMethod method) {
    return method == MotionMethod::INVERSE ? "inverse" : "forward";
}

void WindowEstimatorOptions::validate() const {
    if (method != MotionMethod::INVERSE && method != MotionMethod::FORWARD)
        CV_Error(Error::StsBadArg, "WindowEstimatorOptions: method is not INVERSE or FORWARD");
    if (windowLength < 2 || windowLength > kMaxWindow)
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: windowLength must be in [2, %d], got %d", kMaxWindow,
                                     windowLength));
    if (minObservations < 2 || minObservations > windowLength)
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: minObservations must be in [2, windowLength], got %d",
                                     minObservations));
    if (!(pixelSigma > 0) || !std::isfinite(pixelSigma))
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: pixelSigma must be > 0, got %g", pixelSigma));
    if (!(huberPx > 0) || !std::isfinite(huberPx))
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: huberPx must be > 0, got %g", huberPx));
    if (!(outlierPx > 0) || !std::isfinite(outlierPx))
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: outlierPx must be > 0, got %g", outlierPx));
    if (maxIterations < 1 || maxIterations > 100)
        CV_Error_(Error::StsBadArg, ("WindowEstimatorOptions: maxIterations must be in [1, 100], got %d",
                                     maxIterations));
}

/** Cost-function pools and parameter storage, kept between frames so a solve does not allocate per feature. */
struct WindowEstimator::Impl {
    explicit Impl(const CameraModel& camera) : camera(camera) {}
    const CameraModel& camera;
    detail::PoseManifold manifold;
    std::vector<std::unique_ptr<detail::ReprojectionResidual>> reprojection;
    std::vector<std::unique_ptr<detail::BearingResidual>> bearing;
    std::vector<std::unique_ptr<detail::DepthReprojectionResidual>> depthReprojection;
    std::vector<std::unique_ptr<detail::DepthBearingResidual>> depthBearing;
    std::vector<double> poses;   // 7 per frame
    std::vector<double> anchors; // 7 per feature: the pose of an anchor frame that has left the window
    double* anchorPose(const WindowFeature& f, size_t j) {
        if (f.obs[0].frame != WindowFeature::kAnchorOutside) return &poses[7 * f.obs[0].frame];
        detail::packPose(f.anchorFrame.R, f.anchorFrame.c, &anchors[7 * j]);
        return &anchors[7 * j];
    }
    std::vector<double> rho;     // one per feature (a copy the solver may change)
    std::vector<int> used;       // feature indices in the problem
    Eigen::MatrixXd information; // of the free poses, depths eliminated
    Eigen::VectorXd coupling;    // pose-depth block of one feature

    /** Cost function k of the pool (anchor pose, observing pose, inverse depth), set up for observation `obs` of
        feature f (sigma in px or rad). */
    ceres::CostFunction* observationCost(MotionMethod method, size_t k, const WindowFeature& f, int obs, double sigma) {
        if (method == MotionMethod::INVERSE) {
            detail::ReprojectionResidual& c = pooled(reprojection, k);
            c.setBearing(f.obs[0].bearing);
            c.set(f.obs[obs].pixel, sigma);
            return &c;
        }
        detail::BearingResidual& c = pooled(bearing, k);
        c.setBearing(f.obs[0].bearing);
        c.set(f.obs[obs].bearing, sigma);
        return &c;
    }

    /** Cost function k of the depth-only pool for an observation whose anchor and observing poses stay fixed. */
    ceres::CostFunction* depthOnlyCost(MotionMethod method, size_t k, const WindowFeature& f, int obs, double sigma,
                                       const double* anchorPose, const double* obsPose) {
        if (method == MotionMethod::INVERSE) {
            detail::DepthReprojectionResidual& c = pooled(depthReprojection, k);
            c.setPoses(anchorPose, obsPose, f.obs[0].bearing);
            c.set(f.obs[obs].pixel, sigma);
            return &c;
        }
        detail::DepthBearingResidual& c = pooled(depthBearing, k);
        c.setPoses(anchorPose, obsPose, f.obs[0].bearing);
        c.set(f.obs[obs].bearing, sigma);
        return &c;
    }

    template <class Cost>
    Cost& pooled(std::vector<std::unique_ptr<Cost>>& pool, size_t k) {
        while (pool.size() <= k) pool.emplace_back(makeCost<Cost>());
        return *pool[k];
    }
    template <class Cost>
    Cost* makeCost() { return makeCostFor<Cost>(std::integral_constant<bool, Cost::kRows == 2>()); }
    template <class Cost>
    Cost* makeCostFor(std::true_type) { return new Cost(camera); }   // pixel residuals project through the camera
    template <class Cost>
    Cost* makeCostFor(std::false_type) { return new Cost(); }
};

WindowEstimator::WindowEstimator(const CameraModel& camera, const WindowEstimatorOptions& options)
    : camera_(camera), options_(options), impl_(new Impl(camera)) {
    options_.validate();
    // Angle between neighbouring pixels half-way between the centre and the border of the image.
    const Size s = camera.imageSize();
    Point2d a(0.5 * s.width, 0.25 * s.height), b(a.x + 1, a.y);
    Vec3d ba, bb;
    if (camera.unproject(a, ba) && camera.unproject(b, bb)) radPerPx_ = std::acos(std::min(1.0, ba.dot(bb)));
    if (!(radPerPx_ > 0)) radPerPx_ = 1.0 / std::max(1, s.width);
}

WindowEstimator::~WindowEstimator() = default;

WindowSolution WindowEstimator::solve(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features) {
    return run(frames, features, true);
}

WindowSolution WindowEstimator::solvePose(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features) {
    return run(frames, features, false);
}

namespace {

void checkWindow(const std::vector<WindowFrame>& frames, const std::vector<WindowFeature>& features, int maxLength) {
    if (frames.size() < 2 || (int)frames.size() > maxLength)
        CV_Error_(Error::StsBadArg, ("WindowEstimator: frames.size() must be in [2, windowLength=%d], got %zu",
                                     maxLength, frames.size()));
    for (const WindowFeature& f : features) {
        if (f.count < 0 || f.count > kMaxWindow)
            CV_Error_(Error::StsBadArg, ("WindowEstimator: feature %lld has count %d", (long long)f.id, f.count));
        for (int k = 0; k < f.count; ++k)
            if ((f.obs[k].frame < 0 && !(k == 0 && f.obs[0].frame == WindowFeature::kAnchorOutside)) ||
                f.obs[k].frame >= (int)frames.size() || (k > 0 && f.obs[k].frame <= f.obs[k - 1].frame))
                CV_Error_(Error::StsBadArg, ("WindowEstimator: feature %lld observation %d has frame index %d "
                                             "(must increase and be < %zu)", (long long)f.id, k, f.obs[k].frame,
                                             frames.size()));
    }
}

/** Whether a feature takes part: triangulated, seen often enough, seen in the last frame. */
bool usable(const WindowFeature& f, int last, int minObservations) {
    return !f.outlier && f.inverseDepth > 0 && f.count >= minObservations && f.obs[f.count - 1].frame == last &&
           f.obs[0].frame < last;
}

}  // namespace

double WindowEstimator::pixelError(const std::vector<WindowFrame>& frames, const WindowFeature& f, int k) const {
    CV_Assert(k >= 0 && k < f.count && f.obs[k].frame < (int)frames.size() && f.obs[0].frame < (int)frames.size());
    const WindowFrame& fa = anchorFrameOf(frames, f);
    const WindowFrame& fo = frames[f.obs[k].frame];
    Eigen::Matrix3d Ra, Ro;
    cv2eigen(fa.R, Ra);
    cv2eigen(fo.R, Ro);
    detail::ScaledPoint sp;
    const Vec3d& b = f.obs[0].bearing;
    sp.compute(Ra, Eigen::Vector3d(fa.c[0], fa.c[1], fa.c[2]), Ro, Eigen::Vector3d(fo.c[0], fo.c[1], fo.c[2]),
               f.inverseDepth, Eigen::Vector3d(b[0], b[1], b[2]));
    Point2d uv;
    if (!camera_.project(Vec3d(sp.p.x(), sp.p.y(), sp.p.z()), uv)) return std::numeric_limits<double>::infinity();
    const double dx = uv.x - f.obs[k].pixel.x, dy = uv.y - f.obs[k].pixel.y;
    return std::sqrt(dx * dx + dy * dy);
}

WindowSolution WindowEstimator::run(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features,
                                    bool freeDepths) {
    checkWindow(frames, features, options_.windowLength);
    Impl& m = *impl_;
    const int last = (int)frames.size() - 1;
    m.poses.resize(7 * frames.size());
    for (size_t i = 0; i < frames.size(); ++i) detail::packPose(frames[i].R, frames[i].c, &m.poses[7 * i]);
    m.rho.resize(features.size());
    m.anchors.resize(7 * features.size());
    m.used.clear();

    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.enable_fast_removal = false;
    ceres::Problem problem(po);
    const bool inverse = options_.method == MotionMethod::INVERSE;
    const double sigma = inverse ? options_.pixelSigma : options_.pixelSigma * radPerPx_;
    ceres::HuberLoss loss(options_.huberPx / options_.pixelSigma);  // residuals are already divided by sigma

    // Free poses: the last one (thesis), or all but the two oldest (they fix position, rotation and scale).
    const int firstFree = (options_.refineWindowPoses && freeDepths && last >= 2) ? 2 : last;
    WindowSolution sol;
    size_t poseIndex = 0, depthIndex = 0;  // cost functions used from each pool
    double sumSq0 = 0;
    for (size_t j = 0; j < features.size(); ++j) {
        WindowFeature& f = features[j];
        if (!usable(f, last, options_.minObservations)) continue;
        m.rho[j] = f.inverseDepth;
        // Skip a feature whose current prediction does not project (behind the mirror): the solver could not start.
        bool projects = true;
        double featureSq = 0;
        for (int k = 1; k < f.count && projects; ++k) {
            const double e = pixelError(frames, f, k);
            projects = std::isfinite(e);
            featureSq += e * e;
        }
        if (!projects) continue;
        sumSq0 += featureSq;
        double* anchor = m.anchorPose(f, j);
        for (int k = 1; k < f.count; ++k) {
            double* obs = &m.poses[7 * f.obs[k].frame];
            if (f.obs[0].frame < firstFree && f.obs[k].frame < firstFree) {
                problem.AddResidualBlock(m.depthOnlyCost(options_.method, depthIndex++, f, k, sigma, anchor, obs), &loss,
                                         &m.rho[j]);
            } else {
                problem.AddResidualBlock(m.observationCost(options_.method, poseIndex++, f, k, sigma), &loss, anchor,
                                         obs, &m.rho[j]);
            }
        }
        if (f.obs[0].frame == WindowFeature::kAnchorOutside && problem.HasParameterBlock(anchor)) {
            problem.SetManifold(anchor, &m.manifold);
            problem.SetParameterBlockConstant(anchor);
        }
        problem.SetParameterLowerBound(&m.rho[j], 0, 1e-6);
        if (!freeDepths) problem.SetParameterBlockConstant(&m.rho[j]);
        m.used.push_back((int)j);
    }
    sol.features = (int)m.used.size();
    sol.residuals = (int)(poseIndex + depthIndex);
    if (sol.features < 6) return sol;  // fewer constraints than a pose needs, with margin

    for (int i = 0; i <= last; ++i) {
        double* x = &m.poses[7 * i];
        if (!problem.HasParameterBlock(x)) continue;
        problem.SetManifold(x, &m.manifold);
        if (i < firstFree) problem.SetParameterBlockConstant(x);
    }
    if (!problem.HasParameterBlock(&m.poses[7 * last])) return sol;

    ceres::Solver::Options so;
    so.linear_solver_type = freeDepths ? ceres::DENSE_SCHUR : ceres::DENSE_QR;
    so.max_num_iterations = options_.maxIterations;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.function_tolerance = 1e-5;
    so.gradient_tolerance = 1e-8;
    so.parameter_tolerance = 1e-7;
    if (freeDepths) {
        // Eliminate the depths first (Schur complement onto the 6-DoF pose).
        auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
        for (int j : m.used) ordering->AddElementToGroup(&m.rho[j], 0);
        for (int i = firstFree; i <= last; ++i)
            if (problem.HasParameterBlock(&m.poses[7 * i])) ordering->AddElementToGroup(&m.poses[7 * i], 1);
        so.linear_solver_ordering = ordering;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    sol.iterations = (int)summary.iterations.size();
    if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost)) return sol;

    for (int i = firstFree; i <= last; ++i) detail::unpackPose(&m.poses[7 * i], frames[i].R, frames[i].c);
    for (int j : m.used) features[j].inverseDepth = m.rho[j];

    // Outlier test, RMS and covariance: Gauss-Newton information of the inliers over the free poses with the depths
    // eliminated (Schur complement); the covariance of the current pose is the last 6x6 block of its inverse.
    const int nFree = last - firstFree + 1;
    Eigen::MatrixXd& H = m.information;
    H.setZero(6 * nFree, 6 * nFree);
    Eigen::VectorXd& hpj = m.coupling;
    hpj.resize(6 * nFree);
    double sumSq = 0;
    int inlierObs = 0;
    for (int j : m.used) {
        WindowFeature& f = features[j];
        double worst = 0, featureSq = 0;
        for (int k = 1; k < f.count; ++k) {
            const double e = pixelError(frames, f, k);
            worst = std::max(worst, e);
            featureSq += e * e;
        }
        sumSq += featureSq;
        if (!(worst <= options_.outlierPx)) {
            f.outlier = true;
            ++sol.outliers;
            continue;
        }
        hpj.setZero();
        double hjj = 0;
        const int anchorFree = f.obs[0].frame - firstFree;
        for (int k = 1; k < f.count; ++k) {
            const int obsFree = f.obs[k].frame - firstFree;
            const double* params[3] = {m.anchorPose(f, j), &m.poses[7 * f.obs[k].frame], &m.rho[j]};
            double r[3], Janchor[3 * 7], Jobs[3 * 7], Jrho[3];
            double* J[3] = {anchorFree >= 0 ? Janchor : nullptr, obsFree >= 0 ? Jobs : nullptr, Jrho};
            ceres::CostFunction* cf = m.observationCost(options_.method, 0, f, k, sigma);
            if (!cf->Evaluate(params, r, J)) continue;
            const int rows = inverse ? 2 : 3;
            ++inlierObs;
            for (int a = 0; a < rows; ++a) {
                hjj += Jrho[a] * Jrho[a];
                Eigen::Matrix<double, 6, 1> ja = Eigen::Matrix<double, 6, 1>::Zero(), jo = ja;
                if (J[0]) ja = Eigen::Map<const Eigen::Matrix<double, 1, 7>>(Janchor + 7 * a).leftCols<6>().transpose();
                if (J[1]) jo = Eigen::Map<const Eigen::Matrix<double, 1, 7>>(Jobs + 7 * a).leftCols<6>().transpose();
                if (J[0]) {
                    H.block<6, 6>(6 * anchorFree, 6 * anchorFree) += ja * ja.transpose();
                    hpj.segment<6>(6 * anchorFree) += ja * Jrho[a];
                }
                if (J[1]) {
                    H.block<6, 6>(6 * obsFree, 6 * obsFree) += jo * jo.transpose();
                    hpj.segment<6>(6 * obsFree) += jo * Jrho[a];
                }
                if (J[0] && J[1]) {
                    H.block<6, 6>(6 * anchorFree, 6 * obsFree) += ja * jo.transpose();
                    H.block<6, 6>(6 * obsFree, 6 * anchorFree) += jo * ja.transpose();
                }
            }
        }
        if (freeDepths && hjj > 1e-12) H -= hpj * hpj.transpose() / hjj;
    }
    sol.initialRmsPx = std::sqrt(sumSq0 / std::max(1, sol.residuals));
    sol.finalRmsPx = std::sqrt(sumSq / std::max(1, sol.residuals));
    for (int i = firstFree; i <= last; ++i)  // a free pose no residual touched is decoupled
        if (!problem.HasParameterBlock(&m.poses[7 * i]))
            H.block<6, 6>(6 * (i - firstFree), 6 * (i - firstFree)).setIdentity();
    Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
    if (inlierObs < 6 || ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return sol;
    const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(6 * nFree, 6 * nFree));
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) sol.covariance(a, b) = cov(6 * (nFree - 1) + a, 6 * (nFree - 1) + b);
    sol.success = true;
    return sol;
}

}  // namespace omnivo
}  // namespace cv
