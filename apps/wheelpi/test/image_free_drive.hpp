// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The image-free drives of the heading and standstill tests: IMU + wheels on a simulated route, no camera frames.
#ifndef RV_WHEELPI_TEST_IMAGE_FREE_DRIVE_HPP
#define RV_WHEELPI_TEST_IMAGE_FREE_DRIVE_HPP

#include "test_precomp.hpp"
#include "opencv2/omnisim.hpp"
#include <algorithm>
#include <climits>
#include <functional>

namespace opencv_test {

/** Final errors of image-free drives averaged over the IMU / encoder seeds 40-44 (not the seeds of the README's
diagnosis, 20-27): |heading error| (rad), position error (m), and the fewest and most standstill updates of any
seed. */
struct ImageFreeDriveErrors {
    double heading = 0;
    double position = 0;
    int fewestStandstillUpdates = 0;
    int mostStandstillUpdates = 0;
};

/** Drives `car` with IMU + wheels (the `good` IMU preset), the encoders over-reading by `slip`; `configure` sets
the options under test. */
inline ImageFreeDriveErrors driveImageFree(const cv::omnisim::GroundVehicle& car,
                                           const std::function<void(rv::apps::WheelPiOptions&)>& configure,
                                           double slip = 0) {
    const cv::omnicam::HyperbolicCamera mirror(cv::omnicam::HyperbolicMirrorParams::standardForSize(96));
    const cv::omnicam::PolynomialCamera camera = cv::omnicam::PolynomialCamera::fitToModel(
        mirror, mirror.params().center, cv::Vec2d(mirror.params().selfRadius + 1, mirror.rimImageRadius() - 1), 4);
    const cv::Vec3d start = car.planarPose(0), end = car.planarPose(car.time());
    // The odometry frame is the start pose: the truth's displacement rotated into it.
    const double c = std::cos(start[2]), sn = std::sin(start[2]), dx = end[0] - start[0], dy = end[1] - start[1];
    const cv::Vec2d trueDisplacement(c * dx + sn * dy, -sn * dx + c * dy);
    const int seeds = 5;
    ImageFreeDriveErrors e;
    e.fewestStandstillUpdates = INT_MAX;
    for (int seed = 40; seed < 40 + seeds; ++seed) {
        rv::apps::WheelPiOptions o;
        o.sensors = rv::apps::WheelPiSensors::WHEELS_IMU;
        o.vo.ekf.noise = cv::omnidata::ImuNoise::preset("good");
        configure(o);
        rv::apps::WheelPiPipeline p(camera, o);
        const std::vector<cv::omnidata::ImuSample> imu = cv::omnisim::synthesizeImu(car, 200, o.vo.ekf.noise, seed + 1);
        const std::vector<cv::omnidata::WheelSample> wheels =
            cv::omnisim::synthesizeWheels(car, cv::omnisim::WheelEncoderOptions(), seed * 31 + 7);
        size_t wi = 0;
        for (const cv::omnidata::ImuSample& s : imu) {
            p.feedImu(s);
            for (; wi < wheels.size() && wheels[wi].t <= s.t + 1e-9; ++wi)
                p.feedWheels(wheels[wi].t, (1 + slip) * wheels[wi].left, (1 + slip) * wheels[wi].right);
        }
        bool valid = false;
        const cv::omnieval::StampedPose b = p.bodyPoseNow(valid);
        EXPECT_TRUE(valid);
        const cv::Matx33d R = b.rotation();
        e.heading += std::abs(std::remainder(std::atan2(R(1, 0), R(0, 0)) - (end[2] - start[2]), 2 * CV_PI));
        e.position += std::hypot(b.position[0] - trueDisplacement[0], b.position[1] - trueDisplacement[1]);
        e.fewestStandstillUpdates = std::min(e.fewestStandstillUpdates, p.standstillUpdates());
        e.mostStandstillUpdates = std::max(e.mostStandstillUpdates, p.standstillUpdates());
    }
    e.heading /= seeds;
    e.position /= seeds;
    return e;
}

}  // namespace opencv_test

#endif
