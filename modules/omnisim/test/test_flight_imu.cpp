// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Flights (lengths, smoothness, quadrotor attitude) and IMU synthesis (integrates back, noise densities).
#include "test_precomp.hpp"
#include <cstdio>
#include <fstream>

namespace opencv_test {
namespace {

// Log map written out (cv::Rodrigues returns zero for rotations below 1e-5 rad).
Vec3d logSO3(const Matx33d& R) {
    const Vec3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
    const double s = cv::norm(v), theta = std::atan2(s, 0.5 * (trace(R) - 1));
    return s < 1e-15 ? v : v * (theta / s);
}

Matx33d expSO3(const Vec3d& w) {
    Matx33d R;
    Rodrigues(w, R);
    return R;
}

// A seed gives the same IMU noise with every compiler (src/random_draws.hpp: the three components of a noise
// vector were the arguments of one constructor, drawn in the opposite order by clang). Independent expectation:
// the generator's draws replayed in the documented order, z first.
TEST(Omnisim_ImuSynthesizer, noise_of_a_seed_is_the_same_with_every_compiler) {
    ImuNoise noise;
    noise.gyroNoise = 0.01;
    const double rate = 100;
    ImuSynthesizer imu(rate, noise, 7);
    const Vec3d gyro = imu.sample(FlightState()).gyro;
    RNG rng(7);
    const double z = rng.gaussian(0.01 * std::sqrt(rate)), y = rng.gaussian(0.01 * std::sqrt(rate)),
                 x = rng.gaussian(0.01 * std::sqrt(rate));
    EXPECT_DOUBLE_EQ(gyro[0], x);
    EXPECT_DOUBLE_EQ(gyro[1], y);
    EXPECT_DOUBLE_EQ(gyro[2], z);
}

TEST(Omnisim_Flight, lengths_durations_and_endpoints_of_the_three_scenes) {
    const Flight urban(SceneType::URBAN_CANYON), indoor(SceneType::INDOOR), office(SceneType::OFFICE_EIGHT);
    EXPECT_NEAR(urban.pathLength(), 400.0, 0.01);
    EXPECT_NEAR(indoor.pathLength(), 3 * CV_PI * 3.0, 0.01);  // three circles of 3 m diameter
    EXPECT_NEAR(office.pathLength(), 19.4, 0.01);
    EXPECT_DOUBLE_EQ(office.duration(), 38.4);
    // The sampled trajectory has the same length (30 Hz chords).
    EXPECT_NEAR(pathLength(office.sample(30)), 19.4, 0.02);
    for (const Flight* f : {&urban, &indoor, &office}) {
        const FlightState a = f->state(0), b = f->state(f->duration());
        EXPECT_LT(cv::norm(a.velocity), 1e-12);  // starts and ends at rest
        EXPECT_LT(cv::norm(b.velocity), 1e-12);
        EXPECT_LT(cv::norm(a.acceleration), 1e-9);
    }
    // Office figure-of-eight and indoor circles land where they started (thesis Fig. 2.21).
    EXPECT_LT(cv::norm(office.state(0).position - office.state(office.duration()).position), 1e-9);
    EXPECT_LT(cv::norm(indoor.state(0).position - indoor.state(indoor.duration()).position), 1e-9);
    EXPECT_THROW(urban.state(-1), cv::Exception);
    EXPECT_THROW(urban.state(1000), cv::Exception);
    EXPECT_THROW(parseScene("moon"), cv::Exception);
    EXPECT_EQ(parseScene(sceneName(SceneType::INDOOR)), SceneType::INDOOR);
}

TEST(Omnisim_Flight, derivatives_are_consistent_and_continuous) {
    const Flight f(SceneType::OFFICE_EIGHT);
    const double h = 1e-5;
    for (double t : {0.5, 2.9999, 3.0, 3.0001, 10.0, 20.0, 35.4, 38.0}) {
        const FlightState s = f.state(t), p = f.state(t + h), m = f.state(t - h);
        EXPECT_LT(cv::norm((p.position - m.position) / (2 * h) - s.velocity), 1e-6) << t;
        EXPECT_LT(cv::norm((p.velocity - m.velocity) / (2 * h) - s.acceleration), 1e-4) << t;
        // Acceleration (hence attitude) is continuous: no jump across the end of the speed ramp.
        EXPECT_LT(cv::norm(p.acceleration - m.acceleration), 1e-3) << t;
        // omega integrates the attitude: R(t + h) ~ R(t) exp(omega h).
        const Matx33d predicted = s.R * expSO3(s.omegaBody * h);
        EXPECT_LT(cv::norm(predicted - p.R, NORM_INF), 1e-9) << t;
    }
    // Quadrotor-like: thrust axis along a + g, heading along the path.
    const FlightState s = f.state(15.0);
    Vec3d thrust = s.acceleration + Vec3d(0, 0, 9.81);
    thrust /= cv::norm(thrust);
    EXPECT_LT(cv::norm(Vec3d(s.R(0, 2), s.R(1, 2), s.R(2, 2)) - thrust), 1e-12);
    const Vec3d xb(s.R(0, 0), s.R(1, 0), 0), v(s.velocity[0], s.velocity[1], 0);
    EXPECT_GT(xb.dot(v) / (cv::norm(xb) * cv::norm(v)), 0.999);
}

// Strapdown integration (reference implementation for the test): attitude by the midpoint rate, velocity
// and position with the trapezoidal world acceleration.
void integrate(const std::vector<ImuSample>& imu, const FlightState& start, Vec3d& p, Vec3d& v, Matx33d& R,
               double tEnd) {
    p = start.position;
    v = start.velocity;
    R = start.R;
    const Vec3d g(0, 0, -9.81);
    for (size_t i = 0; i + 1 < imu.size() && imu[i + 1].t <= tEnd + 1e-9; ++i) {
        const double dt = imu[i + 1].t - imu[i].t;
        const Matx33d R1 = R * expSO3(0.5 * (imu[i].gyro + imu[i + 1].gyro) * dt);
        const Vec3d a0 = R * imu[i].acc + g, a1 = R1 * imu[i + 1].acc + g;
        p += v * dt + (a0 * (1.0 / 3) + a1 * (1.0 / 6)) * dt * dt;
        v += 0.5 * (a0 + a1) * dt;
        R = R1;
    }
}

TEST(Omnisim_Imu, ideal_imu_integrates_back_to_the_trajectory) {
    for (SceneType scene : {SceneType::INDOOR, SceneType::OFFICE_EIGHT}) {
        const Flight f(scene);
        const std::vector<ImuSample> imu = synthesizeImu(f, 200, ImuNoise::preset("ideal"));
        ASSERT_EQ(imu.size(), (size_t)std::floor(f.duration() * 200 + 1e-9) + 1);
        Vec3d p, v;
        Matx33d R;
        const double tEnd = 20.0;
        integrate(imu, f.state(0), p, v, R, tEnd);
        const FlightState truth = f.state(tEnd);
        // Dead reckoning over 20 s drifts only by the integration error of 200 Hz samples.
        EXPECT_LT(cv::norm(p - truth.position), 0.01) << sceneName(scene);  // measured 2.1 mm (indoor)
        EXPECT_LT(cv::norm(v - truth.velocity), 0.002) << sceneName(scene);
        EXPECT_LT(cv::norm(logSO3(R.t() * truth.R)), 1e-3) << sceneName(scene);
    }
}

TEST(Omnisim_Imu, noise_and_bias_follow_the_densities) {
    const Flight f(SceneType::INDOOR);
    ImuNoise noise = ImuNoise::preset("good");
    const std::vector<ImuSample> ideal = synthesizeImu(f, 200, ImuNoise::preset("ideal"));
    noise.gyroBiasWalk = noise.accBiasWalk = 0;  // white noise only: the sample std is sigma sqrt(rate)
    const std::vector<ImuSample> noisy = synthesizeImu(f, 200, noise, 42, 0.005);
    ASSERT_EQ(ideal.size(), noisy.size());
    double sg = 0, sa = 0;
    for (size_t i = 0; i < ideal.size(); ++i) {
        EXPECT_NEAR(noisy[i].t - ideal[i].t, 0.005, 1e-12);  // time offset
        const Vec3d dg = noisy[i].gyro - ideal[i].gyro, da = noisy[i].acc - ideal[i].acc;
        sg += dg.dot(dg);
        sa += da.dot(da);
    }
    const double n = 3.0 * ideal.size();
    EXPECT_NEAR(std::sqrt(sg / n), noise.gyroNoise * std::sqrt(200.0), 0.03 * noise.gyroNoise * std::sqrt(200.0));
    EXPECT_NEAR(std::sqrt(sa / n), noise.accNoise * std::sqrt(200.0), 0.03 * noise.accNoise * std::sqrt(200.0));
    // Bias random walk: after T seconds the bias spread is sigma_b sqrt(T); check over many seeds.
    ImuNoise walk;
    walk.gyroBiasWalk = 1e-3;
    double spread = 0;
    const int seeds = 40;
    for (int s = 0; s < seeds; ++s) {
        const std::vector<ImuSample> w = synthesizeImu(f, 200, walk, 100 + s);
        const Vec3d d = w.back().gyro - ideal.back().gyro;
        spread += d.dot(d);
    }
    EXPECT_NEAR(std::sqrt(spread / (3 * seeds)), 1e-3 * std::sqrt(f.duration()), 0.3e-3 * std::sqrt(f.duration()));
    EXPECT_THROW(ImuNoise::preset("perfect"), cv::Exception);
    EXPECT_THROW(synthesizeImu(f, 0, noise), cv::Exception);
}

TEST(Omnisim_Imu, csv_round_trip_and_bad_files) {
    const Flight f(SceneType::OFFICE_EIGHT);
    std::vector<ImuSample> imu = synthesizeImu(f, 200, ImuNoise::preset("cheap"), 3);
    imu.resize(100);
    const std::string path = cv::tempfile("_imu.csv");
    writeImuCsv(path, imu);
    const std::vector<ImuSample> back = readImuCsv(path);
    ASSERT_EQ(back.size(), imu.size());
    for (size_t i = 0; i < imu.size(); ++i) {
        EXPECT_NEAR(back[i].t, imu[i].t, 1e-9);
        EXPECT_LT(cv::norm(back[i].gyro - imu[i].gyro), 1e-9);
        EXPECT_LT(cv::norm(back[i].acc - imu[i].acc), 1e-9);
    }
    std::remove(path.c_str());
    EXPECT_THROW(readImuCsv("/nonexistent/imu.csv"), cv::Exception);
    EXPECT_THROW(readImuCsv("/"), cv::Exception);
    for (const char* text : {"1000,1,2,3,4,5\n", "1000,1,2,3,4,5,6\n900,1,2,3,4,5,6\n", "1000,1,2,x,4,5,6\n", "#\n"}) {
        const std::string bad = cv::tempfile("_bad_imu.csv");
        std::ofstream(bad) << text;
        EXPECT_TRUE(throwsCvErrorNaming([&] { readImuCsv(bad); }, bad)) << text;
        std::remove(bad.c_str());
    }
}

// issue #19: the urban loop through the street grid.
TEST(Omnisim_UrbanLoop, is_a_closed_kilometre_on_the_street_centrelines_with_a_stop) {
    const Flight f(SceneType::URBAN_LOOP);
    EXPECT_EQ(parseScene("urban_loop"), SceneType::URBAN_LOOP);
    EXPECT_EQ(sceneName(SceneType::URBAN_LOOP), "urban_loop");
    const double B = Flight::urbanLoopBlockSize();
    EXPECT_GT(f.pathLength(), 950.0);
    EXPECT_LT(f.pathLength(), 1050.0);
    const FlightState a = f.state(0), b = f.state(f.duration());
    EXPECT_LT(cv::norm(a.velocity), 1e-12);
    EXPECT_LT(cv::norm(b.velocity), 1e-12);
    EXPECT_LT(cv::norm(b.position - a.position), 3.0);  // closed within a few metres
    // Sampled at 100 Hz: the chord length matches, the path stays within 4 m of a street centreline (the turns
    // cut the corners by a few metres), the speed takes the turn and cruise values, the yaw turns by 90 degrees.
    const double dt = 0.01;
    double chord = 0, maxSpeed = 0, stopStart = -1, longestStop = 0, maxOffCentre = 0;
    Vec3d last = a.position;
    for (double t = 0; t <= f.duration(); t += dt) {
        const FlightState s = f.state(t);
        chord += cv::norm(s.position - last);
        last = s.position;
        const double speed = cv::norm(s.velocity);
        maxSpeed = std::max(maxSpeed, speed);
        const double offX = std::abs(s.position[0] - B * std::round(s.position[0] / B));
        const double offY = std::abs(s.position[1] - B * std::round(s.position[1] / B));
        maxOffCentre = std::max(maxOffCentre, std::min(offX, offY));
        EXPECT_NEAR(s.position[2], 3.5, 1e-9);
        if (t > 5 && t < f.duration() - 5) {  // a stop in the middle of the flight, not the rest at the ends
            if (speed < 1e-9 && stopStart < 0) stopStart = t;
            if (speed >= 1e-9 && stopStart >= 0) {
                longestStop = std::max(longestStop, t - stopStart);
                stopStart = -1;
            }
        }
    }
    EXPECT_NEAR(chord, f.pathLength(), 0.05);
    EXPECT_LT(maxOffCentre, 4.0);
    EXPECT_NEAR(maxSpeed, 10.0, 1e-6);
    EXPECT_NEAR(longestStop, 4.0, 2 * dt);
    // Heading: starts along +x and ends along -y after 4 left and one right turn.
    EXPECT_NEAR(a.R(0, 0), 1.0, 1e-9);
    EXPECT_NEAR(b.R(1, 0), -1.0, 1e-9);
}

TEST(Omnisim_FastYaw, reaches_180_degrees_per_second_on_the_office_path) {
    const Flight f(SceneType::FAST_YAW), office(SceneType::OFFICE_EIGHT);
    EXPECT_EQ(parseScene(sceneName(SceneType::FAST_YAW)), SceneType::FAST_YAW);
    EXPECT_DOUBLE_EQ(f.duration(), office.duration());
    double peak = 0;
    for (double t = 0; t <= f.duration(); t += 0.005) {
        const FlightState s = f.state(t);
        EXPECT_LT(cv::norm(s.position - office.state(t).position), 1e-12);  // the path is the office's
        peak = std::max(peak, std::abs(s.omegaBody[2]));
    }
    EXPECT_GE(peak * 180 / CV_PI, 180.0);  // the "up to 180 deg/s", reached
    EXPECT_LE(peak * 180 / CV_PI, 190.0);
    EXPECT_THROW(parseScene("fast-yaw"), cv::Exception);
}

TEST(Omnisim_Imu, ideal_imu_integrates_back_to_the_new_flights) {
    // The stop and the turns of the loop and the fast yaw turns: C^2 motion, so 200 Hz dead reckoning stays close.
    for (SceneType scene : {SceneType::URBAN_LOOP, SceneType::FAST_YAW}) {
        const Flight f(scene);
        const std::vector<ImuSample> imu = synthesizeImu(f, 200, ImuNoise::preset("ideal"));
        Vec3d p, v;
        Matx33d R;
        const double tEnd = 20.0, tStart = scene == SceneType::URBAN_LOOP ? 30.0 : 0.0;
        std::vector<ImuSample> window;
        for (const ImuSample& s : imu)
            if (s.t >= tStart - 1e-9) window.push_back(s);
        integrate(window, f.state(tStart), p, v, R, tStart + tEnd);
        const FlightState truth = f.state(tStart + tEnd);
        EXPECT_LT(cv::norm(p - truth.position), 0.01) << sceneName(scene);
        EXPECT_LT(cv::norm(v - truth.velocity), 0.002) << sceneName(scene);
        EXPECT_LT(cv::norm(logSO3(R.t() * truth.R)), 1e-3) << sceneName(scene);
    }
}

TEST(Omnisim_UrbanLoop, flies_in_the_streets_clear_of_every_building) {
    const Flight f(SceneType::URBAN_LOOP);
    for (uint64 seed : {0, 7}) {
        const SyntheticScene scene = SyntheticScene::create(SceneType::URBAN_LOOP, seed);
        EXPECT_TRUE(scene.hasSky);
        double nearest = 1e9;
        for (double t = 0; t <= f.duration(); t += 0.5) {
            const Vec3d p = f.state(t).position;
            for (const SceneBox& b : scene.boxes()) {
                if (b.hi[2] <= 0) continue;  // the ground
                double d2 = 0;
                for (int k = 0; k < 2; ++k) {
                    const double d = std::max(0.0, std::max(b.lo[k] - p[k], p[k] - b.hi[k]));
                    d2 += d * d;
                }
                nearest = std::min(nearest, std::sqrt(d2));
            }
        }
        EXPECT_GT(nearest, 2.0) << seed;
    }
}

}  // namespace
}  // namespace opencv_test
