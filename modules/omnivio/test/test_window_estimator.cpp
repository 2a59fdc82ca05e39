// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Window estimator (thesis 2.2.3): residual Jacobians against numeric derivatives, recovery of a known motion
// and depths, covariance consistency, outliers, bad input; two-view relative pose and triangulation.
#include "test_precomp.hpp"
#include "../src/precomp.hpp"
#include "../src/feature_window.hpp"
#include "../src/window_residuals.hpp"
#include "window_scene.hpp"
#include "opencv2/omnivio/two_view_geometry.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

/** A scene of random points 2-12 m around a camera path and their observations through the mirror. */
struct WindowScene {
    HyperbolicCamera camera;
    std::vector<Vec3d> points;
    std::vector<WindowFrame> frames;
    std::vector<WindowFeature> features;

    WindowScene(int nFrames, int nPoints, double pixelNoise, uint64 seed, bool noisyAnchor = true) {
        RNG rng(seed);
        for (int i = 0; i < nFrames; ++i) {
            WindowFrame f;
            f.t = 0.033 * i;
            f.c = Vec3d(0.12 * i, 0.03 * i * i, 0.01 * i);
            f.R = rotationFromVector(Vec3d(0.01 * i, -0.02 * i, 0.05 * i));
            frames.push_back(f);
        }
        features = omnivo_scene::observedPoints(camera, frames, nPoints, pixelNoise, rng, noisyAnchor, &points);
    }
};

template <class Cost, int Rows>
void expectJacobiansMatchNumeric(const Cost& cost) {
    double anchor[7], obs[7], rho = 0.2;
    cv::omnivio::detail::packPose(rotationFromVector(Vec3d(0.1, -0.2, 0.3)), Vec3d(0.5, -0.3, 0.2), anchor);
    cv::omnivio::detail::packPose(rotationFromVector(Vec3d(-0.05, 0.15, 0.9)), Vec3d(1.1, 0.4, -0.1), obs);
    const double* x[3] = {anchor, obs, &rho};
    double r[Rows], J0[Rows * 7], J1[Rows * 7], J2[Rows];
    double* J[3] = {J0, J1, J2};
    ASSERT_TRUE(cost.Evaluate(x, r, J));
    cv::omnivio::detail::PoseManifold manifold;
    const double h = 1e-6;
    for (int block = 0; block < 3; ++block) {
        const int dims = block < 2 ? 6 : 1;
        for (int d = 0; d < dims; ++d) {
            double plus[7], minus[7], rp = rho + h, rm = rho - h;
            double delta[6] = {0, 0, 0, 0, 0, 0};
            const double* xp[3] = {anchor, obs, &rho};
            const double* xm[3] = {anchor, obs, &rho};
            if (block < 2) {
                delta[d] = h;
                manifold.Plus(block == 0 ? anchor : obs, delta, plus);
                delta[d] = -h;
                manifold.Plus(block == 0 ? anchor : obs, delta, minus);
                xp[block] = plus;
                xm[block] = minus;
            } else {
                xp[2] = &rp;
                xm[2] = &rm;
            }
            double r1[Rows], r2[Rows];
            ASSERT_TRUE(cost.Evaluate(xp, r1, nullptr));
            ASSERT_TRUE(cost.Evaluate(xm, r2, nullptr));
            for (int a = 0; a < Rows; ++a) {
                const double numeric = (r1[a] - r2[a]) / (2 * h);
                const double analytic = block < 2 ? J[block][a * 7 + d] : J2[a];
                EXPECT_NEAR(analytic, numeric, 1e-4 * std::max(1.0, std::abs(numeric)))
                    << "block " << block << " dim " << d << " row " << a;
            }
        }
    }
}

TEST(Omnivio_WindowEstimator, reprojection_jacobians_match_numeric) {
    HyperbolicCamera camera;
    cv::omnivio::detail::ReprojectionResidual cost(camera);
    cost.setBearing(normalize(Vec3d(0.7, 0.2, -0.3)));
    cost.set(Point2f(100, 200), 0.5);
    expectJacobiansMatchNumeric<cv::omnivio::detail::ReprojectionResidual, 2>(cost);
}

TEST(Omnivio_WindowEstimator, bearing_jacobians_match_numeric) {
    cv::omnivio::detail::BearingResidual cost;
    cost.setBearing(normalize(Vec3d(0.7, 0.2, -0.3)));
    cost.set(normalize(Vec3d(0.5, 0.5, -0.2)), 0.004);
    expectJacobiansMatchNumeric<cv::omnivio::detail::BearingResidual, 3>(cost);
}

