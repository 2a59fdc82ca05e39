// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Wheel odometry: dead reckoning against the analytic circle and line, the EKF's wheel measurement against its
// numerical Jacobian, IMU + wheels against IMU alone on a simulated drive (with and without 5 % slip), bad input.
#include "test_precomp.hpp"
#include "opencv2/omnivio/wheel_odometry.hpp"

namespace opencv_test {
namespace {

TEST(Omnivio_WheelOdometry, constant_speeds_drive_the_analytic_circle) {
    WheelFusionOptions o;  // track 0.30 m
    WheelOdometry odo(o);
    const double left = 0.9, right = 1.1, v = 1.0, w = (right - left) / o.trackWidth, radius = v / w;
    for (int i = 0; i <= 150; ++i) odo.feed(WheelSample{i * 0.02, left, right});
    const double T = 3.0;
    const Vec3d p = odo.planarPose();
    EXPECT_NEAR(p[0], radius * std::sin(w * T), 1e-9);
    EXPECT_NEAR(p[1], radius * (1 - std::cos(w * T)), 1e-9);
    EXPECT_NEAR(p[2], w * T, 1e-12);
    EXPECT_NEAR(odo.distance(), v * T, 1e-12);
    EXPECT_NEAR(odo.rates()[1], w, 1e-12);
}

TEST(Omnivio_WheelOdometry, straight_line_from_a_reset_pose_and_bad_input) {
    WheelOdometry odo;
    odo.reset(1.0, Vec3d(2, 3, CV_PI / 2));
    for (int i = 1; i <= 50; ++i) odo.feed(WheelSample{1.0 + i * 0.02, 0.5, 0.5});
    EXPECT_NEAR(odo.planarPose()[0], 2, 1e-12);
    EXPECT_NEAR(odo.planarPose()[1], 3.5, 1e-12);
    EXPECT_NEAR(odo.bodyPose(0.5).position[2], 0.5, 1e-12);
    EXPECT_THROW(odo.feed(WheelSample{2.0, 0.5, 0.5}), cv::Exception);  // time does not increase
    EXPECT_THROW(odo.feed(WheelSample{1.5, 0.5, 0.5}), cv::Exception);  // time goes back
    EXPECT_THROW(odo.feed(WheelSample{3.0, std::nan(""), 0.5}), cv::Exception);
    EXPECT_THROW(odo.feed(WheelSample{3.0, 0.5, std::numeric_limits<double>::infinity()}), cv::Exception);
    EXPECT_THROW(odo.reset(std::nan(""), Vec3d()), cv::Exception);
    WheelFusionOptions bad;
    bad.trackWidth = -0.3;
    EXPECT_THROW(WheelOdometry{bad}, cv::Exception);
    bad = WheelFusionOptions();
    bad.lateralSigma = 0;
    EXPECT_THROW(WheelOdometry{bad}, cv::Exception);
}

ImuEkfState perturbed(const ImuEkfState& s, int k, double eps) {
    ImuEkfState p = s;
    if (k < 3)
        p.p[k] += eps;
    else if (k < 6)
        p.v[k - 3] += eps;
    else if (k < 9) {
        Vec3d d;
        d[k - 6] = eps;
        p.q = p.q * Quatd::createFromRvec(d);  // R = R_est Exp(dtheta)
    }
    return p;
}

TEST(Omnivio_WheelOdometry, measurement_jacobian_matches_numerical_differences) {
    ImuEkfState s;
    s.p = Vec3d(1, 2, 0.05);
    s.v = Vec3d(0.8, -0.3, 0.1);
    s.q = Quatd::createFromRvec(Vec3d(0.05, -0.02, 0.7));
    const WheelSample w{1.0, 0.7, 0.9};
    WheelFusionOptions o;
    Mat r0, H, R;
    wheelVelocityMeasurement(s, w, o, r0, H, R);
    ASSERT_EQ(H.rows, 4);
    ASSERT_EQ(H.cols, ImuEkf::kErrorDim);
    const double eps = 1e-6;
    for (int k = 0; k < 9; ++k) {
        Mat r1, H1, R1;
        wheelVelocityMeasurement(perturbed(s, k, eps), w, o, r1, H1, R1);
        const Mat numeric = (r0 - r1) / eps;  // residual = z - h: dh = -d(residual)
        for (int i = 0; i < 4; ++i)
            EXPECT_NEAR(numeric.at<double>(i), H.at<double>(i, k), 1e-5) << "row " << i << " col " << k;
    }
    EXPECT_NEAR(r0.at<double>(0), 0.8 - (s.q.toRotMat3x3().t() * s.v)[0], 1e-12);
    EXPECT_NEAR(r0.at<double>(3), -0.05, 1e-12);
    const double sf = o.forwardSigma + o.forwardSlipSigma * 0.8;
    EXPECT_NEAR(R.at<double>(0, 0), sf * sf, 1e-15);
    o.planar = false;
    wheelVelocityMeasurement(s, w, o, r0, H, R);
    EXPECT_EQ(H.rows, 3);
    EXPECT_THROW(wheelVelocityMeasurement(s, WheelSample{1.0, std::nan(""), 0}, o, r0, H, R), cv::Exception);
    ImuEkf uninitialised;
    EXPECT_THROW(fuseWheelSpeeds(uninitialised, w, o), cv::Exception);
}

/** Final position error (m) of an EKF over a simulated L-shaped drive, with or without the wheels. */
double drive(bool wheels, double slip, const char* imuPreset, double& distance) {
    RouteFollowerOptions follow;
    follow.cruiseSpeed = 1.2;
    const GroundVehicle car = driveRoute({Vec2d(0, 0), Vec2d(15, 0), Vec2d(15, 12)}, GroundVehicleOptions(), follow);
    distance = car.pathLength();
    const std::vector<ImuSample> imu = synthesizeImu(car, 200, ImuNoise::preset(imuPreset), 5);
    WheelEncoderOptions enc;
    enc.longitudinalSlip = slip;
    const std::vector<WheelSample> w = synthesizeWheels(car, enc, 9);
    ImuEkfOptions eo;
    eo.noise = ImuNoise::preset(imuPreset);
    eo.initialGyroBiasSigma = 1e-3;  // a second at rest pins the gyro bias (as WheelPi's groundVoOptions)
    ImuEkf ekf(eo);
    std::vector<ImuSample> rest(imu.begin(), imu.begin() + 200);  // the first second, at rest
    ekf.initializeAtRest(rest);
    size_t wi = 0;
    for (size_t i = 200; i < imu.size(); ++i) {
        ekf.propagate(imu[i]);
        for (; wheels && wi < w.size() && w[wi].t <= imu[i].t + 1e-9; ++wi)
            fuseWheelSpeeds(ekf, w[wi], WheelFusionOptions());
    }
    const Vec3d truth = car.state().position - Vec3d(0, 0, car.options().bodyHeight);
    return cv::norm(ekf.state().p - truth);
}

TEST(Omnivio_WheelOdometry, wheels_bound_the_imu_drift_and_slip_stays_bounded) {
    double distance = 0;
    const double imuOnly = drive(false, 0, "good", distance);
    const double fused = drive(true, 0, "good", distance);
    const double slipped = drive(true, 0.05, "good", distance);
    EXPECT_NEAR(distance, 27.0, 0.5);
    // Measured: IMU alone 29.0 m (the EuRoC accelerometer bias walk), IMU + wheels 0.011 m, 5 % slip 0.89 m: the
    // slip scales the distance (the EKF has no wheel scale state), so the error is about the slip times the
    // displacement (19 m here), not more.
    EXPECT_LT(fused, 0.002 * distance);
    EXPECT_GT(imuOnly, 100 * fused);
    EXPECT_LT(slipped, 0.05 * 20);
}

}  // namespace
}  // namespace opencv_test
