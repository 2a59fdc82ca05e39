// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Closed-loop smoke run: small images, a short take-off; the pose stays finite and the drone reaches the
// first waypoint. And the pipeline's bad input.
#include "test_precomp.hpp"
#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnicam/polynomial_camera.hpp"

namespace opencv_test {
namespace {

TEST(FlyPi_ClosedLoop, short_take_off_reaches_the_first_waypoint) {
    FlyPiConfig cfg = defaultFlyPiConfig();
    cfg.sim.imageSize = 160;
    cfg.vo.tracker.maxFeatures = 80;
    Mission m;
    m.speed = 0.6;
    Waypoint w;
    w.position = cv::Vec3d(0, 0, 0.6);
    w.hoverSeconds = 1.0;
    w.tolerance = 0.15;
    m.waypoints.push_back(w);
    w.position = cv::Vec3d(0.3, 0, 0.6);
    m.waypoints.push_back(w);
    SimRunOptions o;
    o.maxSeconds = 4.0;  // settle 0.5 s + 2 s leg + the hover
    ClosedLoopSimulation sim(cfg, m, o);
    size_t frames = 0, valid = 0;
    const SimReport r = sim.run([&](const SimFrameRecord& f) {
        ++frames;
        if (!f.processed || !f.estimate.valid) return;
        ++valid;
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(std::isfinite(f.estimateWorld.position[i])) << f.t;
            ASSERT_TRUE(std::isfinite(f.truth.position[i])) << f.t;
        }
    });
    EXPECT_TRUE(r.completed) << r.failure;
    EXPECT_GE(frames, 115u);  // 4 s at 30 Hz
    EXPECT_GT(valid, frames / 2);
    ASSERT_EQ(r.reached.size(), 2u);
    EXPECT_TRUE(r.reached[0]) << "closest approach " << r.waypointMiss[0] << " m";
    EXPECT_LT(r.trackingMax, 0.3);
}

/** A climb to a hover at 0.4 m, then 0.2 m sideways; the hold waits for a scale sigma no EKF reaches. */
SimReport runWithHold(double readyScaleSigma, std::vector<SimFrameRecord>& frames) {
    FlyPiConfig cfg = defaultFlyPiConfig();
    cfg.sim.imageSize = 160;
    cfg.vo.tracker.maxFeatures = 80;
    cfg.sim.readyScaleSigma = readyScaleSigma;
    cfg.sim.readyTimeoutSeconds = 1.0;
    Mission m;
    m.speed = 0.6;
    Waypoint w;
    m.waypoints.push_back(w);  // the start on the floor
    w.position = cv::Vec3d(0, 0, 0.4);
    w.hoverSeconds = 0.2;
    m.waypoints.push_back(w);
    w.position = cv::Vec3d(0.2, 0, 0.4);
    m.waypoints.push_back(w);
    SimRunOptions o;
    o.maxSeconds = 6.0;  // settle 2 s, 1 s to the start point, climb, hover 0.2 s, hold 1 s, most of the last leg
    ClosedLoopSimulation sim(cfg, m, o);
    return sim.run([&](const SimFrameRecord& f) { frames.push_back(f); });
}

TEST(FlyPi_ClosedLoop, mission_holds_at_the_first_hover_until_the_estimator_is_ready) {
    std::vector<SimFrameRecord> held, free;
    const SimReport h = runWithHold(1e-9, held);  // never ready: the hold ends by its timeout
    const SimReport f = runWithHold(0.0, free);   // no hold
    EXPECT_TRUE(h.completed) << h.failure;
    EXPECT_NEAR(h.heldSeconds, 1.0, 1.5 / 30);  // to a frame
    EXPECT_EQ(f.heldSeconds, 0.0);
    ASSERT_FALSE(h.warnings.empty());
    EXPECT_NE(h.warnings[0].find("not ready after a hold"), std::string::npos) << h.warnings[0];
    ASSERT_EQ(held.size(), free.size());
    // Same path until the hover ends; during the hold the command stays at the hover waypoint; after it the path
    // goes on one hold later.
    int holding = 0;
    for (size_t i = 0; i < held.size(); ++i) {
        const cv::Vec3d& c = held[i].commanded;
        if (cv::norm(c - cv::Vec3d(0, 0, 0.4)) < 1e-9 && cv::norm(free[i].commanded - c) > 0.01) ++holding;
        if (cv::norm(free[i].commanded - cv::Vec3d(0.2, 0, 0.4)) < 1e-9) {
            EXPECT_LT(c[0], 0.2 - 1e-3) << "t " << held[i].t << ": the held path must be behind";
        }
    }
    EXPECT_GE(holding, 15);  // most of the 30 frames of the hold (the free path leaves slowly)
}

TEST(FlyPi_Pipeline, bad_input) {
    const FlyPiConfig cfg = defaultFlyPiConfig();
    const cv::omnicam::HyperbolicCamera cam(cv::omnicam::HyperbolicMirrorParams::standardForSize(96));
    const cv::omnicam::PolynomialCamera calib = cv::omnicam::PolynomialCamera::fitToModel(
        cam, cam.params().center, cv::Vec2d(cam.params().selfRadius + 1, cam.rimImageRadius() - 1), 4);
    FlyPiPipeline p(cfg, calib);
    cv::omnidata::ImuSample s;
    s.t = 1;
    s.acc = cv::Vec3d(0, 0, 9.81);
    p.feedImu(s);
    EXPECT_THROW(p.feedImu(s), cv::Exception);  // same time again
    s.t = 2;
    s.gyro[0] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(p.feedImu(s), cv::Exception);
    EXPECT_THROW(p.feedImage(1.0, cv::Mat(50, 50, CV_8U, cv::Scalar(100))), cv::Exception);  // wrong size
    FlyPiConfig bad = cfg;
    bad.controller.maxTiltDeg = -3;
    EXPECT_THROW(FlyPiPipeline q(bad, calib), cv::Exception);
    SimRunOptions o;
    o.cpuSlowdown = 0.5;
    Mission m;
    Waypoint w;
    w.position = cv::Vec3d(0, 0, 1);
    m.waypoints.push_back(w);
    EXPECT_THROW(ClosedLoopSimulation(cfg, m, o), cv::Exception);
    w.position = cv::Vec3d(50, 0, 1);  // outside the room
    m.waypoints.assign(1, w);
    EXPECT_THROW(ClosedLoopSimulation(cfg, m, SimRunOptions()), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
