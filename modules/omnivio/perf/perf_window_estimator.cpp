// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed of one WindowEstimator solve (thesis 2.2.3, the N + 6 problem) at the VO defaults: L = 10 frames and
// 160 features seen in all of them, 0.5 px noise, the current pose started 2 cm and 0.3 degrees off. Observations
// come from the exact mirror, the estimator uses the polynomial model fitted to it (as omni_sim's calibration and
// the odometry do; its projection is a large part of the solve). Run e.g.
//   opencv_perf_omnivio --gtest_filter='*Omnivio_WindowSolve*' --perf_threads=1
#include "perf_precomp.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include "../test/window_scene.hpp"
#include <opencv2/calib3d.hpp>  // Rodrigues
#include <cstdio>

namespace opencv_test {
namespace {

/** Random points 2-12 m around a short forward path, observed through the exact mirror in every frame
    (window_scene.hpp). */
struct SolveWindow {
    HyperbolicCamera camera;
    PolynomialCamera calibrated = PolynomialCamera::fitToModel(camera, camera.params().center, Vec2d(31, 236.4), 4);
    std::vector<WindowFrame> frames;
    std::vector<WindowFeature> features;

    SolveWindow(int nFrames, int nPoints) {
        RNG rng(3);
        for (int i = 0; i < nFrames; ++i) {
            WindowFrame f;
            f.t = i / 30.0;
            f.c = Vec3d(0.05 * i, 0.01 * i, 0.002 * i);
            const Vec3d w(0.002 * i, -0.001 * i, 0.01 * i);
            Rodrigues(w, f.R);
            frames.push_back(f);
        }
        features = omnivo_scene::observedPoints(camera, frames, nPoints, 0.5, rng);
        for (WindowFeature& f : features) f.inverseDepth /= rng.uniform(0.95, 1.05);  // depths 5 % off
        Matx33d dR;
        Rodrigues(Vec3d(0.003, -0.002, 0.004), dR);
        frames.back().R = frames.back().R * dR;
        frames.back().c += Vec3d(0.02, -0.01, 0.005);
    }
};

typedef perf::TestBaseWithParam<std::string> Omnivio_WindowSolve;

PERF_TEST_P(Omnivio_WindowSolve, solve, testing::Values("inverse", "forward")) {
    const SolveWindow start(10, 160);
    WindowEstimatorOptions o;
    o.method = parseMotionMethod(GetParam());
    WindowEstimator estimator(start.calibrated, o);
    std::vector<WindowFrame> frames;
    std::vector<WindowFeature> features;
    WindowSolution sol;
    int calls = 0;
    long iterations = 0;
    TEST_CYCLE() {
        frames = start.frames;  // every cycle solves the same problem from the same start
        features = start.features;
        sol = estimator.solve(frames, features);
        ++calls;
        iterations += sol.iterations;
    }
    std::printf(
        "[ window   ] %s: %d features, %d observations, %.1f iterations per solve, rms %.3f -> %.3f px, "
        "%d outliers\n",
        GetParam().c_str(), sol.features, sol.residuals, double(iterations) / calls, sol.initialRmsPx, sol.finalRmsPx,
        sol.outliers);
    EXPECT_TRUE(sol.success);
    EXPECT_GE(sol.features, 150);  // a feature whose start does not project is left out
    // 0.5 px noise per axis in every observation, the anchor's included (the anchor ray is not re-estimated).
    EXPECT_LT(sol.finalRmsPx, sol.initialRmsPx);
    EXPECT_LT(sol.finalRmsPx, 1.2);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