/** The depth-only residual (both poses fixed) against the full one: same residual, same depth derivative. */
template <class Full, class DepthOnly>
void expectDepthOnlyMatchesFull(Full& full, DepthOnly& depthOnly, int rows) {
    double anchor[7], obs[7];
    cv::omnivio::detail::packPose(rotationFromVector(Vec3d(0.1, -0.2, 0.3)), Vec3d(0.5, -0.3, 0.2), anchor);
    cv::omnivio::detail::packPose(rotationFromVector(Vec3d(-0.05, 0.15, 0.9)), Vec3d(1.1, 0.4, -0.1), obs);
    const Vec3d bearing = normalize(Vec3d(0.7, 0.2, -0.3));
    full.setBearing(bearing);
    depthOnly.setPoses(anchor, obs, bearing);
    int evaluated = 0;
    for (double rho : {1e-4, 0.05, 0.2, 0.5, 1.5}) {
        const double* x[3] = {anchor, obs, &rho};
        const double* xd[1] = {&rho};
        double r[3], rd[3], J2[3], Jd[3];
        double* J[3] = {nullptr, nullptr, J2};
        double* JD[1] = {Jd};
        const bool ok = full.Evaluate(x, r, J);
        ASSERT_EQ(ok, depthOnly.Evaluate(xd, rd, JD)) << "rho " << rho;  // both fail where the point does not project
        if (!ok) continue;
        ++evaluated;
        for (int a = 0; a < rows; ++a) {
            EXPECT_NEAR(r[a], rd[a], 1e-9 * std::max(1.0, std::abs(r[a]))) << "rho " << rho << " row " << a;
            EXPECT_NEAR(J2[a], Jd[a], 1e-9 * std::max(1.0, std::abs(J2[a]))) << "rho " << rho << " row " << a;
        }
    }
    EXPECT_GE(evaluated, 3);
}

TEST(Omnivio_WindowEstimator, depth_only_residuals_match_the_full_ones_for_fixed_poses) {
    HyperbolicCamera camera;
    cv::omnivio::detail::ReprojectionResidual pixel(camera);
    cv::omnivio::detail::DepthReprojectionResidual pixelDepth(camera);
    pixel.set(Point2f(100, 200), 0.5);
    pixelDepth.set(Point2f(100, 200), 0.5);
    expectDepthOnlyMatchesFull(pixel, pixelDepth, 2);
    cv::omnivio::detail::BearingResidual ray;
    cv::omnivio::detail::DepthBearingResidual rayDepth;
    ray.set(normalize(Vec3d(0.5, 0.5, -0.2)), 0.004);
    rayDepth.set(normalize(Vec3d(0.5, 0.5, -0.2)), 0.004);
    expectDepthOnlyMatchesFull(ray, rayDepth, 3);
}

/** Cost and gradient of a problem in one inverse depth (Ceres' own evaluation). */
void evaluateDepthProblem(ceres::Problem& problem, double& cost, double& gradient) {
    std::vector<double> g;
    ASSERT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, &g, nullptr));
    ASSERT_EQ(g.size(), 1u);
    gradient = g[0];
}

/** The fixed-pose block of a feature (its observations between fixed poses in one Ceres block, the Huber loss
    folded in) against one Ceres block per observation with ceres::HuberLoss: the same cost and the same gradient,
    with observations inside and beyond the loss threshold. */
template <class Fixed, class Single, class SetMeasurement>
void expectFixedPoseBlockMatchesSingleBlocks(Fixed& fixed, std::vector<std::unique_ptr<Single>>& singles,
                                             SetMeasurement&& setMeasurement) {
    const double huber = 3;  // sigma units, as the estimator's 1.5 px / 0.5 px
    std::vector<std::array<double, 7>> poses(4);
    for (int i = 0; i < 4; ++i)
        cv::omnivio::detail::packPose(rotationFromVector(Vec3d(0.1 * i, -0.2, 0.3 + 0.05 * i)),
                                      Vec3d(0.5 + 0.3 * i, -0.3, 0.2 * i), poses[i].data());
    const Vec3d bearing = normalize(Vec3d(0.7, 0.2, -0.3));
    for (double rho : {0.2, 0.21}) {  // near the depth the measurements were made for (see the caller)
        double rhoFixed = rho, rhoSingle = rho;
        ceres::Problem::Options po;
        po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
        ceres::Problem a(po), b(po);  // b owns the losses
        fixed.reset(huber);
        int beyond = 0;
        for (int k = 1; k < 4; ++k) {
            typename Fixed::Term& t = fixed.add();
            t.setPoses(poses[0].data(), poses[k].data(), bearing);
            setMeasurement(t, k);
            Single& single = *singles[k - 1];
            single.setPoses(poses[0].data(), poses[k].data(), bearing);
            setMeasurement(single, k);
            double r[3];
            const double* x[1] = {&rho};
            ASSERT_TRUE(single.Evaluate(x, r, nullptr));
            double s = 0;
            for (int i = 0; i < Single::kRows; ++i) s += r[i] * r[i];
            beyond += s > huber * huber;
            b.AddResidualBlock(&single, new ceres::HuberLoss(huber), &rhoSingle);
        }
        EXPECT_EQ(fixed.num_residuals(), 3 * Fixed::kRows);
        a.AddResidualBlock(&fixed, nullptr, &rhoFixed);
        double costA, costB, gradA, gradB;
        evaluateDepthProblem(a, costA, gradA);
        evaluateDepthProblem(b, costB, gradB);
        EXPECT_NEAR(costA, costB, 1e-9 * std::max(1.0, costB)) << "rho " << rho;
        EXPECT_NEAR(gradA, gradB, 1e-9 * std::max(1.0, std::abs(gradB))) << "rho " << rho;
        EXPECT_GE(beyond, 1) << "rho " << rho << ": the case must exercise the robust part";
        EXPECT_LE(beyond, 2) << "rho " << rho << ": and the quadratic part";
    }
}

