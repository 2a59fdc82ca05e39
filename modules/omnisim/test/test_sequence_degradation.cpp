// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// SequenceDegradation (issue #17): each case does what it says, only in its window, deterministically; bad options
// are refused. Flight::addYawTurn: the turn's rate is the smoothstep's, the path stays.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

std::vector<double> frameTimes(int n) {
    std::vector<double> t;
    for (int i = 0; i < n; ++i) t.push_back(i / 30.0);
    return t;
}

std::vector<ImuSample> imuStream(int n) {
    std::vector<ImuSample> s(n);
    for (int i = 0; i < n; ++i) {
        s[i].t = i / 200.0;
        s[i].gyro = Vec3d(0.5, -2.0, 0.1);
        s[i].acc = Vec3d(1, -25, 9.81);
    }
    return s;
}

DegradationOptions options(DegradationCase kind, double rate = 0.3) {
    DegradationOptions o;
    o.kind = kind;
    o.seed = 11;
    o.start = 1;
    o.duration = 2;
    o.rate = rate;
    return o;
}

TEST(Omnisim_SequenceDegradation, case_names_round_trip) {
    for (DegradationCase c : allDegradationCases()) EXPECT_EQ(c, parseDegradationCase(degradationCaseName(c)));
    EXPECT_EQ(11u, allDegradationCases().size());
    EXPECT_TRUE(throwsCvErrorNaming([] { parseDegradationCase("fog"); }, "fog"));
}

TEST(Omnisim_SequenceDegradation, image_cases_change_only_drawn_frames_in_the_window) {
    const Mat clean(64, 64, CV_8UC1, Scalar(90));
    for (DegradationCase c : {DegradationCase::BLACK_FRAMES, DegradationCase::BLANK_FRAMES,
                              DegradationCase::OVEREXPOSED_FRAMES, DegradationCase::LENS_COVERED}) {
        const SequenceDegradation d(options(c));
        int changed = 0, inWindow = 0;
        const std::vector<double> t = frameTimes(150);
        for (int i = 0; i < 150; ++i) {
            Mat img = clean.clone();
            const bool did = d.degradeImage(i, t[i], img);
            const bool in = t[i] >= 1 && t[i] < 3;
            inWindow += in;
            EXPECT_EQ(did, cv::norm(img, clean, NORM_INF) > 0) << degradationCaseName(c) << " " << i;
            if (!in) EXPECT_FALSE(did) << degradationCaseName(c) << " " << i;
            if (!did) continue;
            ++changed;
            const Scalar m = mean(img);
            if (c == DegradationCase::BLACK_FRAMES) EXPECT_EQ(0, m[0]);
            if (c == DegradationCase::BLANK_FRAMES) EXPECT_EQ(128, m[0]);
            if (c == DegradationCase::OVEREXPOSED_FRAMES) EXPECT_EQ(255, m[0]);  // 4 * 90 + 100 saturates
            if (c == DegradationCase::LENS_COVERED) EXPECT_LT(m[0], 6);
        }
        if (c == DegradationCase::LENS_COVERED)
            EXPECT_EQ(inWindow, changed);
        else  // 60 frames at probability 0.3: 18 expected
            EXPECT_TRUE(changed > 8 && changed < 30) << degradationCaseName(c) << " " << changed;
    }
}

TEST(Omnisim_SequenceDegradation, is_deterministic_and_seeded) {
    const std::vector<double> t = frameTimes(150);
    auto dropped = [&](uint64 seed) {
        DegradationOptions o = options(DegradationCase::DROPPED_FRAMES);
        o.seed = seed;
        const SequenceDegradation d(o);
        std::vector<int> out;
        for (int i = 149; i >= 0; --i)  // any order
            if (!d.keepFrame(i, t[i])) out.push_back(i);
        return out;
    };
    EXPECT_EQ(dropped(3), dropped(3));
    EXPECT_NE(dropped(3), dropped(4));
    for (int i : dropped(3)) EXPECT_TRUE(t[i] >= 1 && t[i] < 3) << i;
}

TEST(Omnisim_SequenceDegradation, timestamp_cases_repeat_or_go_back) {
    const std::vector<double> t = frameTimes(150);
    for (DegradationCase c : {DegradationCase::DUPLICATE_TIMESTAMPS, DegradationCase::NONMONOTONIC_TIMESTAMPS}) {
        const SequenceDegradation d(options(c));
        EXPECT_TRUE(d.breaksTimestampOrder());
        const std::vector<double> out = d.frameTimes(t);
        ASSERT_EQ(t.size(), out.size());
        int bad = 0;
        for (size_t i = 1; i < out.size(); ++i) {
            if (out[i] == t[i]) continue;
            ++bad;
            EXPECT_TRUE(t[i] >= 1 && t[i] < 3);
            if (c == DegradationCase::DUPLICATE_TIMESTAMPS)
                EXPECT_EQ(out[i - 1], out[i]);
            else
                EXPECT_NEAR(t[i] - 1.5 / 30.0, out[i], 1e-12);
        }
        EXPECT_GT(bad, 5) << degradationCaseName(c);
    }
    EXPECT_FALSE(SequenceDegradation(options(DegradationCase::BLACK_FRAMES)).breaksTimestampOrder());
    EXPECT_EQ(t, SequenceDegradation(options(DegradationCase::BLACK_FRAMES)).frameTimes(t));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            SequenceDegradation(options(DegradationCase::NONE)).frameTimes({0, 0});
        },
        "does not increase"));
}

