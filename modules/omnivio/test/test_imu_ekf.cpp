// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ImuEkf: propagation against analytic motion and the flights, fusion with simulated scale-free VO (scale,
// biases, NIS), the chi-square gate, the generic update and bad input.
#include "test_precomp.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"
#include <functional>
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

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

Matx33d positionCovariance(const ImuEkf& ekf) {
    const Matx<double, 16, 16> P = ekf.covariance();
    return P.get_minor<3, 3>(0, 0);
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

TEST(Omnivio_ImuEkf, constant_rate_rotation_is_integrated_exactly) {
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
        s.acc = rotationFromVector(w * s.t).t() * Vec3d(0, 0, 9.81);
        ekf.propagate(s);
    }
    const ImuEkfState s = ekf.state();
    EXPECT_DOUBLE_EQ(s.t, duration);
    EXPECT_LT(rotationAngle(s.q.toRotMat3x3(), rotationFromVector(w * duration)), 1e-9);
    // The trapezoidal world acceleration of exact rotations and exact specific forces is exactly zero.
    EXPECT_LT(cv::norm(s.p), 1e-9);
    EXPECT_LT(cv::norm(s.v), 1e-9);
}

TEST(Omnivio_ImuEkf, constant_acceleration_with_biases_follows_the_parabola) {
    // Level body (yaw 0.7 rad), constant world acceleration a, known biases in the state and the samples.
    const Vec3d a(1.0, -0.5, 0.2), bg(0.01, -0.02, 0.03), ba(0.1, 0.05, -0.08), p0(1, 2, 3), v0(0.5, 0, -0.1);
    const Matx33d R = rotationFromVector(Vec3d(0, 0, 0.7));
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
    EXPECT_LT(cv::norm(s.p - (p0 + v0 * duration + 0.5 * duration * duration * a)), 1e-9);
    EXPECT_LT(cv::norm(s.v - (v0 + duration * a)), 1e-9);
    EXPECT_LT(rotationAngle(s.q.toRotMat3x3(), R), 1e-12);
}

TEST(Omnivio_ImuEkf, ideal_imu_on_the_office_flight_and_growing_covariance) {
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
    EXPECT_LT(cv::norm(ekf.state().p - truth.position), 2e-3);  // measured 1e-4 m: trapezoidal rule, 200 Hz
    EXPECT_LT(cv::norm(ekf.state().v - truth.velocity), 0.01);
    EXPECT_LT(rotationAngle(ekf.state().q.toRotMat3x3(), truth.R), 1e-3);
    EXPECT_EQ(ekf.imuGaps(), 0);
    std::cout << "ideal IMU, 10 s: position error " << cv::norm(ekf.state().p - truth.position) << " m, velocity error "
              << cv::norm(ekf.state().v - truth.velocity) << " m/s, covariance trace " << lastTrace << std::endl;
}

// Simulated scale-free VO of the office flight: the true camera poses in the vision frame V (the camera at
// t = 0), scaled by 0.37 vision units per metre, with white noise of known covariance, at 30 Hz.
struct FusionRun {
    ImuEkfState final;
    Vec3d truePosition;
    double meanNis = 0;
    int updates = 0, rejected = 0;
    double positionVarianceAtRestart = -1, positionVarianceAfterRestart = -1;
};

const double kScale = 0.37, kRotSigma = 2e-3, kPosSigma = 0.01 * kScale;

// With restartTime > 0 the VO restarts then: new vision frame (the camera at that time), new scale.
// Covariance of the simulated VO: rotation, then position in vision units (1 cm at scale).
Matx66d voCovariance(double scale) {
    Matx66d cov = Matx66d::zeros();
    const double posSigma = kPosSigma * scale / kScale;
    for (int i = 0; i < 3; ++i) {
        cov(i, i) = kRotSigma * kRotSigma;
        cov(i + 3, i + 3) = posSigma * posSigma;
    }
    return cov;
}