TEST(Omnivio_WindowEstimator, fixed_pose_block_has_the_cost_and_gradient_of_single_huber_blocks) {
    HyperbolicCamera camera;
    cv::omnivio::detail::FixedPoseReprojectionResidual pixels(kMaxWindow, camera);
    std::vector<std::unique_ptr<cv::omnivio::detail::DepthReprojectionResidual>> pixelSingles;
    for (int k = 0; k < 3; ++k) pixelSingles.emplace_back(new cv::omnivio::detail::DepthReprojectionResidual(camera));
    // Measurements so that some observations are within 1.5 px of the prediction and some beyond (sigma 0.5 px).
    std::vector<Point2f> measured;
    {
        double anchor[7], obs[7], rho = 0.2;
        const Vec3d bearing = normalize(Vec3d(0.7, 0.2, -0.3));
        cv::omnivio::detail::packPose(rotationFromVector(Vec3d(0, -0.2, 0.3)), Vec3d(0.5, -0.3, 0), anchor);
        measured.push_back(Point2f());
        for (int k = 1; k < 4; ++k) {
            cv::omnivio::detail::packPose(rotationFromVector(Vec3d(0.1 * k, -0.2, 0.3 + 0.05 * k)),
                                          Vec3d(0.5 + 0.3 * k, -0.3, 0.2 * k), obs);
            cv::omnivio::detail::ScaledPoint sp;
            sp.compute(anchor, obs, rho, Eigen::Vector3d(bearing[0], bearing[1], bearing[2]));
            Point2d uv;
            ASSERT_TRUE(camera.project(Vec3d(sp.p.x(), sp.p.y(), sp.p.z()), uv));
            const double offset = k == 2 ? 4.0 : 0.3;  // px: one observation beyond the threshold
            measured.push_back(Point2f(float(uv.x + offset), float(uv.y - 0.5 * offset)));
        }
    }
    expectFixedPoseBlockMatchesSingleBlocks(
        pixels, pixelSingles,
        [&](cv::omnivio::detail::DepthReprojectionResidual& t, int k) { t.set(measured[k], 0.5); });
    cv::omnivio::detail::FixedPoseBearingResidual rays(kMaxWindow);
    std::vector<std::unique_ptr<cv::omnivio::detail::DepthBearingResidual>> raySingles;
    for (int k = 0; k < 3; ++k) raySingles.emplace_back(new cv::omnivio::detail::DepthBearingResidual());
    std::vector<Vec3d> rays3;
    for (const Point2f& p : measured) {
        Vec3d b;
        camera.unproject(p, b);
        rays3.push_back(b);
    }
    expectFixedPoseBlockMatchesSingleBlocks(
        rays, raySingles, [&](cv::omnivio::detail::DepthBearingResidual& t, int k) { t.set(rays3[k], 0.004); });
}

TEST(Omnivio_WindowEstimator, recovers_motion_and_depths_without_noise) {
    for (MotionMethod method : {MotionMethod::INVERSE, MotionMethod::FORWARD}) {
        WindowScene s(5, 80, 0.0, 7);
        const WindowFrame truth = s.frames.back();
        std::vector<double> trueRho;
        for (const WindowFeature& f : s.features) trueRho.push_back(f.inverseDepth);
        // Perturb the current pose by 5 cm / 2 degrees and the depths by 20 %.
        s.frames.back().c += Vec3d(0.05, -0.03, 0.02);
        s.frames.back().R = s.frames.back().R * rotationFromVector(Vec3d(0.02, 0.03, -0.03));
        for (WindowFeature& f : s.features) f.inverseDepth *= 1.2;
        WindowEstimatorOptions o;
        o.method = method;
        o.maxIterations = 20;
        WindowEstimator est(s.camera, o);
        const WindowSolution sol = est.solve(s.frames, s.features);
        ASSERT_TRUE(sol.success) << motionMethodName(method);
        EXPECT_EQ(80, sol.features);
        EXPECT_EQ(0, sol.outliers);
        EXPECT_LT(cv::norm(s.frames.back().c - truth.c), 1e-6);
        EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(truth.R.t() * s.frames.back().R)), 1e-6);
        for (size_t j = 0; j < s.features.size(); ++j)
            EXPECT_NEAR(trueRho[j], s.features[j].inverseDepth, 1e-6 + 1e-4 * trueRho[j]);
        EXPECT_LT(sol.finalRmsPx, 1e-4);
        EXPECT_GT(sol.initialRmsPx, 1.0);
    }
}

TEST(Omnivio_WindowEstimator, refines_all_window_poses_but_the_gauge) {
    WindowScene s(6, 80, 0.0, 17);
    const std::vector<WindowFrame> truth = s.frames;
    for (int i = 2; i < 6; ++i) {
        s.frames[i].c += Vec3d(0.02 * i, -0.01, 0.015);
        s.frames[i].R = s.frames[i].R * rotationFromVector(Vec3d(0.01, -0.01, 0.005 * i));
    }
    for (WindowFeature& f : s.features) f.inverseDepth *= 0.9;
    WindowEstimatorOptions o;
    o.refineWindowPoses = true;
    o.maxIterations = 30;
    o.refineIterations = 0;  // run to convergence (the default caps the refinement solves at one iteration)
    WindowEstimator est(s.camera, o);
    const WindowSolution sol = est.solve(s.frames, s.features);
    ASSERT_TRUE(sol.success);
    for (int i = 0; i < 6; ++i) {
        EXPECT_LT(cv::norm(s.frames[i].c - truth[i].c), 1e-6) << i;
        EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(truth[i].R.t() * s.frames[i].R)), 1e-6) << i;
    }
    EXPECT_LT(sol.finalRmsPx, 1e-4);
}

