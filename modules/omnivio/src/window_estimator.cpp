// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Joint motion and depth estimation over the last L frames (thesis 2.2.3, the N + 6 problem) with Ceres.
#include "precomp.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include "option_check.hpp"
#include "window_residuals.hpp"

#include <Eigen/Cholesky>
#include <opencv2/core/eigen.hpp>

namespace cv {
namespace omnivio {

MotionMethod parseMotionMethod(const std::string& name) {
    if (name == "inverse") return MotionMethod::INVERSE;
    if (name == "forward") return MotionMethod::FORWARD;
    CV_Error_(Error::StsBadArg, ("method must be inverse or forward, got '%s'", name.c_str()));
}

std::string motionMethodName(MotionMethod method) { return method == MotionMethod::INVERSE ? "inverse" : "forward"; }

void WindowEstimatorOptions::validate() const {
    const detail::OptionCheck check("WindowEstimatorOptions");
    check(method == MotionMethod::INVERSE || method == MotionMethod::FORWARD, "method", (int)method,
          "INVERSE or FORWARD");
    check(windowLength >= 2 && windowLength <= kMaxWindow, "windowLength", windowLength,
          format("in [2, %d]", kMaxWindow).c_str());
    check(minObservations >= 2 && minObservations <= windowLength, "minObservations", minObservations,
          "in [2, windowLength]");
    check.positive("pixelSigma", pixelSigma);
    check.positive("huberPx", huberPx);
    check.positive("outlierPx", outlierPx);
    check(
        anchorRay == AnchorRay::EXACT || anchorRay == AnchorRay::MEASURED_ON_REFINE || anchorRay == AnchorRay::MEASURED,
        "anchorRay", (int)anchorRay, "EXACT, MEASURED_ON_REFINE or MEASURED");
    check(refineIterations >= 0 && refineIterations <= 100, "refineIterations", refineIterations, "in [0, 100]");
    check(pointIterations >= 1 && pointIterations <= 20, "pointIterations", pointIterations, "in [1, 20]");
    check(maxIterations >= 1 && maxIterations <= 100, "maxIterations", maxIterations, "in [1, 100]");
}

/** Cost-function pools and parameter storage, kept between frames so a solve does not allocate per feature. */
struct WindowEstimator::Impl {
    explicit Impl(const CameraModel& camera) : camera(camera) {}
    const CameraModel& camera;
    detail::PoseManifold manifold;
    std::vector<std::unique_ptr<detail::ReprojectionResidual>> reprojection;
    std::vector<std::unique_ptr<detail::BearingResidual>> bearing;
    std::vector<std::unique_ptr<detail::FixedPoseReprojectionResidual>> fixedReprojection;
    std::vector<std::unique_ptr<detail::FixedPoseBearingResidual>> fixedBearing;
    std::vector<double> poses;    // 7 per frame
    std::vector<double> anchors;  // 7 per feature: the pose of an anchor frame that has left the window
    double* anchorPose(const WindowFeature& f, size_t j) {
        if (f.obs[0].frame != WindowFeature::kAnchorOutside) return &poses[7 * f.obs[0].frame];
        detail::packPose(f.anchorFrame.R, f.anchorFrame.c, &anchors[7 * j]);
        return &anchors[7 * j];
    }
    std::vector<double> rho;  // one per feature (a copy the solver may change)
    std::vector<int> used;    // feature indices in the problem
    /** The cost functions of a feature in the problem: its fixed-pose block (or nullptr) and its observations
        with a free pose, poseCount entries of the pose pool from poseBegin (observation numbers in poseObs). */
    struct FeatureCosts {
        double* anchor = nullptr;  // the anchor's pose block (a window frame's or the feature's kept one)
        ceres::CostFunction* fixed = nullptr;
        int fixedTerms = 0;
        size_t poseBegin = 0;
        int poseCount = 0;
        int poseObs[kMaxWindow];
    };
    /** One observation evaluated at the current parameters: residual (sigma units) and Jacobians. */
    struct Evaluated {
        int obs = 0;
        double r[3], Jrho[3], Janchor[3 * 7], Jobs[3 * 7];
        bool anchorFree = false, obsFree = false;
    };
    std::vector<FeatureCosts> costs;  // per entry of used
    Evaluated evaluated[kMaxWindow];
    int evaluatedCount = 0;
    Eigen::MatrixXd information;  // of the free poses, depths eliminated
    Eigen::VectorXd coupling;     // pose-depth block of one feature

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

