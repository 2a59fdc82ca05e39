// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Chi-square quantiles, normalised squared errors and the NEES / NIS check of a linear Kalman filter (issue #19).
#include "test_precomp.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

TEST(OmniEvalConsistency, chi_square_quantile_matches_tables) {
    // Printed chi-square tables (3 decimals), e.g. Bar-Shalom et al., Table 1.5.4-1 / NIST handbook 1.3.6.7.4.
    struct Row {
        double p, dof, x;
    };
    const Row rows[] = {{0.025, 3, 0.216},    {0.975, 3, 9.348},    {0.95, 6, 12.592},     {0.999, 6, 22.458},
                        {0.025, 9, 2.700},    {0.975, 9, 19.023},   {0.99, 10, 23.209},    {0.025, 90, 65.647},
                        {0.975, 90, 118.136}, {0.025, 100, 74.222}, {0.975, 100, 129.561}, {0.95, 1, 3.841}};
    for (const Row& r : rows) EXPECT_NEAR(chiSquareQuantile(r.p, r.dof), r.x, 6e-4) << r.p << " " << r.dof;
}

TEST(OmniEvalConsistency, chi_square_quantile_matches_closed_forms) {
    // dof 2 is the exponential distribution with mean 2: x = -2 ln(1 - p); dof 1 is a squared normal:
    // P(X <= x) = erf(sqrt(x / 2)).
    for (double p : {1e-6, 0.025, 0.3, 0.5, 0.9, 0.975, 0.999999}) {
        EXPECT_NEAR(chiSquareQuantile(p, 2), -2 * std::log1p(-p), 1e-9 * std::max(1.0, -2 * std::log1p(-p))) << p;
        EXPECT_NEAR(std::erf(std::sqrt(chiSquareQuantile(p, 1) / 2)), p, 1e-9) << p;
    }
    // Large dof: the mean is dof and the quantiles spread by sqrt(2 dof) z.
    const double dof = 1e6, z = 1.959963984540054;
    EXPECT_NEAR(chiSquareQuantile(0.975, dof), dof + z * std::sqrt(2 * dof), 0.01 * std::sqrt(2 * dof));
}

TEST(OmniEvalConsistency, regularized_gamma_closed_forms) {
    for (double x : {0.0, 1e-4, 0.3, 1.0, 2.5, 7.0, 40.0}) {
        EXPECT_NEAR(regularizedGammaP(1, x), 1 - std::exp(-x), 1e-13) << x;          // exponential
        EXPECT_NEAR(regularizedGammaP(0.5, x), std::erf(std::sqrt(x)), 1e-13) << x;  // half a normal
    }
}

TEST(OmniEvalConsistency, normalized_squared_error_against_the_inverse) {
    const Matx33d C(4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2);
    const Vec3d e(0.3, -1.2, 2.0);
    const double expected = e.dot(C.inv() * e);
    EXPECT_NEAR(normalizedSquaredError(e, C), expected, 1e-12);
    EXPECT_NEAR(normalizedSquaredError(Matx13d(0.3, -1.2, 2.0), Matx33f(C)), expected, 1e-5);
}

TEST(OmniEvalConsistency, mean_interval_is_the_quantiles_over_the_count) {
    const ChiSquareInterval i = chiSquareMeanInterval(9 * 10, 10);
    EXPECT_NEAR(i.lower, 65.647 / 10, 1e-4);
    EXPECT_NEAR(i.upper, 118.136 / 10, 1e-4);
    EXPECT_TRUE(i.contains(9));
    EXPECT_FALSE(i.contains(12));
    ChiSquareMean m;
    for (int k = 0; k < 10; ++k) m.add(9, 9);
    EXPECT_DOUBLE_EQ(m.mean(), 9);
    EXPECT_DOUBLE_EQ(m.expectedMean(), 9);
    EXPECT_NEAR(m.interval().lower, i.lower, 1e-12);
}

TEST(OmniEvalConsistency, bad_input_is_named) {
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareQuantile(0, 3); }, "p must"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareQuantile(1, 3); }, "p must"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareQuantile(0.5, 0); }, "dof"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareQuantile(0.5, std::nan("")); }, "dof"));
    EXPECT_TRUE(throwsCvErrorNaming([] { regularizedGammaP(0, 1); }, "a must"));
    EXPECT_TRUE(throwsCvErrorNaming([] { regularizedGammaP(1, -1); }, "x must"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareMeanInterval(0, 1); }, "totalDof"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareMeanInterval(3, 0); }, "count"));
    EXPECT_TRUE(throwsCvErrorNaming([] { chiSquareMeanInterval(3, 1, 1.0); }, "confidence"));
    EXPECT_TRUE(throwsCvErrorNaming([] { ChiSquareMean().interval(); }, "count is 0"));
    EXPECT_TRUE(throwsCvErrorNaming([] { ChiSquareMean().add(-1, 3); }, "value"));
    EXPECT_TRUE(throwsCvErrorNaming([] { ChiSquareMean().add(1, 0); }, "valueDof"));
    const Matx22d C(1, 0, 0, 1);
    EXPECT_TRUE(throwsCvErrorNaming([&] { normalizedSquaredError(Vec3d(1, 2, 3), C); }, "covariance must be 3 x 3"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { normalizedSquaredError(Mat(), C); }, "error"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { normalizedSquaredError(Mat::ones(2, 2, CV_64F), C); }, "n x 1"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { normalizedSquaredError(Vec2d(1, 2), Matx22d(1, 0.5, 0, 1)); }, "symmetric"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { normalizedSquaredError(Vec2d(1, 2), Matx22d(1, 2, 2, 1)); }, "positive"));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { normalizedSquaredError(Vec2d(1, std::nan("")), C); }, "error must be finite"));
}

