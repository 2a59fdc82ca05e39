// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Online wheel calibration: the EKF's parameter states (kept through a vision-frame move), the calibrated wheel
// measurement against its numerical Jacobian, convergence of a wrong configured radius and track width to the
// true ones on a simulated drive with left and right turns, and bad input.
#include "test_precomp.hpp"
#include "opencv2/omnivio/wheel_calibration.hpp"

namespace opencv_test {
namespace {

ImuEkfOptions withParameters(std::vector<double> initial, std::vector<double> sigma) {
    ImuEkfOptions o;
    o.parameterRandomWalk.assign(initial.size(), 0.0);
    o.parameterInitial = initial;
    o.parameterSigma = sigma;
    return o;
}

ImuEkfState moving() {
    ImuEkfState s;
    s.v = Vec3d(1.0, 0.2, 0);
    s.q = Quatd::createFromRvec(Vec3d(0, 0, 0.4));
    return s;
}

/** Measurement v_x + parameter = z (the parameter correlates with the velocity). */
void fuseVelocityPlusParameter(ImuEkf& ekf, double z) {
    Mat r = (Mat_<double>(1, 1) << z - ekf.state().v[0] - ekf.parameters().at<double>(0));
    Mat H = Mat::zeros(1, ImuEkf::kErrorDim + 1, CV_64F), R = (Mat_<double>(1, 1) << 0.01);
    H.at<double>(0, 3) = 1;
    H.at<double>(0, ImuEkf::kErrorDim) = 1;
    ASSERT_TRUE(ekf.update(r, H, R));
}

TEST(Omnivio_WheelCalibration, parameter_states_start_from_the_prior_and_survive_a_vision_frame_move) {
    ImuEkf a(withParameters({2.0}, {0.5}));
    a.initialize(moving());
    ASSERT_EQ(a.parameterCount(), 1);
    EXPECT_EQ(a.parameters().at<double>(0), 2.0);
    EXPECT_NEAR(a.parameterCovariance().at<double>(0, 0), 0.25, 1e-15);
    for (int i = 1; i <= 20; ++i) a.propagate(ImuSample{0.005 * i, Vec3d(0, 0, 0.1), Vec3d(0, 0, 9.81)});
    fuseVelocityPlusParameter(a, 3.3);  // correlates the parameter with the velocity
    ImuEkf b = a;
    b.setVisionFrame(2.0);  // re-parametrises the core state: the public state and the parameter must not change
    EXPECT_NEAR(cv::norm(a.state().v - b.state().v), 0, 1e-12);
    EXPECT_NEAR(a.parameterCovariance().at<double>(0, 0), b.parameterCovariance().at<double>(0, 0), 1e-15);
    const Matx<double, 16, 16> Pa = a.covariance(), Pb = b.covariance();
    for (int i = 0; i < 15; ++i) EXPECT_NEAR(Pa(3, i), Pb(3, i), 1e-9) << i;
    // A world-velocity measurement then moves the parameter the same way (the cross terms were kept).
    Mat r = (Mat_<double>(1, 1) << 1.5 - a.state().v[0]), H = Mat::zeros(1, ImuEkf::kErrorDim, CV_64F);
    H.at<double>(0, 3) = 1;
    const Mat R = (Mat_<double>(1, 1) << 1e-4);
    ASSERT_TRUE(a.update(r, H, R));
    r.at<double>(0) = 1.5 - b.state().v[0];
    ASSERT_TRUE(b.update(r, H, R));
    EXPECT_NE(a.parameters().at<double>(0), 2.0);
    EXPECT_NEAR(a.parameters().at<double>(0), b.parameters().at<double>(0), 1e-9);
    // The analytic case: v_x + p = z with the velocity then pinned: p = z - v_x.
    EXPECT_NEAR(a.parameters().at<double>(0) + a.state().v[0], 3.3, 0.05);
}

const WheelSample kSample{1.0, 0.8, 1.1};
const Vec3d kGyro(0.01, -0.02, 0.9);

/** Both calibrated rows stacked: the four velocity / height rows, then the yaw-rate row. */
void bothRows(const ImuEkfState& s, const WheelCalibration& c, Mat& r, Mat& H, Mat& R) {
    Mat r1, H1, R1, r2, H2, R2;
    calibratedWheelMeasurement(s, c, kSample, WheelFusionOptions(), r1, H1, R1);
    wheelYawRateMeasurement(s, c, kSample, kGyro, 0.5, 1e-3, WheelCalibrationOptions(), r2, H2, R2);
    cv::vconcat(r1, r2, r);
    cv::vconcat(H1, H2, H);
    R = Mat::zeros(5, 5, CV_64F);
    R1.copyTo(R(Rect(0, 0, 4, 4)));
    R.at<double>(4, 4) = R2.at<double>(0, 0);
}

/** The residuals as a function of bg_z and the three calibration states. */
Mat residualAt(ImuEkfState s, WheelCalibration c, int k, double eps) {
    if (k == 11) s.bg[2] += eps;
    if (k == 16) c.leftScale += eps;
    if (k == 17) c.rightScale += eps;
    if (k == 18) c.trackWidth += eps;
    Mat r, H, R;
    bothRows(s, c, r, H, R);
    return r;
}

TEST(Omnivio_WheelCalibration, measurement_jacobian_matches_numerical_differences) {
    ImuEkfState s;
    s.v = Vec3d(0.9, 0.1, 0);
    s.q = Quatd::createFromRvec(Vec3d(0, 0, 0.3));
    s.bg = Vec3d(0, 0, 0.002);
    WheelCalibration c;
    c.leftScale = 0.97;
    c.rightScale = 1.02;
    c.trackWidth = 0.31;
    Mat r0, H, R;
    bothRows(s, c, r0, H, R);
    ASSERT_EQ(H.rows, 5);  // velocity (3), height, yaw rate
    ASSERT_EQ(H.cols, ImuEkf::kErrorDim + 3);
    const double eps = 1e-7;
    for (int k : {11, 16, 17, 18}) {
        const Mat numeric = (r0 - residualAt(s, c, k, eps)) / eps;  // residual = z - h: dh = -d(residual)
        for (int i = 0; i < 5; ++i)
            EXPECT_NEAR(numeric.at<double>(i), H.at<double>(i, k), 1e-5) << "row " << i << " col " << k;
    }
    EXPECT_NEAR(r0.at<double>(0), 0.5 * (0.97 * 0.8 + 1.02 * 1.1) - (s.q.toRotMat3x3().t() * s.v)[0], 1e-12);
    EXPECT_NEAR(r0.at<double>(4), 0.31 * (0.9 - 0.002) - (1.02 * 1.1 - 0.97 * 0.8), 1e-12);
    EXPECT_NEAR(R.at<double>(4, 4), 0.31 * 0.31 * (0.02 * 0.02 + 1e-6 / 0.5), 1e-15);
}

struct CalibrationRun {
    WheelCalibration estimate;
    double scaleSigma = 0;
};

/** A drive with left and right turns; the encoders over-read the left wheel by 3 % and under-read the right by
1 %, the configured track width is 2 % short. The EKF gets the IMU ('good' noise), the calibrated wheel
measurement, and the true world velocity with 0.05 m/s noise at 15 Hz as the stand-in for the VO's metric
velocity. */
CalibrationRun calibrate(bool useYawRate) {
    RouteFollowerOptions follow;
    follow.cruiseSpeed = 1.2;
    const std::vector<Vec2d> route = {Vec2d(0, 0),   Vec2d(12, 0), Vec2d(12, 10), Vec2d(24, 10),
                                      Vec2d(24, -6), Vec2d(4, -6), Vec2d(4, 4)};
    const GroundVehicle car = driveRoute(route, GroundVehicleOptions(), follow);
    const std::vector<ImuSample> imu = synthesizeImu(car, 200, ImuNoise::preset("good"), 3);
    std::vector<WheelSample> wheels = synthesizeWheels(car, WheelEncoderOptions(), 4);
    for (WheelSample& w : wheels) {
        w.left *= 1.03;
        w.right *= 0.99;
    }
    ImuEkfOptions eo;
    eo.initialGyroBiasSigma = 1e-3;
    WheelCalibrationOptions co;
    co.addStatesTo(eo, 0.98 * car.options().trackWidth);
    ImuEkf ekf(eo);
    ekf.initializeAtRest(std::vector<ImuSample>(imu.begin(), imu.begin() + 200));
    cv::RNG rng(11);
    size_t wi = 0;
    Vec3d gyroSum;  // the yaw-rate interval (co.yawRateInterval) as WheelPiPipeline keeps it
    int gyroCount = 0;
    double lastWheel = -1, leftDistance = 0, rightDistance = 0, interval = 0;
    for (size_t i = 200; i < imu.size(); ++i) {
        ekf.propagate(imu[i]);
        gyroSum += imu[i].gyro;
        ++gyroCount;
        for (; wi < wheels.size() && wheels[wi].t <= imu[i].t + 1e-9; ++wi) {
            const WheelSample& w = wheels[wi];
            Mat r, H, R;
            calibratedWheelMeasurement(ekf.state(), WheelCalibration::fromEkf(ekf), w, WheelFusionOptions(), r, H, R);
            ekf.update(r, H, R);
            // The rest phase's samples come in a burst after the initialisation: they start the first interval.
            const double dt = lastWheel >= 0 && w.t > imu[200].t ? w.t - lastWheel : 0;
            lastWheel = w.t;
            leftDistance += w.left * dt;
            rightDistance += w.right * dt;
            interval += dt;
            if (interval < co.yawRateInterval) continue;
            if (useYawRate) {
                const WheelSample mean{w.t, leftDistance / interval, rightDistance / interval};
                wheelYawRateMeasurement(ekf.state(), WheelCalibration::fromEkf(ekf), mean, gyroSum * (1.0 / gyroCount),
                                        interval, eo.noise.gyroNoise, co, r, H, R);
                ekf.update(r, H, R);
            }
            gyroSum = Vec3d();
            gyroCount = 0;
            leftDistance = rightDistance = interval = 0;
        }
        if (i % 13 == 0) {  // about 15 Hz
            const Vec3d v = car.state(imu[i].t).velocity;
            Mat r = (Mat_<double>(3, 1) << v[0] + rng.gaussian(0.05) - ekf.state().v[0],
                     v[1] + rng.gaussian(0.05) - ekf.state().v[1], v[2] + rng.gaussian(0.05) - ekf.state().v[2]);
            Mat H = Mat::zeros(3, ImuEkf::kErrorDim, CV_64F);
            for (int k = 0; k < 3; ++k) H.at<double>(k, 3 + k) = 1;
            ekf.update(r, H, Mat::eye(3, 3, CV_64F) * 0.0025);
        }
    }
    CalibrationRun run;
    run.estimate = WheelCalibration::fromEkf(ekf);
    run.scaleSigma = std::sqrt(ekf.parameterCovariance().at<double>(0, 0));
    return run;
}

TEST(Omnivio_WheelCalibration, wrong_radius_and_track_width_converge_to_the_true_ones) {
    const double trueTrack = GroundVehicleOptions().trackWidth;
    const CalibrationRun run = calibrate(true);
    EXPECT_NEAR(run.estimate.leftScale, 1 / 1.03, 0.004);
    EXPECT_NEAR(run.estimate.rightScale, 1 / 0.99, 0.004);
    EXPECT_NEAR(run.estimate.trackWidth, trueTrack, 0.003);  // configured 0.294 m
    EXPECT_LT(run.scaleSigma, 0.01);                         // prior 0.05
    // Without the yaw-rate row the track width is not observed: it stays where it was configured.
    const CalibrationRun noYaw = calibrate(false);
    EXPECT_NEAR(noYaw.estimate.trackWidth, 0.98 * trueTrack, 1e-6);
}

TEST(Omnivio_WheelCalibration, bad_input_is_rejected) {
    WheelCalibrationOptions o;
    o.scaleSigma = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "scaleSigma", cv::Error::StsBadArg));
    o = WheelCalibrationOptions();
    o.yawRateSigma = std::nan("");
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "yawRateSigma", cv::Error::StsBadArg));
    o = WheelCalibrationOptions();
    ImuEkfOptions eo;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.addStatesTo(eo, -0.3); }, "trackWidth", cv::Error::StsBadArg));
    o.addStatesTo(eo, 0.3);
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.addStatesTo(eo, 0.3); }, "parameterInitial", cv::Error::StsBadArg));
    ImuEkfOptions sizes = withParameters({1.0, 2.0}, {0.1});
    EXPECT_TRUE(throwsCvErrorNaming([&] { sizes.validate(); }, "parameterSigma", cv::Error::StsBadArg));
    sizes = withParameters({1.0}, {-0.1});
    EXPECT_TRUE(throwsCvErrorNaming([&] { sizes.validate(); }, "parameterSigma", cv::Error::StsBadArg));
    ImuEkf none;
    none.initialize(moving());
    EXPECT_EQ(none.parameterCount(), 0);
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { WheelCalibration::fromEkf(none); }, "parameter states", cv::Error::StsBadArg));
    Mat r = Mat::zeros(1, 1, CV_64F), H = Mat::zeros(1, ImuEkf::kErrorDim + 3, CV_64F), R = Mat::eye(1, 1, CV_64F);
    EXPECT_TRUE(throwsCvErrorNaming([&] { none.update(r, H, R); }, "H must be", cv::Error::StsBadArg));
    const ImuEkfState s = moving();
    const WheelSample w{1.0, 1.0, 1.0};
    WheelCalibration c;
    Mat res;
    EXPECT_TRUE(throwsCvErrorNaming([&] { wheelYawRateMeasurement(s, c, w, Vec3d(), 0, 1e-3, o, res, H, R); },
                                    "interval", cv::Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { wheelYawRateMeasurement(s, c, w, Vec3d(0, 0, std::nan("")), 0.5, 1e-3, o, res, H, R); }, "gyroMean",
        cv::Error::StsBadArg));
    c.trackWidth = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { calibratedWheelMeasurement(s, c, w, WheelFusionOptions(), res, H, R); },
                                    "track width", cv::Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { wheelYawRateMeasurement(s, c, w, Vec3d(), 0.5, 1e-3, o, res, H, R); },
                                    "track width", cv::Error::StsBadArg));
    c = WheelCalibration();
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] {
            calibratedWheelMeasurement(s, c, WheelSample{1.0, std::nan(""), 1.0}, WheelFusionOptions(), res, H, R);
        },
        "finite", cv::Error::StsBadArg));
    o.yawRateInterval = 0;
    EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, "yawRateInterval", cv::Error::StsBadArg));
}

}  // namespace
}  // namespace opencv_test
