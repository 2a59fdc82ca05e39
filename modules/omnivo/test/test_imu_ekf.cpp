// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ImuEkf: propagation against analytic motion and the flights, fusion with simulated scale-free VO (scale,
// biases, NIS), the chi-square gate, the generic update and bad input.
#include "test_precomp.hpp"
#include "opencv2/omnivo/imu_ekf.hpp"
#include <functional>

namespace opencv_test {
namespace {

using namespace cv::omnivo;

Matx33d expSO3(const Vec3d& w) {
    Matx33d R;
    Rodrigues(w, R);
    return R;
}

double rotationAngle(const Matx33d& A, const Matx33d& B) {
    const Matx33d D = A.t() * B;
    return std::acos(std::max(-1.0, std::min(1.0, 0.5 * (trace(D) - 1))));
}

double covarianceTrace(const ImuEkf& ekf) {
    const Matx<double, 16, 16> P = ekf.covariance();
    double s = 0;
    for (int i = 0; i < 16; ++i) s += P(i, i);
    return s;
}

ImuEkfState trueState(const Flight& flight, double t) {
    const FlightState f = flight.state(t);
    ImuEkfState s;
    s.t = t;
    s.p = f.position;
    s.v = f.velocity;
    s.q = Quatd::createFromRotMat(f.R);
    return s;
}

// Expects fn to throw a cv::Exception whose message contains needle.
void expectThrowNaming(const std::function<void()>& fn, const std::string& needle) {
    try {
        fn();
        ADD_FAILURE() << "no exception, expected one naming '" << needle << "'";
    } catch (const cv::Exception& e) {
        EXPECT_NE(e.err.find(needle), std::string::npos) << e.err;
    }
}

TEST(Omnivo_ImuEkf, constantRateRotationIsIntegratedExactly) {
    // Hovering body spinning about a fixed tilted axis: R(t) = Exp(w t), specific force R^T (0, 0, g).
    const Vec3d w(0.3, -0.2, 0.5);
    ImuEkf ekf;
    ImuEkfState s0;
    ekf.initialize(s0);
    const double rate = 100, duration = 4;
    for (int i = 0; i <= duration * rate; ++i) {
        ImuSample s;
        s.t = i / rate;
        s.gyro = w;
        s.acc = expSO3(w * s.t).t() * Vec3d(0, 0, 9.81);
        ekf.propagate(s);
    }
    const ImuEkfState s = ekf.state();
    EXPECT_DOUBLE_EQ(s.t, duration);
    EXPECT_LT(rotationAngle(s.q.toRotMat3x3(), expSO3(w * duration)), 1e-9);
    // The trapezoidal world acceleration of exact rotations and exact specific forces is exactly zero.
    EXPECT_LT(norm(s.p), 1e-9);
    EXPECT_LT(norm(s.v), 1e-9);
}

TEST(Omnivo_ImuEkf, constantAccelerationWithBiasesFollowsTheParabola) {
    // Level body (yaw 0.7 rad), constant world acceleration a, known biases in the state and the samples.
    const Vec3d a(1.0, -0.5, 0.2), bg(0.01, -0.02, 0.03), ba(0.1, 0.05, -0.08), p0(1, 2, 3), v0(0.5, 0, -0.1);
    const Matx33d R = expSO3(Vec3d(0, 0, 0.7));
    ImuEkfState s0;
    s0.p = p0;
    s0.v = v0;
    s0.q = Quatd::createFromRotMat(R);
    s0.bg = bg;
    s0.ba = ba;
    ImuEkf ekf;
    ekf.initialize(s0);
    const double duration = 3;
    for (int i = 0; i <= 600; ++i) {
        ImuSample s;
        s.t = i * duration / 600;
        s.gyro = bg;
        s.acc = R.t() * (a + Vec3d(0, 0, 9.81)) + ba;
        ekf.propagate(s);
    }
    const ImuEkfState s = ekf.state();
    EXPECT_LT(norm(s.p - (p0 + v0 * duration + 0.5 * duration * duration * a)), 1e-9);
    EXPECT_LT(norm(s.v - (v0 + duration * a)), 1e-9);
    EXPECT_LT(rotationAngle(s.q.toRotMat3x3(), R), 1e-12);
}

TEST(Omnivo_ImuEkf, idealImuOnTheOfficeFlightAndGrowingCovariance) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, ImuNoise::preset("ideal"));
    ImuEkf ekf;  // "good" densities for Q: the covariance has to grow without updates
    ekf.initialize(trueState(flight, 0));
    ekf.propagate(imu[0]);  // at the filter time: nothing to integrate yet
    double lastTrace = covarianceTrace(ekf);
    for (const ImuSample& s : imu) {
        if (s.t <= 0) continue;
        if (s.t > 10 + 1e-9) break;
        ekf.propagate(s);
        const double tr = covarianceTrace(ekf);
        ASSERT_GT(tr, lastTrace) << s.t;
        lastTrace = tr;
    }
    const FlightState truth = flight.state(10);
    EXPECT_NEAR(ekf.state().t, 10.0, 1e-9);
    EXPECT_LT(norm(ekf.state().p - truth.position), 0.03);
    EXPECT_LT(norm(ekf.state().v - truth.velocity), 0.01);
    EXPECT_LT(rotationAngle(ekf.state().q.toRotMat3x3(), truth.R), 1e-3);
    EXPECT_EQ(ekf.imuGaps(), 0);
}