FusionRun runOfficeFusion(const std::string& preset, double duration, double chi2Gate = 0, ImuEkf* out = nullptr,
                          double restartTime = -1, double restartScale = 1, uint64 seed = 7) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const ImuNoise noise = ImuNoise::preset(preset);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, noise, seed);
    ImuEkfOptions o;
    o.noise = noise;
    o.initialGyroBiasSigma = 0.02;
    o.initialAccBiasSigma = 0.2;
    o.chi2Gate = chi2Gate;
    o.scaleRandomWalk = 1e-4;  // the simulated VO keeps one scale
    Flight::cameraToBody(o.R_BC, o.t_BC);
    ImuEkf ekf(o);
    ekf.initialize(trueState(flight, 0));  // biases unknown to the filter (zero)
    ekf.propagate(imu[0]);
    ekf.setVisionFrame();

    const FlightState start = flight.state(0);
    Matx33d R_WV = start.R * o.R_BC;
    Vec3d p_WV = start.position + start.R * o.t_BC;
    double scale = kScale;
    RNG rng(seed + 4);
    FusionRun run;
    double nisSum = 0;
    int nisCount = 0, frame = 1;
    for (size_t i = 1; i < imu.size() && imu[i].t <= duration; ++i) {
        for (double tf = frame / 30.0; tf <= imu[i].t; tf = ++frame / 30.0) {
            ekf.propagateTo(tf);
            const FlightState st = flight.state(tf);
            if (restartTime > 0 && tf >= restartTime && scale == kScale) {
                ekf.setVisionFrame();
                R_WV = st.R * o.R_BC;
                p_WV = st.position + st.R * o.t_BC;
                scale = restartScale;
                run.positionVarianceAtRestart = trace(positionCovariance(ekf));
            }
            const Matx33d R_WC = st.R * o.R_BC;
            const Vec3d p_WC = st.position + st.R * o.t_BC;
            const cv::Vec3d pNoise = rv::gaussianVec3(rng, kPosSigma);
            const cv::Vec3d rNoise = rv::gaussianVec3(rng, kRotSigma);
            const Vec3d p_VC = scale * (R_WV.t() * (p_WC - p_WV)) + (scale / kScale) * pNoise;
            const Matx33d R_VC = R_WV.t() * R_WC * rotationFromVector(rNoise);
            if (ekf.updateVisionPose(p_VC, Quatd::createFromRotMat(R_VC), voCovariance(scale))) ++run.updates;
            if (restartTime > 0 && scale != kScale && run.positionVarianceAfterRestart < 0)
                run.positionVarianceAfterRestart = trace(positionCovariance(ekf));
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
    if (out) *out = ekf;
    return run;
}

TEST(Omnivio_ImuEkf, fusion_with_scaled_vo_recovers_the_metric_scale) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const FusionRun run = runOfficeFusion("good", flight.duration());
    EXPECT_NEAR(run.final.scale, kScale, 0.01 * kScale);
    EXPECT_LT(cv::norm(run.final.p - run.truePosition), 0.05);
    // A consistent filter has E[NIS] = 6 for 6-DoF measurements.
    EXPECT_GT(run.meanNis, 6 * 0.7);
    EXPECT_LT(run.meanNis, 6 * 1.3);
    std::cout << "scale " << run.final.scale << " final position error " << cv::norm(run.final.p - run.truePosition)
              << " m, mean NIS " << run.meanNis << " over " << run.updates << " updates" << std::endl;
}

TEST(Omnivio_ImuEkf, fusion_scale_over_several_seeds) {
    // The same flight with other IMU and VO noise draws: the scale error stays small for every seed, and
    // half of them are within 1 % (the filter starts from scale 1, 170 % off).
    const Flight flight(SceneType::OFFICE_EIGHT);
    std::vector<double> errors;
    for (uint64 seed : {1, 2, 3, 4, 5}) {
        const FusionRun run = runOfficeFusion("good", flight.duration(), 0, nullptr, -1, 1, seed);
        errors.push_back(std::abs(run.final.scale / kScale - 1));
        EXPECT_LT(errors.back(), 0.03) << "seed " << seed;
        EXPECT_LT(cv::norm(run.final.p - run.truePosition), 0.05) << "seed " << seed;
        EXPECT_LT(run.meanNis, 6 * 1.3) << "seed " << seed;
        std::cout << "seed " << seed << ": scale " << run.final.scale << " final position error "
                  << cv::norm(run.final.p - run.truePosition) << " m, mean NIS " << run.meanNis << std::endl;
    }
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.01);  // median
}

