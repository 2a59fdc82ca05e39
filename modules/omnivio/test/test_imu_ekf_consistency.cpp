// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Consistency of ImuEkf (issue #19): the NEES of ekfNees() and the NIS of ImuEkf::lastUpdate() / updateObserver over
// Monte Carlo runs of the office flight's IMU with position fixes, against the chi-square 95 % intervals; a filter
// told a tenfold smaller IMU noise is flagged; two seconds without fixes (the blackout of issue #17) stay consistent.
#include "test_precomp.hpp"
#include "opencv2/omnivio/ekf_consistency.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

constexpr double kFixSigma = 0.02;  // position fix noise (m), 10 Hz
constexpr double kDuration = 10;    // s of the office flight

struct EkfRuns {
    std::vector<double> times;               // the times of the NEES samples (10 Hz)
    std::vector<ChiSquareMean> neesPerTime;  // 9-dof NEES over the runs at each time
    ChiSquareMean nis;                       // every update's NIS
    int observed = 0;                        // updates the observer saw
};

/** runs filters on independent IMU noise and initial errors drawn from the filter's own prior; the filter
    assumes the IMU noise densities and the fix sigma times noiseScale; no fixes in [gapStart, gapEnd). */
EkfRuns runFilters(int runs, double noiseScale, double gapStart = -1, double gapEnd = -1) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    ImuEkfOptions o;
    o.initialPositionSigma = 0.01;
    o.initialYawSigma = 0.02;
    o.noise = ImuNoise::preset("good");
    o.noise.gyroNoise *= noiseScale;
    o.noise.gyroBiasWalk *= noiseScale;
    o.noise.accNoise *= noiseScale;
    o.noise.accBiasWalk *= noiseScale;
    EkfRuns out;
    o.updateObserver = [&out](const ImuEkfUpdate&) { ++out.observed; };
    const int fixEvery = 20;  // samples at 200 Hz
    for (int run = 0; run < runs; ++run) {
        RNG rng(1000 + run);
        ImuNoise truthNoise = ImuNoise::preset("good");
        truthNoise.gyroBias0 = rv::gaussianVec3(rng, o.initialGyroBiasSigma);  // the filter's prior: 0 +- sigma
        truthNoise.accBias0 = rv::gaussianVec3(rng, o.initialAccBiasSigma);
        const std::vector<ImuSample> imu = synthesizeImu(flight, 200, truthNoise, 2000 + run);
        // The estimate's initial errors drawn from the prior (true = estimate + error; attitude errors in the
        // body frame, roll/pitch and yaw sigmas world-frame as the filter's covariance).
        const FlightState s0 = flight.state(imu[0].t);
        const Vec3d worldTilt =
            rv::gaussianVec(rng, Vec3d(o.initialAttitudeSigma, o.initialAttitudeSigma, o.initialYawSigma));
        ImuEkfState init;
        init.t = imu[0].t;
        init.p = s0.position - rv::gaussianVec3(rng, o.initialPositionSigma);
        init.v = s0.velocity - rv::gaussianVec3(rng, o.initialVelocitySigma);
        init.q = Quatd::createFromRotMat(s0.R * rotationFromVector(-(s0.R.t() * worldTilt)));
        ImuEkf ekf(o);
        ekf.initialize(init);
        int step = 0;
        for (size_t k = 0; k < imu.size() && imu[k].t <= kDuration; ++k) {
            ekf.propagate(imu[k]);
            if (k == 0 || k % fixEvery != 0) continue;
            const FlightState st = flight.state(imu[k].t);
            const bool inGap = imu[k].t >= gapStart && imu[k].t < gapEnd;
            if (!inGap) {
                const Vec3d z = st.position + rv::gaussianVec3(rng, kFixSigma);
                const Vec3d r = z - ekf.state().p;
                Mat H = Mat::zeros(3, ImuEkf::kErrorDim, CV_64F);
                H(Rect(0, 0, 3, 3)) = Mat::eye(3, 3, CV_64F);
                const double told = kFixSigma * noiseScale;
                ekf.update(Mat(r), H, Mat::eye(3, 3, CV_64F) * (told * told));
                const ImuEkfUpdate& u = ekf.lastUpdate();
                EXPECT_EQ(u.dof, 3);
                EXPECT_DOUBLE_EQ(u.t, imu[k].t);
                out.nis.add(u.nis, u.dof);
            }
            const EkfNees e = ekfNees(ekf.state(), ekf.covariance(), st.position, st.R, st.velocity);
            if ((int)out.neesPerTime.size() <= step) {
                out.neesPerTime.emplace_back();
                out.times.push_back(imu[k].t);
            }
            out.neesPerTime[step++].add(e.pose, 9);
        }
    }
    return out;
}

