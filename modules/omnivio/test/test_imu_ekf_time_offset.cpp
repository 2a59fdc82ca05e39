// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ImuEkf with the camera-IMU time offset as a state (ImuEkfOptions::estimateTimeOffset, issue #19): the IMU of
// the office flight rendered by omnisim with known offsets, exact camera poses of unknown scale, the estimate
// against the offset the IMU was rendered with; the fixed-offset option and bad option values.
#include "test_precomp.hpp"
#include "opencv2/omnivio/imu_ekf.hpp"

namespace opencv_test {
namespace {

const double kVoScale = 0.37;  // vision units per metre of the simulated VO

struct OffsetRun {
    double offset = 0, sigma = 0;  // the filter's t_d and its sigma at the end (s)
    double positionError = 0;      // final body position error (m)
    double scale = 0;
    double meanNis = 0;  // of the vision updates after the first 5 s
};

/** The office flight: IMU rendered by omnisim with `trueOffset` (IMU time = true time + offset; "good" noise),
    camera poses at 30 Hz on the camera clock (the true time), exact and of scale kVoScale, fed as the facade does:
    the IMU up to the frame's stamp (lookahead: plus the offset estimate if positive), the filter propagated to
    the stamp if it is not there yet, the update at the stamp. keyframeEvery > 0: relative updates against a
    keyframe cloned every that many frames once the scale is known (OmniVisualOdometry's default); 0: absolute. */
OffsetRun runWithOffset(double trueOffset, const ImuEkfOptions& base, int keyframeEvery, bool lookahead = true,
                        uint64 seed = 3) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    ImuEkfOptions o = base;
    o.noise = ImuNoise::preset("good");
    o.initialGyroBiasSigma = 0.02;
    o.initialAccBiasSigma = 0.2;
    o.scaleRandomWalk = 1e-4;
    Flight::cameraToBody(o.R_BC, o.t_BC);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, o.noise, seed, trueOffset);
    ImuEkf ekf(o);
    const FlightState start = flight.state(0);
    ImuEkfState s0;
    s0.t = imu[0].t;  // the first sample, at true time 0
    s0.p = start.position;
    s0.v = start.velocity;
    s0.q = Quatd::createFromRotMat(start.R);
    ekf.initialize(s0);
    ekf.propagate(imu[0]);
    ekf.setVisionFrame(0, 0.0);  // V: the camera at true time 0 (its stamp), when the first sample was taken

    // Exact poses still need a covariance: that of a good window VO (0.1 mrad, 0.5 mm).
    Matx66d cov = Matx66d::zeros();
    for (int k = 0; k < 3; ++k) {
        cov(k, k) = 1e-4 * 1e-4;
        cov(3 + k, 3 + k) = std::pow(5e-4 * kVoScale, 2);
    }
    FlightState key = start;  // the camera pose the VO's poses are given against
    int keyframes = 0, nisCount = 0;
    double nisSum = 0;
    size_t next = 1;  // the next IMU sample to feed
    for (int frame = 1; frame / 30.0 <= flight.duration(); ++frame) {
        const double tf = frame / 30.0;
        // As omnivo_run: the IMU up to the stamp (lookahead: plus a positive offset estimate), then the frame.
        const double until = tf + (lookahead ? std::max(0.0, ekf.timeOffset()) : 0.0);
        for (; next < imu.size() && imu[next].t <= until; ++next) ekf.propagate(imu[next]);
        if (next == imu.size()) break;
        if (tf + ekf.timeOffset() < imu[0].t) continue;  // before the first IMU sample (a negative offset)
        if (tf > ekf.state().t) ekf.propagateTo(tf);
        const FlightState st = flight.state(tf);
        const Matx33d R_WK = key.R * o.R_BC;
        const Matx33d R_KC = R_WK.t() * (st.R * o.R_BC);
        const Vec3d p_KC = kVoScale * (R_WK.t() * (st.position + st.R * o.t_BC - key.position - key.R * o.t_BC));
        ekf.updateVisionPose(p_KC, Quatd::createFromRotMat(R_KC), cov, tf);
        if (tf > 5) {
            nisSum += ekf.lastNis();
            ++nisCount;
        }
        const double scaleSigma = std::sqrt(ekf.covariance()(15, 15));
        if (keyframeEvery > 0 && frame % keyframeEvery == 0 && (keyframes > 0 || scaleSigma < 0.05)) {
            ekf.setVisionKeyframe(tf);
            key = st;
            ++keyframes;
        }
    }
    OffsetRun run;
    run.offset = ekf.timeOffset();
    run.sigma = ekf.timeOffsetSigma();
    run.positionError = cv::norm(ekf.state().p - flight.state(ekf.state().t - trueOffset).position);
    run.scale = ekf.state().scale;
    run.meanNis = nisSum / std::max(1, nisCount);
    return run;
}

ImuEkfOptions estimating() {
    ImuEkfOptions o;
    o.estimateTimeOffset = true;
    o.timeOffsetSigma = 0.05;
    return o;
}