/** The scene with its oldest frame taken out of the window: every feature keeps it as an outside anchor. */
void moveOldestFrameOut(WindowScene& s) {
    for (WindowFeature& f : s.features) {
        f.anchorFrame = s.frames[0];
        f.obs[0].frame = WindowFeature::kAnchorOutside;
        for (int k = 1; k < f.count; ++k) --f.obs[k].frame;
    }
    s.frames.erase(s.frames.begin());
}

TEST(Omnivio_WindowEstimator, anchor_outside_the_window_is_the_same_problem) {
    // The anchor frame is fixed either way, so keeping its pose in the feature instead of the window must give
    // the same solution (same residuals, same order), for both formulations.
    for (MotionMethod method : {MotionMethod::INVERSE, MotionMethod::FORWARD}) {
        WindowScene inside(6, 60, 0.3, 23);
        inside.frames.back().c += Vec3d(0.04, 0.02, -0.01);
        inside.frames.back().R = inside.frames.back().R * rotationFromVector(Vec3d(0.01, -0.02, 0.01));
        WindowScene outside = inside;
        moveOldestFrameOut(outside);
        WindowEstimatorOptions o;
        o.method = method;
        WindowEstimator a(inside.camera, o), b(outside.camera, o);
        const WindowSolution sa = a.solve(inside.frames, inside.features),
                             sb = b.solve(outside.frames, outside.features);
        ASSERT_TRUE(sa.success && sb.success) << motionMethodName(method);
        EXPECT_EQ(sa.residuals, sb.residuals);
        EXPECT_LT(cv::norm(inside.frames.back().c - outside.frames.back().c), 1e-9);
        EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(inside.frames.back().R.t() * outside.frames.back().R)), 1e-9);
        for (size_t j = 0; j < inside.features.size(); ++j)
            EXPECT_NEAR(inside.features[j].inverseDepth, outside.features[j].inverseDepth, 1e-9) << j;
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c)
                EXPECT_NEAR(sa.covariance(r, c), sb.covariance(r, c), 1e-9 + 1e-6 * std::abs(sa.covariance(r, c)));
        EXPECT_NEAR(a.pixelError(inside.frames, inside.features[0], 2),
                    b.pixelError(outside.frames, outside.features[0], 2), 1e-9);
    }
}

TEST(Omnivio_WindowEstimator, refine_is_the_solve_with_window_poses_free) {
    // The amortised refinement (OmniVoOptions::refineKeyframeInterval) calls refine() on some frames: that must be
    // exactly the refineWindowPoses solve, and the plain solve() must keep the earlier poses.
    WindowScene a(6, 60, 0.3, 31);
    for (int i = 2; i < 6; ++i) a.frames[i].c += Vec3d(0.01 * i, -0.005, 0.01);
    WindowScene b = a, c = a;
    const std::vector<WindowFrame> start = c.frames;
    WindowEstimatorOptions on;
    on.refineWindowPoses = true;
    WindowEstimator refining(a.camera, on), plain(b.camera);
    const WindowSolution sa = refining.solve(a.frames, a.features), sb = plain.refine(b.frames, b.features);
    ASSERT_TRUE(sa.success && sb.success);
    EXPECT_EQ(sa.residuals, sb.residuals);
    EXPECT_EQ(sa.iterations, sb.iterations);
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(0.0, cv::norm(a.frames[i].c - b.frames[i].c)) << i;
        EXPECT_EQ(0.0, cv::norm(a.frames[i].R - b.frames[i].R, NORM_INF)) << i;
    }
    for (size_t j = 0; j < a.features.size(); ++j) EXPECT_EQ(a.features[j].inverseDepth, b.features[j].inverseDepth);
    for (int r = 0; r < 6; ++r)
        for (int q = 0; q < 6; ++q) EXPECT_EQ(sa.covariance(r, q), sb.covariance(r, q));
    ASSERT_TRUE(plain.solve(c.frames, c.features).success);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(0.0, cv::norm(c.frames[i].c - start[i].c)) << "solve() moved frame " << i;
    EXPECT_GT(cv::norm(b.frames[3].c - c.frames[3].c), 1e-3);  // refine() did move it (towards the truth)
}

TEST(Omnivio_WindowEstimator, refine_iterations_cap_only_the_refinement) {
    WindowScene s(6, 60, 0.3, 37);
    for (int i = 2; i < 6; ++i) s.frames[i].c += Vec3d(0.02 * i, -0.01, 0.015);
    WindowScene t = s;
    WindowEstimatorOptions o;
    o.refineIterations = 1;
    o.maxIterations = 20;
    WindowEstimator est(s.camera, o);
    const WindowSolution refined = est.refine(s.frames, s.features), solved = est.solve(t.frames, t.features);
    EXPECT_LE(refined.iterations, 2);  // Ceres counts the initial state as iteration 0
    EXPECT_GT(solved.iterations, 2);
}

/** A noise-free scene whose oldest frame has left the window, with the anchor rays (not the anchor pixels) turned
    by about 0.01 rad: as if an earlier step had put the points off their rays. */