    /** Cost function k of the fixed-pose pool: the observations of feature f whose anchor and observing poses are
        both fixed (frames before firstFree), as one block in its inverse depth; nullptr if it has none. */
    ceres::CostFunction* fixedPoseCost(MotionMethod method, size_t k, const WindowFeature& f, const double* anchor,
                                       int firstFree, double sigma, double huber) {
        if (method == MotionMethod::INVERSE)
            return fillFixedPose(
                pooled(fixedReprojection, k), f, anchor, firstFree, huber,
                [&](detail::DepthReprojectionResidual& t, int obs) { t.set(f.obs[obs].pixel, sigma); });
        return fillFixedPose(pooled(fixedBearing, k), f, anchor, firstFree, huber,
                             [&](detail::DepthBearingResidual& t, int obs) { t.set(f.obs[obs].bearing, sigma); });
    }

    template <class Fixed, class SetMeasurement>
    ceres::CostFunction* fillFixedPose(Fixed& c, const WindowFeature& f, const double* anchor, int firstFree,
                                       double huber, SetMeasurement&& setMeasurement) {
        c.reset(huber);
        if (f.obs[0].frame >= firstFree) return nullptr;  // (an anchor outside the window is fixed: frame -1)
        for (int k = 1; k < f.count && f.obs[k].frame < firstFree; ++k) {
            typename Fixed::Term& t = c.add();
            t.setPoses(anchor, &poses[7 * f.obs[k].frame], f.obs[0].bearing);
            setMeasurement(t, k);
        }
        return c.size() > 0 ? &c : nullptr;
    }

    /** Evaluates every observation of feature f (its costs c set up) at the current parameters into evaluated[],
        with the Jacobians of the free poses and the depth if jacobians. False if one does not evaluate (the point
        does not project). */
    bool evaluateFeature(MotionMethod method, const FeatureCosts& c, const WindowFeature& f, const double* rho,
                         int firstFree, bool jacobians) {
        evaluatedCount = 0;
        for (int t = 0; t < c.fixedTerms; ++t) {  // the fixed-pose terms are the observations 1..fixedTerms
            Evaluated& e = evaluated[evaluatedCount++];
            e.obs = 1 + t;
            e.anchorFree = e.obsFree = false;
            const double* x[1] = {rho};
            double* J[1] = {e.Jrho};
            const bool ok = method == MotionMethod::INVERSE
                                ? static_cast<detail::FixedPoseReprojectionResidual*>(c.fixed)->term(t).Evaluate(
                                      x, e.r, jacobians ? J : nullptr)
                                : static_cast<detail::FixedPoseBearingResidual*>(c.fixed)->term(t).Evaluate(
                                      x, e.r, jacobians ? J : nullptr);
            if (!ok) return false;
        }
        for (int q = 0; q < c.poseCount; ++q) {
            Evaluated& e = evaluated[evaluatedCount++];
            e.obs = c.poseObs[q];
            e.anchorFree = f.obs[0].frame >= firstFree;
            e.obsFree = f.obs[e.obs].frame >= firstFree;
            const double* x[3] = {c.anchor, &poses[7 * f.obs[e.obs].frame], rho};
            double* J[3] = {e.anchorFree ? e.Janchor : nullptr, e.obsFree ? e.Jobs : nullptr, e.Jrho};
            ceres::CostFunction* cf = method == MotionMethod::INVERSE
                                          ? static_cast<ceres::CostFunction*>(reprojection[c.poseBegin + q].get())
                                          : static_cast<ceres::CostFunction*>(bearing[c.poseBegin + q].get());
            if (!cf->Evaluate(x, e.r, jacobians ? J : nullptr)) return false;
        }
        return true;
    }

    template <class Cost>
    Cost& pooled(std::vector<std::unique_ptr<Cost>>& pool, size_t k) {
        while (pool.size() <= k) pool.emplace_back(makeCost<Cost>());
        return *pool[k];
    }
    template <class Cost>
    Cost* makeCost() {
        return makeCostFor<Cost>(std::integral_constant<bool, Cost::kRows == 2>());
    }
    template <class Cost>
    Cost* makeCostFor(std::true_type) {
        return makePixelCost((Cost*)nullptr);
    }  // pixel residuals need the camera
    template <class Cost>
    Cost* makeCostFor(std::false_type) {
        return makeBearingCost((Cost*)nullptr);
    }
    template <class Cost>
    Cost* makePixelCost(Cost*) {
        return new Cost(camera);
    }
    detail::FixedPoseReprojectionResidual* makePixelCost(detail::FixedPoseReprojectionResidual*) {
        return new detail::FixedPoseReprojectionResidual(kMaxWindow, camera);
    }
    template <class Cost>
    Cost* makeBearingCost(Cost*) {
        return new Cost();
    }
    detail::FixedPoseBearingResidual* makeBearingCost(detail::FixedPoseBearingResidual*) {
        return new detail::FixedPoseBearingResidual(kMaxWindow);
    }

