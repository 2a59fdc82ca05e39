// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The visual-inertial alignment (issue #19): scale, gravity and biases from up-to-scale keyframes of known flights,
// "not yet" on motions that do not show the scale, and bad inputs named.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

const double kScale = 0.37;  // vision units per metre of the simulated VO

/** The rig of omni_sim and a vision frame V whose orientation in the world is arbitrary (gravity unknown in V). */
struct Rig {
    cv::Matx33d R_BC, R_VW = rotationFromVector(cv::Vec3d(0.3, -0.5, 1.1));
    cv::Vec3d t_BC, p_WV;
    Rig() { Flight::cameraToBody(R_BC, t_BC); }
    /** The up-to-scale VO keyframe of the body pose (R_WB, p_WB) at t. */
    ViKeyframe keyframe(double t, const cv::Matx33d& R_WB, const cv::Vec3d& p_WB) const {
        ViKeyframe k;
        k.t = t;
        k.R_VC = R_VW * R_WB * R_BC;
        k.p_VC = kScale * (R_VW * (p_WB + R_WB * t_BC - p_WV));
        return k;
    }
    cv::Vec3d gravityInV() const { return R_VW * cv::Vec3d(0, 0, -9.81); }
};

double angleDeg(const cv::Vec3d& a, const cv::Vec3d& b) {
    return std::acos(std::min(1.0, a.dot(b) / (cv::norm(a) * cv::norm(b)))) * 180 / CV_PI;
}

/** Keyframes every 0.1 s over [t0, t1] of the office flight. */
std::vector<ViKeyframe> officeKeyframes(const Rig& rig, double t0, double t1) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    std::vector<ViKeyframe> kf;
    for (int i = 0; t0 + 0.1 * i <= t1 + 1e-9; ++i) {
        const double t = t0 + 0.1 * i;
        const FlightState s = flight.state(t);
        kf.push_back(rig.keyframe(t, s.R, s.position));
    }
    return kf;
}

VisualInertialInitializerOptions optionsFor(const Rig& rig, const std::string& preset) {
    VisualInertialInitializerOptions o;
    o.noise = ImuNoise::preset(preset);
    o.R_BC = rig.R_BC;
    o.t_BC = rig.t_BC;
    o.visionPositionSigma = 1e-3 * kScale;  // a millimetre (the poses are exact)
    return o;
}

/** A hand-held motion that excites every axis (accelerations of 1-2 m/s^2, rotations of 0.2-0.5 rad). */
FlightState excitedState(double t) {
    auto position = [](double x) {
        return cv::Vec3d(0.8 * std::sin(1.3 * x), 0.6 * std::sin(1.7 * x + 0.5), 0.3 * std::sin(2.1 * x));
    };
    auto attitude = [](double x) {
        return rotationFromVector(
            cv::Vec3d(0.3 * std::sin(0.9 * x), 0.2 * std::sin(1.1 * x + 0.3), 0.5 * std::sin(0.7 * x)));
    };
    const double h = 1e-4;
    FlightState s;
    s.t = t;
    s.position = position(t);
    s.R = attitude(t);
    s.velocity = (position(t + h) - position(t - h)) * (0.5 / h);
    s.acceleration = (position(t + h) - 2 * position(t) + position(t - h)) * (1 / (h * h));
    s.omegaBody = logSO3(attitude(t - h).t() * attitude(t + h)) * (0.5 / h);
    return s;
}

struct Window {
    std::vector<ViKeyframe> keyframes;
    std::vector<ImuSample> imu;
    FlightState last;
};

/** Keyframes every 0.1 s over [t0, t1] and the IMU at 200 Hz from t = 0 of a motion. */
Window windowOf(const Rig& rig, const std::function<FlightState(double)>& motion, double t0, double t1,
                const std::string& preset, uint64 seed) {
    Window w;
    ImuSynthesizer imu(200, ImuNoise::preset(preset), seed);
    for (int i = 0; 0.005 * i <= t1 + 1e-9; ++i) w.imu.push_back(imu.sample(motion(0.005 * i)));
    for (int i = 0; t0 + 0.1 * i <= t1 + 1e-9; ++i) {
        const FlightState s = motion(t0 + 0.1 * i);
        w.keyframes.push_back(rig.keyframe(s.t, s.R, s.position));
        w.last = s;
    }
    return w;
}