/** Fraction of the times (from `from` s on) whose run-averaged NEES lies in its 95 % interval. */
double fractionWithin(const EkfRuns& r, double from = 0, double to = 1e9) {
    int inside = 0, n = 0;
    for (size_t i = 0; i < r.times.size(); ++i) {
        if (r.times[i] < from || r.times[i] > to) continue;
        const ChiSquareMean& m = r.neesPerTime[i];
        inside += m.interval().contains(m.mean()) ? 1 : 0;
        ++n;
    }
    return n ? inside / (double)n : 0.0;
}

TEST(Omnivio_ImuEkfConsistency, nees_and_nis_within_the_95_percent_intervals) {
    const int runs = 40;
    const EkfRuns r = runFilters(runs, 1.0);
    ASSERT_EQ(r.times.size(), 100u);  // 10 Hz over 10 s (0.1-10.0)
    // Expected 95 %. The run averages are correlated over time (each run's error changes slowly), so a few runs
    // move many consecutive times together: measured 88 % (the misses at 0.1-0.3 s just above, at 8.6-9.7 s just
    // below the interval; the mean 8.50 of 9: the filter is slightly conservative).
    EXPECT_GE(fractionWithin(r), 0.8);
    std::printf("consistent: NEES in the interval at %.0f %% of the times\n", 100 * fractionWithin(r));
    // The time average of the run averages: within the interval of one time's average (conservative).
    double mean = 0;
    for (const ChiSquareMean& m : r.neesPerTime) mean += m.mean() / r.neesPerTime.size();
    EXPECT_TRUE(chiSquareMeanInterval(9.0 * runs, runs).contains(mean)) << mean;
    std::printf("consistent: time-averaged NEES %.2f (expected 9), mean NIS %.3f (expected 3) over %d fixes\n", mean,
                r.nis.mean(), r.nis.count);
    EXPECT_TRUE(r.nis.interval().contains(r.nis.mean())) << r.nis.mean() << " expected " << r.nis.expectedMean();
    EXPECT_EQ(r.observed, r.nis.count);  // the observer saw every update
}

TEST(Omnivio_ImuEkfConsistency, two_seconds_without_fixes_stay_consistent) {
    // Issue #17: after 2 s of propagation without vision the fused EKF was overconfident. The propagation itself
    // is not: the NEES at the end of a 2 s gap in the fixes is within its interval.
    const int runs = 25;
    const EkfRuns r = runFilters(runs, 1.0, 4.0, 6.0);
    EXPECT_GE(fractionWithin(r, 4.0, 6.0), 0.85);
    std::printf("2 s without fixes: NEES in the interval at %.0f %% of the times in the gap\n",
                100 * fractionWithin(r, 4.0, 6.0));
    for (size_t i = 0; i < r.times.size(); ++i)
        if (std::abs(r.times[i] - 5.9) < 1e-6)
            EXPECT_LT(r.neesPerTime[i].mean(), r.neesPerTime[i].interval().upper) << r.neesPerTime[i].mean();
}

TEST(Omnivio_ImuEkfConsistency, overconfident_filter_is_flagged) {
    const int runs = 25;
    const EkfRuns r = runFilters(runs, 0.1);  // the IMU noise densities and the fix noise told ten times too small
    EXPECT_LT(fractionWithin(r), 0.5);
    double mean = 0;
    for (const ChiSquareMean& m : r.neesPerTime) mean += m.mean() / r.neesPerTime.size();
    std::printf("overconfident: NEES in the interval at %.0f %% of the times, mean %.2f, NIS %.2f\n",
                100 * fractionWithin(r), mean, r.nis.mean());
    EXPECT_GT(mean, chiSquareMeanInterval(9.0 * runs, runs).upper);
}