    // The stages of WindowEstimator::run, in order (defined below).
    /** What the stages of one run share. */
    struct RunSetup {
        MotionMethod method;
        bool inverse, freeDepths;
        double sigma, huber;  // of an observation (px or rad); Huber threshold in sigma units
        int rows;             // residual rows per observation
        int last, firstFree;  // the current frame; the first frame with a free pose
    };
    void packWindow(const std::vector<WindowFrame>& frames, size_t featureCount);
    double observationError(const WindowEstimator& est, const std::vector<WindowFrame>& frames, const RunSetup& s,
                            const WindowFeature& f, const Evaluated& e) const;
    double addFeatures(const WindowEstimator& est, ceres::Problem& problem, ceres::LossFunction* loss,
                       const std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features, const RunSetup& s,
                       WindowSolution& sol);
    void setPoseBlocks(ceres::Problem& problem, const RunSetup& s);
    ceres::Solver::Summary solveProblem(ceres::Problem& problem, const WindowEstimatorOptions& o, const RunSetup& s);
    int addInformation(const WindowEstimator& est, const std::vector<WindowFrame>& frames,
                       std::vector<WindowFeature>& features, const RunSetup& s, WindowSolution& sol, double& sumSq);
    bool poseCovariance(const ceres::Problem& problem, const RunSetup& s, int inlierObs, WindowSolution& sol);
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
    return run(frames, features, true, options_.refineWindowPoses);
}

WindowSolution WindowEstimator::refine(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features) {
    return run(frames, features, true, true);
}

WindowSolution WindowEstimator::solvePose(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features) {
    return run(frames, features, false, false);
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
                                             "(must increase and be < %zu)",
                                             (long long)f.id, k, f.obs[k].frame, frames.size()));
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

namespace {

/** Two unit vectors orthogonal to the unit vector b (a basis of its tangent plane). */
void tangentBasis(const Vec3d& b, Vec3d& e1, Vec3d& e2) {
    const Vec3d a = std::abs(b[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    e1 = normalize(b.cross(a));
    e2 = b.cross(e1);
}

}  // namespace

void WindowEstimator::refineAnchoredPoint(const std::vector<WindowFrame>& frames, WindowFeature& f) const {
    // Unknowns x = (d1, d2, drho): the anchor ray b <- normalize(b + d1 e1 + d2 e2), rho <- rho + drho. In observing
    // camera o the point scaled by rho is p = rho R_o^T (c_a - c_o) + R_o^T R_a b (ScaledPoint), so
    // dp/d(d1, d2) = R_o^T R_a [e1 e2], dp/drho = R_o^T (c_a - c_o); in the anchor camera p = b.
    const WindowFrame& a = anchorFrameOf(frames, f);
    const double huber = options_.huberPx;
    for (int it = 0; it < options_.pointIterations; ++it) {
        const Vec3d b = f.obs[0].bearing;
        Vec3d e1, e2;
        tangentBasis(b, e1, e2);
        Matx33d H;
        Vec3d g;
        for (int k = 0; k < f.count; ++k) {
            Vec3d p, dRho;
            Matx33d M = Matx33d::eye();
            if (k > 0) {
                const WindowFrame& o = frames[f.obs[k].frame];
                M = o.R.t() * a.R;
                dRho = o.R.t() * (a.c - o.c);
                p = f.inverseDepth * dRho + M * b;
            } else {
                p = b;
            }
            Point2d uv;
            Matx23d Jp;
            if (!camera_.project(p, uv, &Jp)) return;  // leave the feature as the N + 6 solve left it
            const Vec2d r(uv.x - f.obs[k].pixel.x, uv.y - f.obs[k].pixel.y);
            const Matx23d JM = Jp * M;
            const Vec2d j1 = JM * e1, j2 = JM * e2, j3 = Jp * dRho;
            const Matx<double, 2, 3> J(j1[0], j2[0], j3[0], j1[1], j2[1], j3[1]);
            const double n = norm(r), w = n > huber ? huber / n : 1.0;
            H += w * (J.t() * J);
            g += w * (J.t() * r);
        }
        Vec3d x;
        if (!cv::solve(H, -g, x, DECOMP_CHOLESKY)) return;
        const double rho = f.inverseDepth + x[2];
        if (!std::isfinite(rho) || !(norm(x) < 0.5)) return;  // a step beyond the linearisation: keep the old point
        f.obs[0].bearing = normalize(b + x[0] * e1 + x[1] * e2);
        f.inverseDepth = std::max(1e-6, rho);
        if (norm(x) < 1e-9) break;
    }
}

void WindowEstimator::Impl::packWindow(const std::vector<WindowFrame>& frames, size_t featureCount) {
    poses.resize(7 * frames.size());
    for (size_t i = 0; i < frames.size(); ++i) detail::packPose(frames[i].R, frames[i].c, &poses[7 * i]);
    rho.resize(featureCount);
    anchors.resize(7 * featureCount);
    used.clear();
}

// Pixel error of an evaluated observation. The inverse method's residual is the pixel error over sigma; the
// forward one's is a bearing error, so its outlier test and RMS take the projection (pixels, like the inverse).
double WindowEstimator::Impl::observationError(const WindowEstimator& est, const std::vector<WindowFrame>& frames,
                                               const RunSetup& s, const WindowFeature& f, const Evaluated& e) const {
    return s.inverse ? s.sigma * std::sqrt(e.r[0] * e.r[0] + e.r[1] * e.r[1]) : est.pixelError(frames, f, e.obs);
}

// Adds the residuals of every usable feature whose prediction projects; returns their initial sum of squared
// pixel errors and sets sol.features and sol.residuals.
double WindowEstimator::Impl::addFeatures(const WindowEstimator& est, ceres::Problem& problem,
                                          ceres::LossFunction* loss, const std::vector<WindowFrame>& frames,
                                          std::vector<WindowFeature>& features, const RunSetup& s,
                                          WindowSolution& sol) {
    size_t poseIndex = 0, fixedIndex = 0;  // cost functions used from each pool
    int depthObservations = 0;             // observations in the fixed-pose blocks
    double sumSq0 = 0;
    costs.clear();
    for (size_t j = 0; j < features.size(); ++j) {
        WindowFeature& f = features[j];
        if (!usable(f, s.last, est.options().minObservations)) continue;
        rho[j] = f.inverseDepth;
        FeatureCosts c;
        c.anchor = anchorPose(f, j);
        c.fixed = fixedPoseCost(s.method, fixedIndex, f, c.anchor, s.firstFree, s.sigma, s.huber);
        c.fixedTerms = c.fixed ? c.fixed->num_residuals() / s.rows : 0;
        c.poseBegin = poseIndex;
        for (int k = 1 + c.fixedTerms; k < f.count; ++k) {  // the fixed-pose observations come first
            observationCost(s.method, poseIndex + c.poseCount, f, k, s.sigma);
            c.poseObs[c.poseCount++] = k;
        }
        // Skip a feature whose current prediction does not project (behind the mirror): the solver could not start.
        if (!evaluateFeature(s.method, c, f, &rho[j], s.firstFree, false)) continue;
        double featureSq = 0;
        bool projects = true;
        for (int q = 0; q < evaluatedCount && projects; ++q) {
            const double e = observationError(est, frames, s, f, evaluated[q]);
            projects = std::isfinite(e);
            featureSq += e * e;
        }
        if (!projects) continue;
        sumSq0 += featureSq;
        if (c.fixed) {
            problem.AddResidualBlock(c.fixed, nullptr, &rho[j]);  // the Huber loss is inside, per observation
            ++fixedIndex;
        }
        for (int q = 0; q < c.poseCount; ++q)
            problem.AddResidualBlock(s.inverse ? static_cast<ceres::CostFunction*>(reprojection[poseIndex + q].get())
                                               : static_cast<ceres::CostFunction*>(bearing[poseIndex + q].get()),
                                     loss, c.anchor, &poses[7 * f.obs[c.poseObs[q]].frame], &rho[j]);
        poseIndex += c.poseCount;
        depthObservations += c.fixedTerms;
        if (f.obs[0].frame == WindowFeature::kAnchorOutside && problem.HasParameterBlock(c.anchor)) {
            problem.SetManifold(c.anchor, &manifold);
            problem.SetParameterBlockConstant(c.anchor);
        }
        problem.SetParameterLowerBound(&rho[j], 0, 1e-6);
        if (!s.freeDepths) problem.SetParameterBlockConstant(&rho[j]);
        used.push_back((int)j);
        costs.push_back(c);
    }
    sol.features = (int)used.size();
    sol.residuals = (int)poseIndex + depthObservations;
    return sumSq0;
}

// The window's poses on the pose manifold; the ones before firstFree constant.
void WindowEstimator::Impl::setPoseBlocks(ceres::Problem& problem, const RunSetup& s) {
    for (int i = 0; i <= s.last; ++i) {
        double* x = &poses[7 * i];
        if (!problem.HasParameterBlock(x)) continue;
        problem.SetManifold(x, &manifold);
        if (i < s.firstFree) problem.SetParameterBlockConstant(x);
    }
}

ceres::Solver::Summary WindowEstimator::Impl::solveProblem(ceres::Problem& problem, const WindowEstimatorOptions& o,
                                                           const RunSetup& s) {
    ceres::Solver::Options so;
    so.linear_solver_type = s.freeDepths ? ceres::DENSE_SCHUR : ceres::DENSE_QR;
    so.max_num_iterations = o.maxIterations;
    if (s.firstFree < s.last && o.refineIterations > 0) so.max_num_iterations = o.refineIterations;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.function_tolerance = 1e-5;
    so.gradient_tolerance = 1e-8;
    so.parameter_tolerance = 1e-7;
    if (s.freeDepths) {
        // Eliminate the depths first (Schur complement onto the 6-DoF pose).
        auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
        for (int j : used) ordering->AddElementToGroup(&rho[j], 0);
        for (int i = s.firstFree; i <= s.last; ++i)
            if (problem.HasParameterBlock(&poses[7 * i])) ordering->AddElementToGroup(&poses[7 * i], 1);
        so.linear_solver_ordering = ordering;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    return summary;
}

// Outlier test and RMS at the solution, and the Gauss-Newton information of the inliers over the free poses
// with the depths eliminated (Schur complement) into `information`. Returns the inlier observations.
int WindowEstimator::Impl::addInformation(const WindowEstimator& est, const std::vector<WindowFrame>& frames,
                                          std::vector<WindowFeature>& features, const RunSetup& s, WindowSolution& sol,
                                          double& sumSq) {
    const int nFree = s.last - s.firstFree + 1;
    Eigen::MatrixXd& H = information;
    H.setZero(6 * nFree, 6 * nFree);
    Eigen::VectorXd& hpj = coupling;
    hpj.resize(6 * nFree);
    sumSq = 0;
    int inlierObs = 0;
    for (size_t u = 0; u < used.size(); ++u) {
        const int j = used[u];
        WindowFeature& f = features[j];
        double worst = 0, featureSq = 0;
        if (!evaluateFeature(s.method, costs[u], f, &rho[j], s.firstFree, true)) {
            worst = std::numeric_limits<double>::infinity();
        } else {
            for (int q = 0; q < evaluatedCount; ++q) {
                const double e = observationError(est, frames, s, f, evaluated[q]);
                worst = std::max(worst, e);
                featureSq += e * e;
            }
        }
        sumSq += featureSq;
        if (!(worst <= est.options().outlierPx)) {
            f.outlier = true;
            ++sol.outliers;
            continue;
        }
        hpj.setZero();
        double hjj = 0;
        const int anchorFree = f.obs[0].frame - s.firstFree;
        for (int q = 0; q < evaluatedCount; ++q) {
            const Evaluated& ev = evaluated[q];
            const int obsFree = f.obs[ev.obs].frame - s.firstFree;
            ++inlierObs;
            for (int a = 0; a < s.rows; ++a) {
                hjj += ev.Jrho[a] * ev.Jrho[a];
                Eigen::Matrix<double, 6, 1> ja = Eigen::Matrix<double, 6, 1>::Zero(), jo = ja;
                if (ev.anchorFree)
                    ja = Eigen::Map<const Eigen::Matrix<double, 1, 7>>(ev.Janchor + 7 * a).leftCols<6>().transpose();
                if (ev.obsFree)
                    jo = Eigen::Map<const Eigen::Matrix<double, 1, 7>>(ev.Jobs + 7 * a).leftCols<6>().transpose();
                if (ev.anchorFree) {
                    H.block<6, 6>(6 * anchorFree, 6 * anchorFree) += ja * ja.transpose();
                    hpj.segment<6>(6 * anchorFree) += ja * ev.Jrho[a];
                }
                if (ev.obsFree) {
                    H.block<6, 6>(6 * obsFree, 6 * obsFree) += jo * jo.transpose();
                    hpj.segment<6>(6 * obsFree) += jo * ev.Jrho[a];
                }
                if (ev.anchorFree && ev.obsFree) {
                    H.block<6, 6>(6 * anchorFree, 6 * obsFree) += ja * jo.transpose();
                    H.block<6, 6>(6 * obsFree, 6 * anchorFree) += jo * ja.transpose();
                }
            }
        }
        if (s.freeDepths && hjj > 1e-12) H -= hpj * hpj.transpose() / hjj;
    }
    return inlierObs;
}

// The covariance of the current pose: the last 6x6 block of the inverse information. False if it is singular.
bool WindowEstimator::Impl::poseCovariance(const ceres::Problem& problem, const RunSetup& s, int inlierObs,
                                           WindowSolution& sol) {
    const int nFree = s.last - s.firstFree + 1;
    Eigen::MatrixXd& H = information;
    for (int i = s.firstFree; i <= s.last; ++i)  // a free pose no residual touched is decoupled
        if (!problem.HasParameterBlock(&poses[7 * i]))
            H.block<6, 6>(6 * (i - s.firstFree), 6 * (i - s.firstFree)).setIdentity();
    Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
    if (inlierObs < 6 || ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return false;
    const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(6 * nFree, 6 * nFree));
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) sol.covariance(a, b) = cov(6 * (nFree - 1) + a, 6 * (nFree - 1) + b);
    return true;
}

WindowSolution WindowEstimator::run(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features,
                                    bool freeDepths, bool refinePoses) {
    checkWindow(frames, features, options_.windowLength);
    Impl& m = *impl_;
    m.packWindow(frames, features.size());
    Impl::RunSetup s;
    s.method = options_.method;
    s.inverse = options_.method == MotionMethod::INVERSE;
    s.freeDepths = freeDepths;
    s.sigma = s.inverse ? options_.pixelSigma : options_.pixelSigma * radPerPx_;
    s.huber = options_.huberPx / options_.pixelSigma;  // residuals are already divided by sigma
    s.rows = s.inverse ? 2 : 3;
    s.last = (int)frames.size() - 1;
    // Free poses: the last one (thesis), or all but the two oldest (they fix position, rotation and scale).
    s.firstFree = (refinePoses && freeDepths && s.last >= 2) ? 2 : s.last;

    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.enable_fast_removal = false;
    ceres::Problem problem(po);
    ceres::HuberLoss loss(s.huber);
    WindowSolution sol;
    const double sumSq0 = m.addFeatures(*this, problem, &loss, frames, features, s, sol);
    if (sol.features < 6) return sol;  // fewer constraints than a pose needs, with margin
    m.setPoseBlocks(problem, s);
    if (!problem.HasParameterBlock(&m.poses[7 * s.last])) return sol;

    const ceres::Solver::Summary summary = m.solveProblem(problem, options_, s);
    sol.iterations = (int)summary.iterations.size();
    if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost)) return sol;
    for (int i = s.firstFree; i <= s.last; ++i) detail::unpackPose(&m.poses[7 * i], frames[i].R, frames[i].c);
    for (int j : m.used) features[j].inverseDepth = m.rho[j];

    double sumSq = 0;
    const int inlierObs = m.addInformation(*this, frames, features, s, sol, sumSq);
    const bool pointStep =
        freeDepths && (options_.anchorRay == AnchorRay::MEASURED ||
                       (options_.anchorRay == AnchorRay::MEASURED_ON_REFINE && s.firstFree < s.last));
    if (pointStep)
        for (int j : m.used)
            if (!features[j].outlier && features[j].obs[0].frame == WindowFeature::kAnchorOutside)
                refineAnchoredPoint(frames, features[j]);
    sol.initialRmsPx = std::sqrt(sumSq0 / std::max(1, sol.residuals));
    sol.finalRmsPx = std::sqrt(sumSq / std::max(1, sol.residuals));
    sol.success = m.poseCovariance(problem, s, inlierObs, sol);
    return sol;
}

}  // namespace omnivio
}  // namespace cv