TEST(Omnivio_ImuEkf, fusion_with_a_cheap_imu_estimates_the_biases) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const FusionRun run = runOfficeFusion("cheap", flight.duration());
    const ImuNoise cheap = ImuNoise::preset("cheap");
    // The bias walks of the cheap unit move the biases by about 1e-4 sqrt(38) = 6e-4 rad/s and 6e-3 m/s^2
    // over the flight: well inside the tolerances around the initial biases.
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(run.final.bg[i], cheap.gyroBias0[i], 0.2 * std::abs(cheap.gyroBias0[i])) << i;
        EXPECT_NEAR(run.final.ba[i], cheap.accBias0[i], 0.3 * std::abs(cheap.accBias0[i])) << i;
    }
    // No scale assertion here: with this accelerometer noise the scale estimate comes out 10-45 % low (seeds
    // 1-7), an open problem of this filter (an EKF used as a parameter estimator is biased); see the report.
    EXPECT_LT(cv::norm(run.final.p - run.truePosition), 0.1);
    std::cout << "cheap: bg " << run.final.bg << " ba " << run.final.ba << " scale " << run.final.scale
              << " final position error " << cv::norm(run.final.p - run.truePosition) << " m" << std::endl;
}

TEST(Omnivio_ImuEkf, vo_restart_with_a_new_frame_and_scale) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const FusionRun run = runOfficeFusion("good", flight.duration(), 0, nullptr, 19.0, 0.8);
    // The first pose of the new VO run is the camera relative to itself: it says nothing about the world
    // position, which the clone of the vision frame reproduces (a frame taken as exact would shrink the
    // position variance, here by about 10 %, with every restart).
    ASSERT_GT(run.positionVarianceAtRestart, 0);
    EXPECT_NEAR(run.positionVarianceAfterRestart, run.positionVarianceAtRestart, 1e-3 * run.positionVarianceAtRestart);
    EXPECT_NEAR(run.final.scale, 0.8, 0.05 * 0.8);  // from the old scale 0.37, 54 % off
    EXPECT_LT(cv::norm(run.final.p - run.truePosition), 0.05);
    std::cout << "restart: scale " << run.final.scale << " final position error "
              << cv::norm(run.final.p - run.truePosition) << " m, position variance " << run.positionVarianceAtRestart
              << " -> " << run.positionVarianceAfterRestart << std::endl;
}

// A vision keyframe is a change of coordinates: the state, its covariance and the answer to a measurement are
// those of the frame before, given the same pose expressed in the new frame.
TEST(Omnivio_ImuEkf, vision_keyframe_is_a_change_of_coordinates) {
    ImuEkf a;
    runOfficeFusion("good", 8, 0, &a);
    ImuEkf b = a;
    const StampedPose cam = a.cameraPose();
    b.setVisionKeyframe();
    const ImuEkfState sa = a.state(), sb = b.state();
    EXPECT_LT(cv::norm(sa.p - sb.p), 1e-12);
    EXPECT_LT(cv::norm(sa.v - sb.v), 1e-12);
    EXPECT_LT(rotationAngle(sa.q.toRotMat3x3(), sb.q.toRotMat3x3()), 1e-12);
    EXPECT_EQ(sa.scale, sb.scale);
    const Matx<double, 16, 16> Pa = a.covariance(), Pb = b.covariance();
    EXPECT_LT(cv::norm(Pa - Pb, NORM_INF), 1e-9 * cv::norm(Pa, NORM_INF));
    EXPECT_LT(cv::norm(b.visionFrame().position - cam.position), 1e-12);
    EXPECT_LT(rotationAngle(b.visionFrame().rotation(), cam.rotation()), 1e-12);

    // The clone is the camera pose itself: a VO pose of the new frame at once carries no information (zero
    // gain), whatever it says; the NIS is that of the measurement noise alone.
    Matx66d cov = Matx66d::eye() * 1e-4;
    const Vec3d offset(0.01, -0.02, 0.005);
    ASSERT_TRUE(b.updateVisionPose(offset, Quatd(1, 0, 0, 0), cov));
    EXPECT_NEAR(b.lastNis(), offset.dot(offset) / 1e-4, 1e-6 * b.lastNis());
    EXPECT_LT(cv::norm(b.state().p - sb.p), 1e-9);
    EXPECT_LT(std::abs(b.state().scale - sb.scale), 1e-12);
}