WindowScene sceneWithWrongAnchorRays(uint64 seed, std::vector<Vec3d>& trueRays) {
    WindowScene s(6, 60, 0.0, seed, /*noisyAnchor=*/false);
    moveOldestFrameOut(s);
    RNG rng(seed + 1);
    trueRays.clear();
    for (WindowFeature& f : s.features) {
        trueRays.push_back(f.obs[0].bearing);
        f.obs[0].bearing = normalize(f.obs[0].bearing + rv::gaussianVec3(rng, 0.006));
    }
    return s;
}

double worstRayError(const WindowScene& s, const std::vector<Vec3d>& trueRays) {
    double worst = 0;
    for (size_t j = 0; j < s.features.size(); ++j)
        worst = std::max(worst, std::acos(std::min(1.0, s.features[j].obs[0].bearing.dot(trueRays[j]))));
    return worst;
}

TEST(Omnivio_WindowEstimator, measured_anchor_ray_returns_to_the_anchor_pixel) {
    // Every pixel (the anchor's too) is exact and the poses are the truth: the anchor-ray step must put each ray
    // back through its anchor pixel and the depth back to the truth, where the exact-ray N + 6 problem keeps them.
    for (MotionMethod method : {MotionMethod::INVERSE, MotionMethod::FORWARD}) {
        std::vector<Vec3d> trueRays;
        WindowScene exact = sceneWithWrongAnchorRays(41, trueRays), measured = exact, onRefine = exact;
        const std::vector<WindowFrame> truth = exact.frames;
        std::vector<double> trueRho;
        for (size_t j = 0; j < exact.points.size(); ++j)
            trueRho.push_back(1.0 / cv::norm(exact.points[j] - exact.features[j].anchorFrame.c));
        const double before = worstRayError(exact, trueRays);
        ASSERT_GT(before, 0.005);
        WindowEstimatorOptions o;
        o.method = method;
        o.huberPx = 100;
        o.outlierPx = 1000;  // the wrong rays must not make outliers here
        WindowEstimator plain(exact.camera, o);
        o.anchorRay = AnchorRay::MEASURED;
        WindowEstimator everySolve(exact.camera, o);
        o.anchorRay = AnchorRay::MEASURED_ON_REFINE;
        WindowEstimator withRefine(exact.camera, o);
        for (int round = 0; round < 10; ++round) {  // the alternation of pose and point steps converges linearly
            exact.frames.back() = measured.frames.back() = onRefine.frames.back() = truth.back();
            ASSERT_TRUE(plain.solve(exact.frames, exact.features).success);
            ASSERT_TRUE(everySolve.solve(measured.frames, measured.features).success);
            ASSERT_TRUE(withRefine.solve(onRefine.frames, onRefine.features).success);
        }
        EXPECT_EQ(before, worstRayError(exact, trueRays)) << motionMethodName(method);
        EXPECT_EQ(before, worstRayError(onRefine, trueRays))
            << "solve() must not move the rays with MEASURED_ON_REFINE";
        EXPECT_LT(worstRayError(measured, trueRays), 1e-6) << motionMethodName(method);
        for (size_t j = 0; j < measured.features.size(); ++j)
            EXPECT_NEAR(trueRho[j], measured.features[j].inverseDepth, 1e-5 * trueRho[j]) << j;
        for (int round = 0; round < 10; ++round) {
            onRefine.frames = truth;
            ASSERT_TRUE(withRefine.refine(onRefine.frames, onRefine.features).success);
        }
        // (slower: the refinement frees the window poses too, which the wrong rays pull away from the truth first)
        EXPECT_LT(worstRayError(onRefine, trueRays), 1e-5) << motionMethodName(method);
        for (size_t j = 0; j < onRefine.features.size(); ++j)
            EXPECT_EQ(onRefine.features[j].obs[0].pixel, exact.features[j].obs[0].pixel);
    }
}

TEST(Omnivio_FeatureWindow, kept_anchor_keeps_the_point_when_the_oldest_frame_leaves) {
    WindowScene s(5, 12, 0.2, 29);
    for (bool keep : {true, false}) {
        cv::omnivio::detail::FeatureWindow w;
        w.reset(32, 10, keep);
        w.frames = s.frames;
        w.features = s.features;
        w.features[1].count = 1;  // seen in the oldest frame only: it leaves with it
        std::vector<Vec3d> before;
        for (const WindowFeature& f : w.features) before.push_back(w.point(f));
        w.dropOldestFrame();
        ASSERT_EQ(4u, w.frames.size());
        ASSERT_EQ(s.features.size() - 1, w.features.size()) << keep;
        for (size_t j = 0; j < w.features.size(); ++j) {
            const WindowFeature& f = w.features[j];
            const size_t was = j == 0 ? 0 : j + 1;
            EXPECT_EQ(s.features[was].id, f.id);
            if (keep) {
                // the first observation and its frame's pose stay, the point does not move at all
                EXPECT_EQ(WindowFeature::kAnchorOutside, f.obs[0].frame);
                EXPECT_EQ(5, f.count);
                EXPECT_EQ(0.0, cv::norm(f.anchorFrame.c - s.frames[0].c));
                EXPECT_EQ(0.0, cv::norm(w.point(f) - before[was]));
                for (int k = 1; k < f.count; ++k) EXPECT_EQ(k - 1, f.obs[k].frame);
            } else {
                // re-anchored on the next ray: the point moves by the noise of that observation only
                EXPECT_EQ(0, f.obs[0].frame);
                EXPECT_EQ(4, f.count);
                EXPECT_LT(cv::norm(w.point(f) - before[was]), 0.05 * cv::norm(before[was] - s.frames[1].c));
            }
        }
        if (!keep) continue;
        // the next drop removes only the oldest in-window observation; a feature left with its anchor alone goes
        w.features[0].count = 2;
        w.dropOldestFrame();
        ASSERT_EQ(s.features.size() - 2, w.features.size());
        EXPECT_EQ(s.features[2].id, w.features[0].id);
        EXPECT_EQ(4, w.features[0].count);
        EXPECT_EQ(WindowFeature::kAnchorOutside, w.features[0].obs[0].frame);
        EXPECT_EQ(0, w.features[0].obs[1].frame);
    }
}