TEST(Omnisim_SequenceDegradation, imu_cases) {
    const std::vector<ImuSample> clean = imuStream(1000);  // 5 s
    {
        const std::vector<ImuSample> gap = SequenceDegradation(options(DegradationCase::IMU_GAP)).imu(clean);
        EXPECT_EQ(1000u - 400u, gap.size());  // 2 s at 200 Hz
        for (const ImuSample& s : gap) EXPECT_FALSE(s.t >= 1 && s.t < 3);
    }
    {
        const std::vector<ImuSample> spikes =
            SequenceDegradation(options(DegradationCase::IMU_SPIKES, 0.05)).imu(clean);
        ASSERT_EQ(clean.size(), spikes.size());
        int n = 0;
        for (size_t i = 0; i < clean.size(); ++i) {
            const double dg = cv::norm(spikes[i].gyro - clean[i].gyro), da = cv::norm(spikes[i].acc - clean[i].acc);
            if (dg == 0) continue;
            ++n;
            EXPECT_NEAR(50, dg, 1e-9);
            EXPECT_NEAR(300, da, 1e-9);
        }
        EXPECT_TRUE(n > 8 && n < 35) << n;  // 400 samples at 5 %
    }
    {
        const std::vector<ImuSample> sat = SequenceDegradation(options(DegradationCase::IMU_SATURATION)).imu(clean);
        for (size_t i = 0; i < clean.size(); ++i) {
            const bool in = clean[i].t >= 1 && clean[i].t < 3;
            EXPECT_EQ(in ? Vec3d(0.2, -0.2, 0.1) : clean[i].gyro, sat[i].gyro) << i;
            EXPECT_EQ(in ? Vec3d(1, -20, 9.81) : clean[i].acc, sat[i].acc) << i;
        }
    }
    {
        DegradationOptions o = options(DegradationCase::CLOCK_JUMP);
        o.clockJump = 0.25;
        const std::vector<ImuSample> jump = SequenceDegradation(o).imu(clean);
        for (size_t i = 0; i < clean.size(); ++i)
            EXPECT_DOUBLE_EQ(clean[i].t + (clean[i].t >= 1 ? 0.25 : 0.0), jump[i].t) << i;
    }
    // A case of the camera leaves the IMU alone, and the other way round.
    const std::vector<ImuSample> same = SequenceDegradation(options(DegradationCase::BLACK_FRAMES)).imu(clean);
    for (size_t i = 0; i < clean.size(); ++i) EXPECT_EQ(clean[i].gyro, same[i].gyro);
    Mat img(8, 8, CV_8UC1, Scalar(90));
    EXPECT_FALSE(SequenceDegradation(options(DegradationCase::IMU_GAP)).degradeImage(40, 1.5, img));
}

TEST(Omnisim_SequenceDegradation, rejects_bad_input) {
    auto bad = [](void (*edit)(DegradationOptions&), const char* field) {
        DegradationOptions o = options(DegradationCase::BLACK_FRAMES);
        edit(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { SequenceDegradation d(o); }, field)) << field;
    };
    bad([](DegradationOptions& o) { o.start = -1; }, "start");
    bad([](DegradationOptions& o) { o.duration = 0; }, "duration");
    bad([](DegradationOptions& o) { o.rate = 0; }, "rate");
    bad([](DegradationOptions& o) { o.rate = 1.5; }, "rate");
    bad([](DegradationOptions& o) { o.spikeGyro = std::nan(""); }, "spikeGyro");
    bad([](DegradationOptions& o) { o.gyroRange = 0; }, "gyroRange");
    bad([](DegradationOptions& o) { o.accRange = -1; }, "accRange");
    bad([](DegradationOptions& o) { o.clockJump = 0; }, "clockJump");
    bad([](DegradationOptions& o) { o.kind = (DegradationCase)99; }, "99");
    const SequenceDegradation d(options(DegradationCase::BLACK_FRAMES));
    Mat f32(8, 8, CV_32F), empty;
    EXPECT_TRUE(throwsCvErrorNaming([&] { d.degradeImage(0, 1.5, f32); }, "CV_8UC1"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { d.degradeImage(0, 1.5, empty); }, "empty"));
    std::vector<ImuSample> unordered = imuStream(3);
    unordered[2].t = unordered[0].t;
    EXPECT_TRUE(throwsCvErrorNaming([&] { d.imu(unordered); }, "does not increase"));
}

TEST(Omnisim_Flight, yaw_turn_adds_the_smoothstep_rate_about_the_body_z_axis) {
    const Flight plain(SceneType::OFFICE_EIGHT);
    Flight turned(SceneType::OFFICE_EIGHT);
    turned.addYawTurn(3.0, 0.5, CV_PI);
    for (double t : {1.0, 3.1, 3.25, 3.4, 6.0}) {
        const FlightState a = plain.state(t), b = turned.state(t);
        EXPECT_EQ(a.position, b.position) << t;
        // Body z (thrust axis) unchanged; the extra rate is about it: 1.875 * pi / 0.5 at the middle.
        EXPECT_LT(cv::norm(a.R.col(2) - b.R.col(2)), 1e-12) << t;
        const double u = std::min(1.0, std::max(0.0, (t - 3.0) / 0.5));
        const double extraRate = CV_PI / 0.5 * 30 * u * u * (1 - u) * (1 - u);
        EXPECT_NEAR(a.omegaBody[2] + extraRate, b.omegaBody[2], 2e-3) << t;
    }
    // After the turn the heading is 180 degrees off.
    const Matx33d d = plain.state(5.0).R.t() * turned.state(5.0).R;
    EXPECT_NEAR(-1.0, d(0, 0), 1e-9);
    EXPECT_TRUE(throwsCvErrorNaming([&] { turned.addYawTurn(3, 0, 1); }, "duration"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { turned.addYawTurn(-1, 1, 1); }, "start"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { turned.addYawTurn(1, 1, std::nan("")); }, "angle"));
}

}  // namespace
}  // namespace opencv_test