// The VO as relative updates: each pose is measured against the last keyframe, with white noise on that
// relative pose, so the VO's own trajectory (the keyframe poses chained) drifts like a random walk. The filter
// clones every keyframe and stays consistent: the metric scale, a position error within its covariance, NIS.
TEST(Omnivio_ImuEkf, relative_updates_against_cloned_keyframes_follow_a_drifting_vo) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const ImuNoise noise = ImuNoise::preset("good");
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, noise, 11);
    ImuEkfOptions o;
    o.noise = noise;
    o.initialGyroBiasSigma = 0.02;
    o.initialAccBiasSigma = 0.2;
    o.scaleRandomWalk = 1e-4;
    Flight::cameraToBody(o.R_BC, o.t_BC);
    ImuEkf ekf(o);
    ekf.initialize(trueState(flight, 0));
    ekf.propagate(imu[0]);
    ekf.setVisionFrame();
    FlightState key = flight.state(0);
    RNG rng(5);
    double nisSum = 0, chainedDrift = 0;
    int nisCount = 0, frame = 1, keyframes = 0;
    // Relative-pose noise of a window VO against its fixed keyframe: 0.5 mrad, 2 mm.
    const double rotSigma = 5e-4, posSigma = 2e-3 * kScale;
    Matx66d cov = Matx66d::zeros();
    for (int k = 0; k < 3; ++k) {
        cov(k, k) = rotSigma * rotSigma;
        cov(3 + k, 3 + k) = posSigma * posSigma;
    }
    Matx33d voR = Matx33d::eye();  // the VO's own (chained) keyframe pose in the first vision frame, metres
    Vec3d voP;
    for (size_t i = 1; i < imu.size(); ++i) {
        for (double tf = frame / 30.0; tf <= imu[i].t; tf = ++frame / 30.0) {
            ekf.propagateTo(tf);
            const FlightState st = flight.state(tf);
            const Matx33d R_KC = (key.R * o.R_BC).t() * (st.R * o.R_BC);
            const Vec3d p_KC = (key.R * o.R_BC).t() * (st.position + st.R * o.t_BC - key.position - key.R * o.t_BC);
            const cv::Vec3d pNoise = rv::gaussianVec3(rng, posSigma);
            const cv::Vec3d rNoise = rv::gaussianVec3(rng, rotSigma);
            const Matx33d measR = R_KC * rotationFromVector(rNoise);
            const Vec3d measP = kScale * p_KC + pNoise;
            ASSERT_TRUE(ekf.updateVisionPose(measP, Quatd::createFromRotMat(measR), cov));
            if (tf > 5) {
                nisSum += ekf.lastNis();
                ++nisCount;
            }
            // A keyframe: its measured pose is where the VO goes on from. As in OmniVisualOdometry, the filter
            // takes the poses relative to keyframes once the scale is known (a relative pose with a scale 2.7 times
            // off, as here at the start, linearises too far from the truth).
            const double scaleSigma = std::sqrt(ekf.covariance()(15, 15));
            if (frame % 6 == 0 && (keyframes > 0 || scaleSigma < 0.05)) {
                voP += voR * (measP * (1 / kScale));
                voR = voR * measR;
                ekf.setVisionKeyframe();
                key = st;
                ++keyframes;
            }
        }
        ekf.propagate(imu[i]);
    }
    const FlightState end = flight.state(ekf.state().t);
    const FlightState start = flight.state(0);
    const Vec3d trueVo = (start.R * o.R_BC).t() * (key.position + key.R * o.t_BC - start.position - start.R * o.t_BC);
    chainedDrift = cv::norm(voP - trueVo);
    const double error = cv::norm(ekf.state().p - end.position);
    const double sigma = std::sqrt(trace(positionCovariance(ekf)));
    const double meanNis = nisSum / nisCount;
    EXPECT_GT(chainedDrift, 0.02);  // the chained VO has drifted (metres); the filter knows its position drifts too
    EXPECT_GT(sigma, 0.01);
    EXPECT_LT(error, 3 * sigma);
    EXPECT_NEAR(ekf.state().scale, kScale, 0.01 * kScale);
    EXPECT_GT(meanNis, 6 * 0.7);
    EXPECT_LT(meanNis, 6 * 1.3);
    std::cout << keyframes << " keyframes: chained VO drift " << chainedDrift << " m, fused error " << error
              << " m (sigma " << sigma << "), scale " << ekf.state().scale << ", mean NIS " << meanNis << std::endl;
}