TEST(Omnivio_WindowEstimator, covariance_matches_the_errors_of_noisy_trials) {
    // Normalised estimation error squared averaged over trials ~ 6 (the pose's dimension) if the covariance is right.
    // The anchor rays are treated as exact (the N + 6 parameterisation has no residual for them), so the test
    // puts the noise on the other observations only.
    double nees = 0;
    const int trials = 30;
    for (int trial = 0; trial < trials; ++trial) {
        WindowScene s(5, 60, 0.5, 100 + trial, /*noisyAnchor=*/false);
        const WindowFrame truth = s.frames.back();
        s.frames.back().c += Vec3d(0.02, 0.01, 0);
        WindowEstimatorOptions o;
        o.maxIterations = 20;
        o.pixelSigma = 0.5;
        o.huberPx = 100;  // plain least squares, so the covariance is exact to first order
        WindowEstimator est(s.camera, o);
        const WindowSolution sol = est.solve(s.frames, s.features);
        ASSERT_TRUE(sol.success);
        Vec6d e;
        const Vec3d dtheta = cv::omnivio::detail::logSO3(truth.R.t() * s.frames.back().R),
                    dc = s.frames.back().c - truth.c;
        for (int i = 0; i < 3; ++i) {
            e[i] = dtheta[i];
            e[3 + i] = dc[i];
        }
        nees += (e.t() * sol.covariance.inv(DECOMP_CHOLESKY) * e)(0) / trials;
    }
    EXPECT_GT(nees, 4.0);
    EXPECT_LT(nees, 8.5);
}

TEST(Omnivio_WindowEstimator, marks_gross_outliers) {
    WindowScene s(5, 60, 0.2, 3);
    s.features[5].obs[4].pixel += Point2f(25, -20);
    s.features[9].obs[4].pixel += Point2f(-30, 10);
    WindowEstimator est(s.camera);
    const WindowSolution sol = est.solve(s.frames, s.features);
    ASSERT_TRUE(sol.success);
    EXPECT_TRUE(s.features[5].outlier);
    EXPECT_TRUE(s.features[9].outlier);
    EXPECT_EQ(2, sol.outliers);
}

TEST(Omnivio_WindowEstimator, pose_only_keeps_depths) {
    WindowScene s(4, 50, 0.0, 11);
    const WindowFrame truth = s.frames.back();
    s.frames.back().c += Vec3d(0.04, 0, 0);
    std::vector<double> rho;
    for (const WindowFeature& f : s.features) rho.push_back(f.inverseDepth);
    WindowEstimator est(s.camera);
    ASSERT_TRUE(est.solvePose(s.frames, s.features).success);
    EXPECT_LT(cv::norm(s.frames.back().c - truth.c), 1e-6);
    for (size_t j = 0; j < rho.size(); ++j) EXPECT_EQ(rho[j], s.features[j].inverseDepth);
}

TEST(Omnivio_WindowEstimator, too_few_features_is_no_success) {
    WindowScene s(3, 4, 0.0, 5);
    WindowEstimator est(s.camera);
    EXPECT_FALSE(est.solve(s.frames, s.features).success);
}