/** Aligns the window and checks the scale (relative), the gravity direction (degrees) and the gyro bias. */
ViAlignment expectAlignment(const Rig& rig, const Window& w, const std::string& preset, double scaleTolerance,
                            double gravityToleranceDeg) {
    const ImuNoise noise = ImuNoise::preset(preset);
    const ViAlignment a = alignVisualInertial(w.keyframes, w.imu, optionsFor(rig, preset));
    EXPECT_EQ(ViAlignmentStatus::OK, a.status) << a.reason << "; scale " << a.scale;
    EXPECT_LT(std::abs(a.scale / kScale - 1), scaleTolerance) << a.scale;
    EXPECT_LT(angleDeg(a.gravity, rig.gravityInV()), gravityToleranceDeg);
    EXPECT_NEAR(cv::norm(a.gravity), 9.81, 1e-9);  // refined on its sphere
    EXPECT_LT(cv::norm(a.gyroBias - noise.gyroBias0), 2e-3) << a.gyroBias;
    // The truth is inside the reported uncertainty (3 sigma, plus the tolerance of the test itself).
    EXPECT_LT(std::abs(std::log(a.scale / kScale)), 3 * a.scaleSigma + 1e-3) << a.scaleSigma;
    std::cout << preset << ": scale " << a.scale << " (truth " << kScale << ", sigma " << 100 * a.scaleSigma
              << " %), gravity off by " << angleDeg(a.gravity, rig.gravityInV()) << " deg, gyro bias " << a.gyroBias
              << ", acc bias " << a.accBias << ", residual " << a.normalizedResidual << std::endl;
    return a;
}

TEST(Omnivio_VisualInertialInitializer, excited_motion_scale_gravity_and_gyro_bias_good_and_cheap_imu) {
    for (const char* preset : {"good", "cheap"})
        for (uint64 seed : {1, 2}) {
            SCOPED_TRACE(std::string(preset) + " seed " + std::to_string(seed));
            Rig rig;
            rig.p_WV = excitedState(0.5).position;
            const Window w = windowOf(rig, excitedState, 0.5, 8.5, preset, seed);
            const ViAlignment a = expectAlignment(rig, w, preset, 0.01, 0.5);
            EXPECT_LT(cv::norm(a.velocities.back() - rig.R_VW * w.last.velocity), 0.05);
        }
}

TEST(Omnivio_VisualInertialInitializer, office_flight_sigma_covers_the_error) {
    // The office flight accelerates gently (about 0.1 m/s^2): over 10 s the good IMU gives the scale to a few
    // per cent, the cheap one (ten times the accelerometer noise and a 0.17 m/s^2 bias) only to 15-30 %. Either way
    // the reported sigma covers the error: no confident wrong scale.
    const Flight flight(SceneType::OFFICE_EIGHT);
    auto office = [&](double t) { return flight.state(t); };
    for (const char* preset : {"good", "cheap"})
        for (uint64 seed : {1, 2}) {
            SCOPED_TRACE(std::string(preset) + " seed " + std::to_string(seed));
            Rig rig;
            rig.p_WV = office(2).position;
            const Window w = windowOf(rig, office, 2, 12, preset, seed);
            const ViAlignment a = alignVisualInertial(w.keyframes, w.imu, optionsFor(rig, preset));
            EXPECT_LT(std::abs(std::log(a.scale / kScale)), 3 * a.scaleSigma) << a.scale << " sigma " << a.scaleSigma;
            if (a.status == ViAlignmentStatus::OK) EXPECT_LT(std::abs(a.scale / kScale - 1), 0.06);
            std::cout << preset << " office 2-12 s: " << (a.status == ViAlignmentStatus::OK ? "OK" : a.reason)
                      << ", scale " << a.scale << " sigma " << 100 * a.scaleSigma << " %" << std::endl;
        }
}

/** An IMU that measures a body at constant rotation rate omega (body frame) and constant world acceleration a. */
std::vector<ImuSample> constantImu(double t1, const cv::Vec3d& omega, const cv::Vec3d& a_W,
                                   const std::function<cv::Matx33d(double)>& R_WB) {
    std::vector<ImuSample> imu;
    for (int i = 0; 0.005 * i <= t1 + 1e-9; ++i) {
        const double t = 0.005 * i;
        ImuSample s;
        s.t = t;
        s.gyro = omega;
        s.acc = R_WB(t).t() * (a_W - cv::Vec3d(0, 0, -9.81));
        imu.push_back(s);
    }
    return imu;
}

TEST(Omnivio_VisualInertialInitializer, constant_velocity_is_not_yet) {
    // The scale trades against the velocity exactly: s dp = v dt for every interval.
    Rig rig;
    const cv::Matx33d R = rotationFromVector(cv::Vec3d(0, 0, 0.4));
    const cv::Vec3d v(0.5, 0.2, 0);
    std::vector<ViKeyframe> kf;
    for (int i = 0; i <= 30; ++i) kf.push_back(rig.keyframe(0.1 * i, R, v * (0.1 * i)));
    const std::vector<ImuSample> imu = constantImu(3, cv::Vec3d(), cv::Vec3d(), [&](double) { return R; });
    const ViAlignment a = alignVisualInertial(kf, imu, optionsFor(rig, "good"));
    EXPECT_EQ(ViAlignmentStatus::NOT_YET, a.status) << "scale " << a.scale;
    EXPECT_FALSE(a.reason.empty());
    std::cout << "constant velocity: " << a.reason << std::endl;
}