/** A 1-D constant-velocity Kalman filter (position measured) over Monte Carlo runs: the per-step NEES averages
    over the runs and the NIS over everything. qFilter: the process noise density the filter assumes (the truth's
    is q). */
struct LinearRuns {
    std::vector<ChiSquareMean> neesPerStep;
    ChiSquareMean nees, nis;
};

LinearRuns runLinearFilter(double qFilter, int runs, int steps) {
    const double dt = 0.1, q = 0.5, r = 0.04;
    const Matx22d F(1, dt, 0, 1);
    const Matx22d Q(dt * dt * dt / 3, dt * dt / 2, dt * dt / 2, dt);  // per unit density
    const Matx22d LQ(std::sqrt(Q(0, 0)), 0, Q(1, 0) / std::sqrt(Q(0, 0)),
                     std::sqrt(Q(1, 1) - Q(1, 0) * Q(1, 0) / Q(0, 0)));  // Cholesky of Q
    const Matx12d H(1, 0);
    const Matx22d P0(0.25, 0, 0, 0.04);
    LinearRuns out;
    out.neesPerStep.resize(steps);
    RNG rng(7);
    for (int run = 0; run < runs; ++run) {
        Vec2d x = rv::gaussianVec(rng, Vec2d(0.5, 0.2)), xe;  // truth drawn from the prior N(0, P0)
        Matx22d P = P0;
        for (int k = 0; k < steps; ++k) {
            x = F * x + std::sqrt(q) * (LQ * rv::gaussianVec(rng, Vec2d(1, 1)));
            const double z = x[0] + rng.gaussian(std::sqrt(r));
            xe = F * xe;
            P = F * P * F.t() + qFilter * Q;
            const double S = (H * P * H.t())(0, 0) + r, innovation = z - xe[0];
            out.nis.add(innovation * innovation / S, 1);
            const Matx21d K = P * H.t() * (1 / S);
            xe += Vec2d(K(0), K(1)) * innovation;
            P = (Matx22d::eye() - K * H) * P;
            P = 0.5 * (P + P.t());
            const double e = normalizedSquaredError(x - xe, P);
            out.neesPerStep[k].add(e, 2);
            out.nees.add(e, 2);
        }
    }
    return out;
}

/** Steps whose NEES averaged over the runs lies in the two-sided 95 % interval of that average. */
double fractionWithin(const LinearRuns& l) {
    int inside = 0;
    for (const ChiSquareMean& m : l.neesPerStep) inside += m.interval().contains(m.mean()) ? 1 : 0;
    return inside / (double)l.neesPerStep.size();
}

TEST(OmniEvalConsistency, consistent_linear_filter_nees_averages_to_the_state_dimension) {
    const int runs = 100, steps = 50;
    const LinearRuns l = runLinearFilter(0.5, runs, steps);
    // Analytic: each NEES is chi2(2), its expectation the state dimension 2; the NIS chi2(1).
    EXPECT_DOUBLE_EQ(l.nees.expectedMean(), 2);
    // The average of one step over the runs lies in the 95 % interval at about 95 % of the steps.
    EXPECT_GE(fractionWithin(l), 0.9);
    // The mean over runs and steps: within the interval of a single step's average (its errors are correlated
    // over time, so the interval of all values would be too narrow; this one is conservative).
    EXPECT_TRUE(chiSquareMeanInterval(2 * runs, runs).contains(l.nees.mean())) << l.nees.mean();
    // Innovations of a consistent filter are white: the interval of all NIS values applies.
    EXPECT_TRUE(l.nis.interval().contains(l.nis.mean())) << l.nis.mean();
}

TEST(OmniEvalConsistency, overconfident_linear_filter_is_flagged) {
    const int runs = 100, steps = 50;
    const LinearRuns l = runLinearFilter(0.5 * 0.1, runs, steps);  // process noise scaled down tenfold
    EXPECT_LT(fractionWithin(l), 0.2);
    EXPECT_GT(l.nees.mean(), chiSquareMeanInterval(2 * runs, runs).upper);
    EXPECT_GT(l.nis.mean(), l.nis.interval().upper);
}

}  // namespace
}  // namespace opencv_test