TEST(Omnivio_WindowEstimator, rejects_bad_input) {
    HyperbolicCamera camera;
    auto bad = [&](void (*edit)(WindowEstimatorOptions&)) {
        WindowEstimatorOptions o;
        edit(o);
        EXPECT_THROW(WindowEstimator(camera, o), cv::Exception);
    };
    bad([](WindowEstimatorOptions& o) { o.windowLength = 1; });
    bad([](WindowEstimatorOptions& o) { o.windowLength = kMaxWindow + 1; });
    bad([](WindowEstimatorOptions& o) { o.minObservations = 1; });
    bad([](WindowEstimatorOptions& o) { o.minObservations = o.windowLength + 1; });
    bad([](WindowEstimatorOptions& o) { o.pixelSigma = 0; });
    bad([](WindowEstimatorOptions& o) { o.huberPx = std::nan(""); });
    bad([](WindowEstimatorOptions& o) { o.outlierPx = -1; });
    bad([](WindowEstimatorOptions& o) { o.maxIterations = 0; });
    bad([](WindowEstimatorOptions& o) { o.method = (MotionMethod)7; });
    auto badNamed = [&](const char* field, void (*edit)(WindowEstimatorOptions&)) {
        WindowEstimatorOptions o;
        edit(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { WindowEstimator e(camera, o); }, field));
    };
    badNamed("anchorRay", [](WindowEstimatorOptions& o) { o.anchorRay = (AnchorRay)3; });
    badNamed("pointIterations", [](WindowEstimatorOptions& o) { o.pointIterations = 0; });
    badNamed("pointIterations", [](WindowEstimatorOptions& o) { o.pointIterations = 21; });
    badNamed("refineIterations", [](WindowEstimatorOptions& o) { o.refineIterations = -1; });
    badNamed("refineIterations", [](WindowEstimatorOptions& o) { o.refineIterations = 101; });
    for (int interval : {-1, 1001}) {
        OmniVoOptions vo;
        vo.refineKeyframeInterval = interval;
        EXPECT_TRUE(throwsCvErrorNaming([&] { vo.validate(); }, "refineKeyframeInterval")) << interval;
    }
    OmniVoOptions vo;
    vo.refineKeyframeInterval = 1;
    EXPECT_NO_THROW(vo.validate());
    EXPECT_THROW(parseMotionMethod("sideways"), cv::Exception);
    EXPECT_EQ(MotionMethod::FORWARD, parseMotionMethod("forward"));

    WindowScene s(4, 10, 0.0, 5);
    WindowEstimator est(s.camera);
    std::vector<WindowFrame> one(1);
    EXPECT_THROW(est.solve(one, s.features), cv::Exception);
    std::vector<WindowFrame> many(WindowEstimatorOptions().windowLength + 1);
    EXPECT_THROW(est.solve(many, s.features), cv::Exception);
    s.features[0].obs[2].frame = 9;
    EXPECT_THROW(est.solve(s.frames, s.features), cv::Exception);
    s.features[0].obs[2].frame = 0;  // not increasing
    EXPECT_THROW(est.solve(s.frames, s.features), cv::Exception);
    s.features[0].obs[2].frame = WindowFeature::kAnchorOutside;  // only the anchor may be outside
    EXPECT_THROW(est.solve(s.frames, s.features), cv::Exception);
}

std::vector<Vec3d> randomBearings(RNG& rng, int n) {
    std::vector<Vec3d> b;
    for (int i = 0; i < n; ++i) b.push_back(normalize(rv::gaussianVec(rng, Vec3d(1, 1, 0.4))));
    return b;
}

TEST(Omnivio_TwoViewGeometry, relative_pose_with_outliers) {
    RNG rng(42);
    const Matx33d R_12 = rotationFromVector(Vec3d(0.05, -0.1, 0.4));
    const Vec3d t_12 = normalize(Vec3d(0.3, -0.2, 0.05));
    std::vector<Vec3d> b1 = randomBearings(rng, 200), b2;
    for (size_t i = 0; i < b1.size(); ++i) {
        const Vec3d X = rng.uniform(2.0, 10.0) * b1[i];
        b2.push_back(normalize(R_12.t() * (X - t_12)));
    }
    for (int i = 0; i < 40; ++i) b2[i] = randomBearings(rng, 1)[0];  // 20 % outliers
    RelativePose rp;
    ASSERT_TRUE(estimateRelativePose(b1, b2, 0.002, 200, rp));
    EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(R_12.t() * rp.R_12)), 1e-6);
    EXPECT_LT(cv::norm(rp.t_12 - t_12), 1e-6);
    EXPECT_GE(rp.inlierCount, 158);
    EXPECT_LE(rp.inlierCount, 162);  // an outlier may happen to be consistent
    for (int i = 40; i < 200; ++i) EXPECT_EQ(1, rp.inliers[i]) << i;

    double depth = 0, parallax = 0;
    const Vec3d X = 4.0 * b1[100];
    b2[100] = normalize(R_12.t() * (X - t_12));
    ASSERT_TRUE(triangulateMidpoint(b1[100], b2[100], R_12, t_12, depth, parallax));
    EXPECT_NEAR(4.0, depth, 1e-9);
    EXPECT_NEAR(std::acos(normalize(X).dot(normalize(X - t_12))), parallax, 1e-9);
    // A point behind camera 2 and parallel rays are refused.
    EXPECT_FALSE(triangulateMidpoint(b1[100], -b2[100], R_12, t_12, depth, parallax));
    EXPECT_FALSE(
        triangulateMidpoint(Vec3d(1, 0, 0), Vec3d(1, 0, 0), Matx33d::eye(), Vec3d(0, 1, 0) * 1e-9, depth, parallax));
}