TEST(Omnivio_ImuEkfConsistency, nees_against_a_hand_computed_case) {
    ImuEkfState est;
    est.p = Vec3d(1, 2, 3);
    est.v = Vec3d(0.1, 0, 0);
    Matx<double, 16, 16> P = Matx<double, 16, 16>::eye() * 0.01;
    P(0, 0) = 0.04;
    const Matx33d Rt = rotationFromVector(Vec3d(0, 0, 0.05));
    const EkfNees e = ekfNees(est, P, Vec3d(1.2, 2, 3), Rt, Vec3d(0.1, 0.1, 0));
    EXPECT_NEAR(e.position, 0.2 * 0.2 / 0.04, 1e-12);
    EXPECT_NEAR(e.velocity, 0.1 * 0.1 / 0.01, 1e-12);
    EXPECT_NEAR(e.attitude, 0.05 * 0.05 / 0.01, 1e-12);
    EXPECT_NEAR(e.pose, e.position + e.velocity + e.attitude, 1e-12);  // P block-diagonal here
    EXPECT_NEAR(e.positionError, 0.2, 1e-12);
    EXPECT_NEAR(e.attitudeError, 0.05, 1e-12);
}

TEST(Omnivio_ImuEkfConsistency, bad_input_is_named) {
    const ImuEkfState est;
    const Matx<double, 16, 16> P = Matx<double, 16, 16>::eye();
    const Matx33d I = Matx33d::eye();
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekfNees(est, P, Vec3d(std::nan(""), 0, 0), I, Vec3d()); }, "truePosition"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekfNees(est, P, Vec3d(), I, Vec3d(0, INFINITY, 0)); }, "trueVelocity"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekfNees(est, P, Vec3d(), I * 2, Vec3d()); }, "trueRotation"));
    Matx<double, 16, 16> zeroPosition = P;
    for (int i = 0; i < 3; ++i) zeroPosition(i, i) = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekfNees(est, zeroPosition, Vec3d(), I, Vec3d()); }, "position block"));
    ImuEkfState badQ;
    badQ.q = Quatd(0, 0, 0, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekfNees(badQ, P, Vec3d(), I, Vec3d()); }, "estimate.q"));
}

TEST(Omnivio_ImuEkfConsistency, last_update_counts_and_records_the_gate) {
    ImuEkfOptions o;
    o.chi2Gate = 7.81;  // 95 % for 3 dof
    ImuEkf ekf(o);
    EXPECT_EQ(ekf.lastUpdate().index, -1);
    ImuEkfState s;
    ekf.initialize(s);
    Mat H = Mat::zeros(3, ImuEkf::kErrorDim, CV_64F);
    H(Rect(3, 0, 3, 3)) = Mat::eye(3, 3, CV_64F);  // velocity, sigma 0.05 a priori
    const Mat R = Mat::eye(3, 3, CV_64F) * 0.05 * 0.05;
    EXPECT_TRUE(ekf.update(Mat(Vec3d(0.05, 0, 0)), H, R));
    EXPECT_EQ(ekf.lastUpdate().index, 0);
    EXPECT_NEAR(ekf.lastUpdate().nis, 0.05 * 0.05 / (2 * 0.05 * 0.05), 1e-12);  // r^2 / (P + R)
    EXPECT_TRUE(ekf.lastUpdate().accepted);
    EXPECT_FALSE(ekf.update(Mat(Vec3d(1, 0, 0)), H, R));
    EXPECT_EQ(ekf.lastUpdate().index, 1);
    EXPECT_EQ(ekf.lastUpdate().dof, 3);
    EXPECT_FALSE(ekf.lastUpdate().accepted);
    EXPECT_DOUBLE_EQ(ekf.lastUpdate().nis, ekf.lastNis());
}

}  // namespace
}  // namespace opencv_test