TEST(Omnivio_ImuEkf, vo_positions_near_the_origin_of_the_vision_frame_are_not_fused) {
    ImuEkf ekf;  // minVisionBaseline 50: positions count from 50 sigmas = 0.5 vision units on
    ekf.initialize(ImuEkfState());
    ImuSample s;
    s.acc = Vec3d(0, 0, 9.81);
    ekf.propagate(s);
    ekf.setVisionFrame();
    ekf.propagateTo(2.0);                 // hovering, but with the initial velocity sigma the body may have moved
    Matx66d cov = Matx66d::eye() * 1e-4;  // position sigma 0.01
    const ImuEkfState before = ekf.state();
    EXPECT_TRUE(ekf.updateVisionPose(Vec3d(0.3, 0, 0), Quatd(1, 0, 0, 0), cov));
    EXPECT_EQ(ekf.state().scale, before.scale);
    EXPECT_EQ(cv::norm(ekf.state().p - before.p), 0.0);
    EXPECT_TRUE(ekf.updateVisionPose(Vec3d(0.6, 0, 0), Quatd(1, 0, 0, 0), cov));
    EXPECT_GT(ekf.state().p[0], 0.01);  // now fused: the body moves towards the VO position
    // And from then on for this vision frame, also close to its origin again.
    const double x = ekf.state().p[0];
    EXPECT_TRUE(ekf.updateVisionPose(Vec3d(0.0, 0, 0), Quatd(1, 0, 0, 0), cov));
    EXPECT_LT(ekf.state().p[0], x);
}

TEST(Omnivio_ImuEkf, chi_square_gate_rejects_a_gross_outlier) {
    ImuEkf ekf;
    const FusionRun run = runOfficeFusion("good", 8, 22.46, &ekf);
    EXPECT_LE(run.rejected, 3);  // 99.9 % gate: about one in a thousand consistent updates
    const int before = ekf.rejectedUpdates();
    const ImuEkfState s0 = ekf.state();
    // The VO claims the camera is half a metre (in metres) off its true place with 1 cm confidence.
    const ImuEkfOptions& o = ekf.options();
    const StampedPose V = ekf.visionFrame(), cam = ekf.cameraPose();
    const Matx33d R_VW = V.rotation().t();
    const Vec3d p_VC = s0.scale * (R_VW * (cam.position - V.position)) + Vec3d(0.5 * s0.scale, 0, 0);
    const Matx66d cov = voCovariance(kScale);
    EXPECT_FALSE(ekf.updateVisionPose(p_VC, Quatd::createFromRotMat(R_VW * cam.rotation()), cov));
    EXPECT_EQ(ekf.rejectedUpdates(), before + 1);
    EXPECT_GT(ekf.lastNis(), 22.46);
    EXPECT_EQ(cv::norm(ekf.state().p - s0.p), 0.0);  // a rejected update leaves the state alone
    // The same pose without the offset passes.
    const Vec3d p_good = s0.scale * (R_VW * (cam.position - V.position));
    EXPECT_TRUE(ekf.updateVisionPose(p_good, Quatd::createFromRotMat(R_VW * cam.rotation()), cov));
    EXPECT_EQ(ekf.rejectedUpdates(), before + 1);
    (void)o;
}