TEST(Omnivio_VisualInertialInitializer, pure_rotation_is_not_yet) {
    // The camera turns about its own centre: no baseline, no scale.
    Rig rig;
    const cv::Vec3d omega(0, 0, 0.8);  // about the body z axis, along t_BC: the camera centre stays
    auto R_WB = [&](double t) { return rotationFromVector(omega * t); };
    std::vector<ViKeyframe> kf;
    for (int i = 0; i <= 30; ++i) {
        const double t = 0.1 * i;
        kf.push_back(rig.keyframe(t, R_WB(t), -(R_WB(t) * rig.t_BC)));
    }
    const std::vector<ImuSample> imu = constantImu(3, omega, cv::Vec3d(), R_WB);
    const ViAlignment a = alignVisualInertial(kf, imu, optionsFor(rig, "good"));
    EXPECT_EQ(ViAlignmentStatus::NOT_YET, a.status) << "scale " << a.scale;
    std::cout << "pure rotation: " << a.reason << std::endl;
}

TEST(Omnivio_VisualInertialInitializer, short_window_is_not_yet_and_the_growing_window_converges) {
    Rig rig;
    rig.p_WV = excitedState(0.5).position;
    const std::vector<ImuSample> imu = windowOf(rig, excitedState, 0.5, 8, "good", 3).imu;
    VisualInertialInitializer init(optionsFor(rig, "good"), 0.1);
    size_t next = 0;
    double okAt = -1;
    ViAlignment a;
    for (int frame = 0; frame <= 225 && okAt < 0; ++frame) {  // 30 Hz frames from 0.5 s to 8 s
        const double t = 0.5 + frame / 30.0;
        for (; next < imu.size() && imu[next].t <= t + 1e-9; ++next) init.addImu(imu[next]);
        const FlightState s = excitedState(t);
        if (!init.addKeyframe(rig.keyframe(t, s.R, s.position))) continue;
        a = init.tryAlign();
        if (init.duration() < 0.5) EXPECT_EQ(ViAlignmentStatus::NOT_YET, a.status);
        if (a.status == ViAlignmentStatus::OK) okAt = t;
    }
    ASSERT_GT(okAt, 0) << a.reason;
    EXPECT_GE(okAt - 0.5, 1.0 - 1e-6);  // minDuration
    EXPECT_LT(std::abs(a.scale / kScale - 1), 0.02);
    EXPECT_LE(a.scaleSigma, 0.02);
    std::cout << "growing window: OK after " << okAt - 0.5 << " s, scale " << a.scale << std::endl;
    init.clear();
    EXPECT_TRUE(init.keyframes().empty());
}

TEST(Omnivio_VisualInertialInitializer, bad_inputs_are_named) {
    Rig rig;
    const VisualInertialInitializerOptions o = optionsFor(rig, "good");
    const std::vector<ImuSample> imu = synthesizeImu(Flight(SceneType::OFFICE_EIGHT), 200, ImuNoise::preset("good"));
    std::vector<ViKeyframe> kf = officeKeyframes(rig, 2, 3);
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            alignVisualInertial({kf[0], kf[1]}, imu, o);
        },
        "keyframes needs at least 3"));
    std::vector<ViKeyframe> backwards = kf;
    backwards[2].t = backwards[1].t;
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(backwards, imu, o); }, "keyframes[2].t"));
    std::vector<ViKeyframe> nan = kf;
    nan[1].p_VC[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(nan, imu, o); }, "keyframes[1] is not finite"));
    const std::vector<ImuSample> late(imu.begin() + 500, imu.end());  // starts at 2.5 s
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(kf, late, o); }, "imu spans"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(kf, {}, o); }, "imu is empty"));
    VisualInertialInitializerOptions bad = o;
    bad.maxScaleSigma = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(kf, imu, bad); }, "maxScaleSigma"));
    bad = o;
    bad.minKeyframes = 2;
    EXPECT_TRUE(throwsCvErrorNaming([&] { VisualInertialInitializer init(bad); }, "minKeyframes"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { VisualInertialInitializer init(o, -1); }, "keyframeInterval"));
    bad = o;
    bad.noise.accNoise = -1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignVisualInertial(kf, imu, bad); }, "noise.accNoise"));
}

}  // namespace
}  // namespace opencv_test
