// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// estimateImuTimeOffset: known offsets of synthesized IMU data against the flights' camera poses, noisy poses,
// bad input.
#include "test_precomp.hpp"
#include "opencv2/omnivio/time_offset.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

/** Camera poses of the flight at 30 Hz over [0, duration], with rotation noise of rotSigma rad per pose. */
Trajectory cameraPoses(const Flight& flight, double duration, double rotSigma = 0, uint64 seed = 3) {
    Matx33d R_BC;
    Vec3d t_BC;
    Flight::cameraToBody(R_BC, t_BC);
    RNG rng(seed);
    Trajectory poses;
    for (int i = 0; i / 30.0 <= duration; ++i) {
        const FlightState st = flight.state(i / 30.0);
        const cv::Vec3d noise = rv::gaussianVec3(rng, rotSigma);
        poses.push_back(
            StampedPose::fromRotation(st.t, st.position + st.R * t_BC, st.R * R_BC * rotationFromVector(noise)));
    }
    return poses;
}

Matx33d cameraToBodyRotation() {
    Matx33d R_BC;
    Vec3d t_BC;
    Flight::cameraToBody(R_BC, t_BC);
    return R_BC;
}

TEST(Omnivio_TimeOffset, finds_known_offsets_on_the_flights) {
    for (SceneType scene : {SceneType::OFFICE_EIGHT, SceneType::INDOOR}) {
        const Flight flight(scene);
        const Trajectory poses = cameraPoses(flight, 20);
        for (double offset : {0.0, 0.0137, -0.042, 0.08}) {
            // The IMU covers the camera's span in its own clock (as omni_sim writes it).
            const std::vector<ImuSample> imu = synthesizeImu(flight, 200, ImuNoise::preset("good"), 5, offset);
            const ImuTimeOffset e = estimateImuTimeOffset(poses, imu, cameraToBodyRotation(), 0.1);
            EXPECT_NEAR(e.offset, offset, 5e-4) << (int)scene << " " << offset;
            EXPECT_GT(e.intervals, 500);
            EXPECT_GT(e.rotationRateRms, 0.05);
            EXPECT_LT(e.residualRms, 0.05);  // white gyro noise of the 'good' preset over 33 ms, plus its bias walk
        }
    }
}

// White rotation noise of 1 mrad on every pose (a VO's is smaller and correlated): over 20 s of the smooth
// figure-of-eight the offset shows only through the changes of the rate, so the estimate scatters by milliseconds
// (measured over these 10 seeds: RMS 2.5 ms, worst 5.3 ms).
TEST(Omnivio_TimeOffset, noisy_poses_as_from_a_visual_odometry) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, ImuNoise::preset("good"), 5, 0.025);
    double sumSq = 0;
    for (uint64 seed = 1; seed <= 10; ++seed) {
        const ImuTimeOffset e =
            estimateImuTimeOffset(cameraPoses(flight, 20, 1e-3, seed), imu, cameraToBodyRotation(), 0.1);
        EXPECT_NEAR(e.offset, 0.025, 6e-3) << seed;
        sumSq += (e.offset - 0.025) * (e.offset - 0.025);
    }
    const double rms = std::sqrt(sumSq / 10);
    EXPECT_LT(rms, 3.5e-3);
    std::cout << "1 mrad pose noise, 10 seeds: offset error RMS " << rms * 1e3 << " ms" << std::endl;
}

TEST(Omnivio_TimeOffset, a_wrong_camera_rotation_is_seen_in_the_residual) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const Trajectory poses = cameraPoses(flight, 20);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, ImuNoise::preset("ideal"), 5, 0.01);
    const ImuTimeOffset right = estimateImuTimeOffset(poses, imu, cameraToBodyRotation(), 0.1);
    const ImuTimeOffset wrong =
        estimateImuTimeOffset(poses, imu, cameraToBodyRotation() * rotationFromVector(Vec3d(0.3, 0, 0)), 0.1);
    EXPECT_NEAR(right.offset, 0.01, 2e-4);
    EXPECT_GT(wrong.residualRms, 5 * right.residualRms);
}

TEST(Omnivio_TimeOffset, bad_input_throws_naming_the_parameter) {
    const Flight flight(SceneType::OFFICE_EIGHT);
    const Trajectory poses = cameraPoses(flight, 5);
    const std::vector<ImuSample> imu = synthesizeImu(flight, 200, ImuNoise::preset("good"), 5);
    const Matx33d R = cameraToBodyRotation();
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, imu, R, 0); }, "maxOffset"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, imu, R, std::nan("")); }, "maxOffset"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, imu, R * 2.0, 0.1); }, "R_BC"));
    EXPECT_TRUE(throwsCvErrorNaming(
        [&] { estimateImuTimeOffset(Trajectory(poses.begin(), poses.begin() + 5), imu, R, 0.1); }, "cameraPoses"));
    Trajectory unordered = poses;
    std::swap(unordered[3], unordered[4]);
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(unordered, imu, R, 0.1); }, "cameraPoses"));
    Trajectory nan = poses;
    nan[2].position[0] = std::nan("");
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(nan, imu, R, 0.1); }, "cameraPoses[2]"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, std::vector<ImuSample>(), R, 0.1); }, "imu"));
    std::vector<ImuSample> badImu = imu;
    badImu[7].t = badImu[6].t;
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, badImu, R, 0.1); }, "imu"));
    // The IMU far from the poses in time: nothing to compare.
    std::vector<ImuSample> late = imu;
    for (ImuSample& s : late) s.t += 100;
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(poses, late, R, 0.1); }, "imu covers"));
    // A camera that does not rotate.
    Trajectory still = poses;
    for (StampedPose& p : still) p.orientation = Quatd(1, 0, 0, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { estimateImuTimeOffset(still, imu, R, 0.1); }, "barely rotate"));
}

}  // namespace
}  // namespace opencv_test