TEST(Omnivio_ImuEkf, generic_update_is_the_kalman_formula) {
    // Position prior N(p0, I), measurement z = p + n with n ~ N(0, I): posterior mean (p0 + z) / 2, variance 1/2.
    ImuEkfOptions o;
    o.initialPositionSigma = 1;
    ImuEkf ekf(o);
    ImuEkfState s;
    s.p = Vec3d(1, 2, 3);
    ekf.initialize(s);
    const Vec3d z(2, 0, 5);
    Mat H = Mat::zeros(3, 16, CV_64F);
    H(Rect(0, 0, 3, 3)) = Mat::eye(3, 3, CV_64F) * 1.0;
    const Vec3d r = z - s.p;
    EXPECT_TRUE(ekf.update(Mat(r), H, Mat::eye(3, 3, CV_64F)));
    EXPECT_LT(cv::norm(ekf.state().p - 0.5 * (s.p + z)), 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(ekf.covariance()(i, i), 0.5, 1e-12);
    EXPECT_NEAR(ekf.lastNis(), r.dot(r) / 2, 1e-12);  // S = P + R = 2 I
    // Velocity is uncorrelated with position here and stays put.
    EXPECT_EQ(cv::norm(ekf.state().v), 0.0);
}

TEST(Omnivio_ImuEkf, generic_update_in_vision_mode_is_the_kalman_formula_on_the_public_state) {
    // With a vision frame the filter keeps position and velocity in vision units; update() and covariance()
    // still use the world error state, so the public covariance must follow P - P H^T S^-1 H P exactly.
    ImuEkf ekf;
    runOfficeFusion("good", 6, 0, &ekf);
    ASSERT_TRUE(ekf.hasVisionFrame());
    const Matx<double, 16, 16> P0 = ekf.covariance();
    const ImuEkfState s0 = ekf.state();
    Mat H = Mat::zeros(3, 16, CV_64F);
    H(Rect(3, 0, 3, 3)) = Mat::eye(3, 3, CV_64F) * 1.0;  // a velocity sensor (wheel odometry, say)
    const Mat R = Mat::eye(3, 3, CV_64F) * 1e-4;
    // Tiny, as the map to the public state moves with the correction (a 1 mm/s residual moves the scale by 1e-5).
    const Vec3d r(2e-9, -1e-9, 5e-10);
    ASSERT_TRUE(ekf.update(Mat(r), H, R));
    const Mat P0m(P0), Hm = H;
    const Mat S = Hm * P0m * Hm.t() + R;
    const Mat K = P0m * Hm.t() * S.inv();
    const Mat expectedP = P0m - K * Hm * P0m;
    const Mat dx = K * Mat(r);
    EXPECT_LT(cvtest::norm(Mat(ekf.covariance()), expectedP, NORM_INF), 1e-6 * cvtest::norm(P0m, NORM_INF));
    const Vec3d dv = ekf.state().v - s0.v, dp = ekf.state().p - s0.p;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(dp[i], dx.at<double>(i), 1e-3 * cv::norm(dx)) << i;
        EXPECT_NEAR(dv[i], dx.at<double>(3 + i), 1e-3 * cv::norm(dx)) << i;
    }
    EXPECT_NEAR(std::log(ekf.state().scale / s0.scale), dx.at<double>(15), 1e-3 * cv::norm(dx));
}