TEST(Omnivio_TwoViewGeometry, refinement_later_gives_the_same_pose) {
    RNG rng(7);
    const Matx33d R_12 = rotationFromVector(Vec3d(-0.1, 0.05, 0.3));
    const Vec3d t_12 = normalize(Vec3d(-0.2, 0.4, 0.1));
    std::vector<Vec3d> b1 = randomBearings(rng, 150), b2;
    for (size_t i = 0; i < b1.size(); ++i) {
        const Vec3d X = rng.uniform(2.0, 10.0) * b1[i];
        // Noisy rays (about 0.5 mrad): the RANSAC model is then measurably off, the refinement is not a no-op.
        b2.push_back(normalize(R_12.t() * (X - t_12) + rv::gaussianVec3(rng, 1) * (5e-4 * cv::norm(X - t_12))));
    }
    for (int i = 0; i < 20; ++i) b2[i] = randomBearings(rng, 1)[0];
    RelativePose direct, ransacOnly;
    ASSERT_TRUE(estimateRelativePose(b1, b2, 0.003, 200, direct));
    ASSERT_TRUE(estimateRelativePose(b1, b2, 0.003, 200, ransacOnly, false));
    RelativePose later = ransacOnly;
    ASSERT_TRUE(refineRelativePose(b1, b2, 0.003, later));
    // Started from the unit translation (the direct path starts from the RANSAC's own vector), the
    // Levenberg-Marquardt iterations stop at their tolerance a little elsewhere: within 1e-6, far below the noise.
    EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(direct.R_12.t() * later.R_12)), 1e-6);
    EXPECT_LT(cv::norm(direct.t_12 - later.t_12), 1e-6);
    EXPECT_EQ(direct.inlierCount, later.inlierCount);
    EXPECT_EQ(direct.inliers, later.inliers);
    // Both are close to the truth; the unrefined model is further off than the refined one.
    const double refinedError = cv::norm(cv::omnivio::detail::logSO3(R_12.t() * direct.R_12));
    const double ransacError = cv::norm(cv::omnivio::detail::logSO3(R_12.t() * ransacOnly.R_12));
    EXPECT_LT(refinedError, 1e-3);
    EXPECT_LT(ransacError, 1e-2);
    EXPECT_NE(ransacError, refinedError);
}

TEST(Omnivio_TwoViewGeometry, rotation_only_residual_separates_rotation_from_translation) {
    RNG rng(11);
    const Matx33d R_12 = rotationFromVector(Vec3d(0.2, -0.1, 0.6));
    std::vector<Vec3d> b1 = randomBearings(rng, 200), rotated, moved;
    std::vector<double> parallax;
    const Vec3d t_12(0.1, 0.05, 0);  // 11 cm, points 2-10 m away: parallax 0.6-3 degrees
    for (const Vec3d& b : b1) {
        rotated.push_back(normalize(R_12.t() * b));
        const Vec3d X = rng.uniform(2.0, 10.0) * b;
        moved.push_back(normalize(R_12.t() * (X - t_12)));
        parallax.push_back(std::acos(std::min(1.0, b.dot(normalize(X - t_12)))));
    }
    for (int i = 0; i < 50; ++i) rotated[i] = moved[i] = randomBearings(rng, 1)[0];  // 25 % outliers
    Matx33d R;
    EXPECT_LT(rotationOnlyResidual(b1, rotated, &R), 1e-7);  // exact despite the outliers (acos resolves 1.5e-8)
    EXPECT_LT(cv::norm(cv::omnivio::detail::logSO3(R_12.t() * R)), 1e-9);
    // With the translation, the best rotation leaves a good part of the true parallax (its median over the
    // inliers, computed here from the points) unexplained.
    std::vector<double> inlierParallax(parallax.begin() + 50, parallax.end());
    std::nth_element(inlierParallax.begin(), inlierParallax.begin() + 75, inlierParallax.end());
    const double residual = rotationOnlyResidual(b1, moved);
    EXPECT_GT(residual, 0.25 * inlierParallax[75]);
    EXPECT_LT(residual, 2.0 * inlierParallax[75]);
}

TEST(Omnivio_TwoViewGeometry, rejects_bad_input) {
    RNG rng(1);
    std::vector<Vec3d> b = randomBearings(rng, 10), few = randomBearings(rng, 5);
    RelativePose rp;
    EXPECT_THROW(estimateRelativePose(b, few, 0.01, 10, rp), cv::Exception);
    EXPECT_THROW(estimateRelativePose(few, few, 0.01, 10, rp), cv::Exception);
    EXPECT_THROW(estimateRelativePose(b, b, 0, 10, rp), cv::Exception);
    EXPECT_THROW(estimateRelativePose(b, b, 0.01, 0, rp), cv::Exception);
    std::vector<Vec3d> nonUnit = b;
    nonUnit[3] *= 2;
    EXPECT_THROW(estimateRelativePose(b, nonUnit, 0.01, 10, rp), cv::Exception);
    nonUnit[3] = Vec3d(std::nan(""), 0, 0);
    EXPECT_THROW(estimateRelativePose(nonUnit, b, 0.01, 10, rp), cv::Exception);
    rp.inliers.assign(b.size(), 1);
    EXPECT_THROW(refineRelativePose(nonUnit, b, 0.01, rp), cv::Exception);
    EXPECT_THROW(refineRelativePose(b, few, 0.01, rp), cv::Exception);
    EXPECT_THROW(refineRelativePose(b, b, 0, rp), cv::Exception);
    rp.inliers.assign(b.size() - 1, 1);
    EXPECT_THROW(refineRelativePose(b, b, 0.01, rp), cv::Exception);  // one flag per correspondence
    EXPECT_THROW(rotationOnlyResidual(b, few), cv::Exception);
    EXPECT_THROW(rotationOnlyResidual(std::vector<Vec3d>(b.begin(), b.begin() + 2),
                                      std::vector<Vec3d>(b.begin(), b.begin() + 2)),
                 cv::Exception);
    EXPECT_THROW(rotationOnlyResidual(nonUnit, b), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