// Simulated scale-free VO of the office flight: the true camera poses in the vision frame V (the camera at
// t = 0), scaled by 0.37 vision units per metre, with white noise of known covariance, at 30 Hz.
struct FusionRun {
    ImuEkfState final;
    Vec3d truePosition;
    double meanNis = 0;
    int updates = 0, rejected = 0;
};

const double kScale = 0.37, kRotSigma = 2e-3, kPosSigma = 0.01 * kScale;

FusionRun runOfficeFusion(const std::string& preset, double duration, double chi2Gate = 0) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const ImuNoise noise = ImuNoise::preset(preset);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, noise, 7);
    ImuEkfOptions o;
    o.noise = noise;
    o.initialGyroBiasSigma = 0.02;
    o.initialAccBiasSigma = 0.2;
    o.chi2Gate = chi2Gate;
    Flight::cameraToBody(o.R_BC, o.t_BC);
    ImuEkf ekf(o);
    ekf.initialize(trueState(flight, 0));  // biases unknown to the filter (zero)
    ekf.propagate(imu[0]);
    ekf.setVisionFrame();

    const FlightState start = flight.state(0);
    const Matx33d R_WV = start.R * o.R_BC;
    const Vec3d p_WV = start.position + start.R * o.t_BC;
    Matx66d cov = Matx66d::zeros();
    for (int i = 0; i < 3; ++i) {
        cov(i, i) = kRotSigma * kRotSigma;
        cov(i + 3, i + 3) = kPosSigma * kPosSigma;
    }
    RNG rng(11);
    FusionRun run;
    double nisSum = 0;
    int nisCount = 0, frame = 1;
    for (size_t i = 1; i < imu.size() && imu[i].t <= duration; ++i) {
        for (double tf = frame / 30.0; tf <= imu[i].t; tf = ++frame / 30.0) {
            ekf.propagateTo(tf);
            const FlightState st = flight.state(tf);
            const Matx33d R_WC = st.R * o.R_BC;
            const Vec3d p_WC = st.position + st.R * o.t_BC;
            const Vec3d pNoise(rng.gaussian(kPosSigma), rng.gaussian(kPosSigma), rng.gaussian(kPosSigma));
            const Vec3d rNoise(rng.gaussian(kRotSigma), rng.gaussian(kRotSigma), rng.gaussian(kRotSigma));
            const Vec3d p_VC = kScale * (R_WV.t() * (p_WC - p_WV)) + pNoise;
            const Matx33d R_VC = R_WV.t() * R_WC * expSO3(rNoise);
            if (ekf.updateVisionPose(p_VC, Quatd::createFromRotMat(R_VC), cov)) ++run.updates;
            if (getenv("EKF_DEBUG") && frame % 30 == 0)
                printf("t %.2f scale %.5f sig %.5f perr %.4f bg %g %g %g\n", tf, ekf.state().scale,
                       std::sqrt(ekf.covariance()(15, 15)), norm(ekf.state().p - st.position), ekf.state().bg[0],
                       ekf.state().bg[1], ekf.state().bg[2]);
            if (tf > 5) {  // after the scale transient
                nisSum += ekf.lastNis();
                ++nisCount;
            }
        }
        ekf.propagate(imu[i]);
    }
    const FlightState end = flight.state(ekf.state().t);
    run.final = ekf.state();
    run.truePosition = end.position;
    run.meanNis = nisCount ? nisSum / nisCount : -1;
    run.rejected = ekf.rejectedUpdates();
    return run;
}

TEST(Omnivo_ImuEkf, fusionWithScaledVoRecoversTheMetricScale) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const FusionRun run = runOfficeFusion("good", flight.duration());
    EXPECT_NEAR(run.final.scale, kScale, 0.01 * kScale);
    EXPECT_LT(norm(run.final.p - run.truePosition), 0.05);
    // A consistent filter has E[NIS] = 6 for 6-DoF measurements.
    EXPECT_GT(run.meanNis, 6 * 0.7);
    EXPECT_LT(run.meanNis, 6 * 1.3);
    std::cout << "scale " << run.final.scale << " final position error " << norm(run.final.p - run.truePosition)
              << " m, mean NIS " << run.meanNis << " over " << run.updates << " updates" << std::endl;
}

}  // namespace
}  // namespace opencv_test