TEST(Omnivio_ImuEkf, initialisation_at_rest_finds_roll_pitch_and_gyro_bias) {
    const Matx33d R =
        rotationFromVector(Vec3d(0, 0.1, 0)) * rotationFromVector(Vec3d(-0.2, 0, 0));  // pitch 0.1, roll -0.2
    const Vec3d bias(0.01, -0.02, 0.005);
    std::vector<ImuSample> samples;
    RNG rng(3);
    for (int i = 0; i < 400; ++i) {
        ImuSample s;
        s.t = 0.005 * i;
        s.gyro = bias + rv::gaussianVec3(rng, 0.01);
        s.acc = R.t() * Vec3d(0, 0, 9.81) + rv::gaussianVec3(rng, 0.03);
        samples.push_back(s);
    }
    ImuEkf ekf;
    ekf.initializeAtRest(samples);
    ASSERT_TRUE(ekf.isInitialized());
    const ImuEkfState s = ekf.state();
    EXPECT_EQ(s.t, samples.back().t);
    EXPECT_LT(rotationAngle(s.q.toRotMat3x3(), R), 3e-3);  // noise 0.03 / 9.81 / sqrt(400)-ish, plus margin
    EXPECT_LT(cv::norm(s.bg - bias), 3e-3);
    // Yaw 0 means the x axis of the body projects onto the world x axis.
    const Vec3d xAxis = s.q.toRotMat3x3() * Vec3d(1, 0, 0);
    EXPECT_NEAR(std::atan2(xAxis[1], xAxis[0]), 0.0, 1e-12);
    // The last sample is the start of the next step: a sample at the same time is refused.
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagate(samples.back()); }, "does not increase"));

    std::vector<ImuSample> falling = samples, spinning = samples;
    for (ImuSample& f : falling) f.acc *= 0.5;
    for (size_t i = 0; i < spinning.size(); ++i) spinning[i].gyro[2] += (i % 2 ? 0.5 : -0.5);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initializeAtRest(falling); }, "not at rest"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initializeAtRest(spinning); }, "not at rest"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initializeAtRest(std::vector<ImuSample>()); }, "samples is empty"));
}

TEST(Omnivio_ImuEkf, imu_gaps_are_integrated_and_counted) {
    ImuEkf ekf;
    ekf.initialize(ImuEkfState());
    ImuSample s;
    s.acc = Vec3d(0, 0, 9.81);
    for (double t : {0.0, 0.005, 0.01, 0.3, 0.305}) {
        s.t = t;
        ekf.propagate(s);
    }
    EXPECT_EQ(ekf.imuGaps(), 1);
    EXPECT_DOUBLE_EQ(ekf.state().t, 0.305);
    EXPECT_LT(cv::norm(ekf.state().p), 1e-12);  // still hovering
}