TEST(Omnivio_ImuEkfTimeOffset, converges_to_offsets_of_plus_and_minus_30_ms) {
    for (int keyframeEvery : {0, 6}) {
        for (double truth : {0.03, -0.03}) {
            const OffsetRun run = runWithOffset(truth, estimating(), keyframeEvery);
            std::cout << (keyframeEvery ? "relative" : "absolute") << " updates, offset " << 1e3 * truth
                      << " ms: estimate " << 1e3 * run.offset << " ms (sigma " << 1e3 * run.sigma
                      << " ms), position error " << run.positionError << " m, scale " << run.scale << std::endl;
            EXPECT_NEAR(run.offset, truth, 1e-3) << keyframeEvery;
            EXPECT_GT(run.sigma, 0);
            EXPECT_LT(run.sigma, 1e-3);
            EXPECT_NEAR(run.scale, kVoScale, 0.01 * kVoScale);
            EXPECT_LT(run.positionError, 0.05);
        }
    }
}

TEST(Omnivio_ImuEkfTimeOffset, zero_offset_stays_near_zero) {
    const OffsetRun run = runWithOffset(0, estimating(), 6);
    std::cout << "offset 0: estimate " << 1e3 * run.offset << " ms (sigma " << 1e3 * run.sigma << " ms)" << std::endl;
    EXPECT_LT(std::abs(run.offset), 1e-3);
    EXPECT_LT(run.positionError, 0.05);
}

TEST(Omnivio_ImuEkfTimeOffset, a_known_fixed_offset_beats_ignoring_it) {
    // Without the state: t_d fixed at initialTimeOffset. The true offset given fits better than 0 (the VO poses
    // then disagree with the IMU by the motion over 30 ms: larger innovations, a worse scale); the sigma accessor
    // says it is not estimated.
    ImuEkfOptions known;
    known.initialTimeOffset = 0.03;
    const OffsetRun withKnown = runWithOffset(0.03, known, 6);
    const OffsetRun ignored = runWithOffset(0.03, ImuEkfOptions(), 6);
    EXPECT_EQ(withKnown.offset, 0.03);
    EXPECT_EQ(withKnown.sigma, 0);
    EXPECT_EQ(ignored.offset, 0);
    std::cout << "known offset: mean NIS " << withKnown.meanNis << ", scale " << withKnown.scale
              << "; ignored: mean NIS " << ignored.meanNis << ", scale " << ignored.scale << std::endl;
    EXPECT_LT(2 * withKnown.meanNis, ignored.meanNis);
    EXPECT_LT(std::abs(withKnown.scale / kVoScale - 1), std::abs(ignored.scale / kVoScale - 1));
}

TEST(Omnivio_ImuEkfTimeOffset, the_state_does_not_change_the_public_state_or_the_generic_update) {
    // t_d sits behind the public 16 states: covariance() stays 16 x 16, update() takes 16 columns, parameters
    // keep their own accessors.
    ImuEkfOptions o = estimating();
    o.parameterInitial = {0.5};
    o.parameterSigma = {0.1};
    o.parameterRandomWalk = {0};
    ImuEkf ekf(o);
    ekf.initialize(ImuEkfState());
    EXPECT_EQ(ekf.parameterCount(), 1);
    EXPECT_EQ(ekf.parameters().at<double>(0), 0.5);
    EXPECT_NEAR(ekf.parameterCovariance().at<double>(0, 0), 0.01, 1e-15);
    EXPECT_NEAR(ekf.timeOffsetSigma(), 0.05, 1e-15);
    EXPECT_EQ(ekf.timeOffset(), 0);
    Mat r = (Mat_<double>(1, 1) << 0.2), H = Mat::zeros(1, 17, CV_64F), R = (Mat_<double>(1, 1) << 0.01);
    H.at<double>(0, 16) = 1;  // a measurement of the parameter: 0.5 + 0.2 with equal variances -> 0.6
    ASSERT_TRUE(ekf.update(r, H, R));
    EXPECT_NEAR(ekf.parameters().at<double>(0), 0.6, 1e-12);
    EXPECT_EQ(ekf.timeOffset(), 0);  // uncorrelated: untouched
    EXPECT_NEAR(ekf.timeOffsetSigma(), 0.05, 1e-15);
}

TEST(Omnivio_ImuEkfTimeOffset, bad_option_values_are_rejected_naming_the_option) {
    using Mutator = std::function<void(ImuEkfOptions&)>;
    const std::vector<std::pair<std::string, Mutator>> badOptions = {
        {"initialTimeOffset", [](ImuEkfOptions& o) { o.initialTimeOffset = 0.5; }},
        {"initialTimeOffset", [](ImuEkfOptions& o) { o.initialTimeOffset = NAN; }},
        {"timeOffsetSigma", [](ImuEkfOptions& o) { o.timeOffsetSigma = 0; }},
        {"timeOffsetSigma", [](ImuEkfOptions& o) { o.timeOffsetSigma = 1; }},
        {"timeOffsetRandomWalk", [](ImuEkfOptions& o) { o.timeOffsetRandomWalk = -1e-3; }},
        {"timeOffsetRandomWalk", [](ImuEkfOptions& o) { o.timeOffsetRandomWalk = INFINITY; }},
    };
    for (const auto& bad : badOptions) {
        ImuEkfOptions o = estimating();
        bad.second(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "ImuEkfOptions." + bad.first));
        EXPECT_TRUE(throwsCvErrorNaming([&] { ImuEkf ekf(o); }, bad.first));
    }
    ImuEkf ekf(estimating());
    EXPECT_EQ(ekf.timeOffsetSigma(), 0);  // before initialisation
}

}  // namespace
}  // namespace opencv_test