TEST(Omnivio_ImuEkf, bad_input_throws_naming_the_parameter) {
    using Mutator = std::function<void(ImuEkfOptions&)>;
    const std::vector<std::pair<std::string, Mutator>> badOptions = {
        {"noise.gyroNoise", [](ImuEkfOptions& o) { o.noise.gyroNoise = -1; }},
        {"noise.gyroBiasWalk", [](ImuEkfOptions& o) { o.noise.gyroBiasWalk = NAN; }},
        {"noise.accNoise", [](ImuEkfOptions& o) { o.noise.accNoise = -1e-3; }},
        {"noise.accBiasWalk", [](ImuEkfOptions& o) { o.noise.accBiasWalk = INFINITY; }},
        {"R_BC", [](ImuEkfOptions& o) { o.R_BC = Matx33d::eye() * 2.0; }},
        {"R_BC", [](ImuEkfOptions& o) { o.R_BC = Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1); }},  // reflection
        {"t_BC", [](ImuEkfOptions& o) { o.t_BC = Vec3d(0, NAN, 0); }},
        {"gravity", [](ImuEkfOptions& o) { o.gravity = 0; }},
        {"scaleRandomWalk", [](ImuEkfOptions& o) { o.scaleRandomWalk = -1; }},
        {"initialScaleSigma", [](ImuEkfOptions& o) { o.initialScaleSigma = 0; }},
        {"initialPositionSigma", [](ImuEkfOptions& o) { o.initialPositionSigma = -1; }},
        {"initialVelocitySigma", [](ImuEkfOptions& o) { o.initialVelocitySigma = -1; }},
        {"initialAttitudeSigma", [](ImuEkfOptions& o) { o.initialAttitudeSigma = NAN; }},
        {"initialYawSigma", [](ImuEkfOptions& o) { o.initialYawSigma = -1; }},
        {"initialGyroBiasSigma", [](ImuEkfOptions& o) { o.initialGyroBiasSigma = -1; }},
        {"initialAccBiasSigma", [](ImuEkfOptions& o) { o.initialAccBiasSigma = -1; }},
        {"chi2Gate", [](ImuEkfOptions& o) { o.chi2Gate = -5; }},
        {"maxImuGap", [](ImuEkfOptions& o) { o.maxImuGap = 0; }},
        {"minVisionBaseline", [](ImuEkfOptions& o) { o.minVisionBaseline = -1; }},
    };
    for (const auto& bad : badOptions) {
        ImuEkfOptions o;
        bad.second(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "ImuEkfOptions." + bad.first));
        EXPECT_TRUE(throwsCvErrorNaming([&] { ImuEkf ekf(o); }, bad.first));
    }
    ASSERT_NO_THROW(ImuEkfOptions().validate());

    // Before initialisation.
    ImuEkf ekf;
    EXPECT_FALSE(ekf.isInitialized());
    ImuSample s;
    s.acc = Vec3d(0, 0, 9.81);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagate(s); }, "not initialised"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.setVisionFrame(); }, "not initialised"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(1, 0, 0, 0), Matx66d::eye()); },
                                    "not initialised"));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { ekf.update(Mat::zeros(1, 1, CV_64F), Mat::zeros(1, 16, CV_64F), Mat::eye(1, 1, CV_64F)); },
        "not initialised"));

    // Bad states.
    ImuEkfState bad;
    bad.scale = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initialize(bad); }, "state.scale"));
    bad = ImuEkfState();
    bad.q = Quatd(0, 0, 0, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initialize(bad); }, "state.q"));
    bad = ImuEkfState();
    bad.v = Vec3d(NAN, 0, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.initialize(bad); }, "state.v"));

    // Time order and samples.
    ekf.initialize(ImuEkfState());
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagateTo(0.1); }, "no IMU sample"));
    s.t = 0.01;
    ekf.propagate(s);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagate(s); }, "does not increase"));
    s.t = 0.005;
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagate(s); }, "does not increase"));
    s.t = 0.02;
    s.gyro = Vec3d(NAN, 0, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagate(s); }, "not finite"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.propagateTo(0.0); }, "t = "));
    EXPECT_DOUBLE_EQ(ekf.state().t, 0.01);  // nothing changed

    // Vision updates.
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(1, 0, 0, 0), Matx66d::eye()); },
                                    "setVisionFrame"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.setVisionKeyframe(); }, "setVisionFrame"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.setVisionFrame(-1); }, "initialScale"));
    ekf.setVisionFrame();
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(NAN, 0, 0), Quatd(1, 0, 0, 0), Matx66d::eye()); },
                                    "p_VC"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(0, 0, 0, 0), Matx66d::eye()); }, "q_VC"));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(NAN, 0, 0, 0), Matx66d::eye()); }, "q_VC"));
    Matx66d notPd = Matx66d::eye();
    notPd(2, 2) = -1;
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(1, 0, 0, 0), notPd); }, "positive definite"));
    Matx66d asym = Matx66d::eye();
    asym(0, 1) = 0.5;
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(1, 0, 0, 0), asym); }, "symmetric"));
    Matx66d nanCov = Matx66d::eye();
    nanCov(4, 4) = NAN;
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.updateVisionPose(Vec3d(), Quatd(1, 0, 0, 0), nanCov); }, "covariance"));

    // Generic update shapes and values.
    const Mat r1 = Mat::zeros(1, 1, CV_64F), H1 = Mat::zeros(1, 16, CV_64F), R1 = Mat::eye(1, 1, CV_64F);
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(Mat(), H1, R1); }, "residual"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(Mat::zeros(1, 2, CV_64F), H1, R1); }, "residual must be m x 1"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(r1, Mat::zeros(1, 15, CV_64F), R1); }, "H must be 1 x 16"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(r1, H1, Mat::eye(2, 2, CV_64F)); }, "R must be 1 x 1"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(r1, H1, -R1); }, "positive definite"));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { ekf.update(Mat(1, 1, CV_64F, Scalar(NAN)), H1, R1); }, "residual must be finite"));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { ekf.update(r1, Mat(1, 16, CV_64F, Scalar(INFINITY)), R1); }, "H must be finite"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { ekf.update(r1, Mat::zeros(1, 16, CV_8U), R1); }, "H must be"));
}

}  // namespace
}  // namespace opencv_test
