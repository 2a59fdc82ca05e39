// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OmniVisualOdometry on degraded sensor data (issue #17): each case of cv::omnisim::SequenceDegradation on a short
// rendered office flight, and a sudden fast yaw. Every run must finish with finite poses and covariances and
// report the case in its per-frame status and events.
#include "test_precomp.hpp"
#include "rendered_flight.hpp"

namespace opencv_test {
namespace {
using namespace cv::omnivio::test_support;

const RenderedFlight& office() {
    static const RenderedFlight f(SceneType::OFFICE_EIGHT, 300, 320);  // 10 s
    return f;
}

/** A run over a degraded flight: the results of every frame fed and the trajectory. */
struct DegradedRun {
    std::vector<VoFrameResult> results;
    Trajectory estimate;
    std::vector<double> degradedTimes;  // the frames' original times whose image was degraded
    int delivered = 0;                  // frames given to the odometry

    int countStatus(VoTrackingStatus s) const {
        return (int)std::count_if(results.begin(), results.end(),
                                  [s](const VoFrameResult& r) { return r.status == s; });
    }
    int countEvent(VoEventType e) const {
        return (int)std::count_if(results.begin(), results.end(),
                                  [e](const VoFrameResult& r) { return r.hasEvent(e); });
    }
    bool tracksAtTheEnd() const { return !results.empty() && results.back().status == VoTrackingStatus::TRACKING; }
};

DegradedRun runDegraded(const RenderedFlight& f, const DegradationOptions& d, bool imu, OmniVoOptions o) {
    o.useImu = imu;
    OmniVisualOdometry vo(f.camera, o, f.mask);
    const SequenceDegradation degradation(d);
    std::vector<double> times;
    for (const StampedPose& p : f.truth) times.push_back(p.t);
    const std::vector<double> delivered = degradation.frameTimes(times);
    const std::vector<ImuSample> samples = degradation.imu(f.imu);
    DegradedRun run;
    size_t k = 0;
    for (int i = 0; i < (int)f.images.size(); ++i) {
        for (; k < samples.size() && samples[k].t <= times[i]; ++k)
            vo.feedImu(samples[k].t, samples[k].gyro, samples[k].acc);
        if (!degradation.keepFrame(i, times[i])) continue;
        Mat image = f.images[i].clone();
        if (degradation.degradeImage(i, times[i], image)) run.degradedTimes.push_back(times[i]);
        const VoFrameResult& r = vo.feedImage(delivered[i], image);
        ++run.delivered;
        for (const StampedPose& p : r.backfill)
            if (run.estimate.empty() || p.t > run.estimate.back().t) run.estimate.push_back(p);
        if (r.poseValid && (run.estimate.empty() || r.pose.t > run.estimate.back().t)) run.estimate.push_back(r.pose);
        run.results.push_back(r);
    }
    return run;
}

DegradedRun runDegraded(const RenderedFlight& f, const DegradationOptions& d, bool imu) {
    return runDegraded(f, d, imu, smallImageOptions(imu));
}

DegradationOptions degradation(DegradationCase kind, double start = 3, double duration = 2, double rate = 0.2) {
    DegradationOptions d;
    d.kind = kind;
    d.seed = 7;
    d.start = start;
    d.duration = duration;
    d.rate = rate;
    return d;
}

/** No NaN or Inf in any pose, backfill or covariance the odometry gave out. */
void expectFinite(const DegradedRun& run) {
    for (const VoFrameResult& r : run.results) {
        if (r.poseValid) {
            EXPECT_TRUE(finitePose(r.pose)) << "frame " << r.frame;
            EXPECT_TRUE(std::isfinite(cv::norm(Mat(r.covariance)))) << "frame " << r.frame;
        }
        for (const StampedPose& p : r.backfill) EXPECT_TRUE(finitePose(p)) << "backfill of frame " << r.frame;
        EXPECT_TRUE(std::isfinite(r.scale)) << "frame " << r.frame;
    }
}

/** Position error of the estimate at time t after aligning it (se3) on the poses before `before`. */
double errorAt(const RenderedFlight& f, const Trajectory& est, double before, double t) {
    Trajectory head;
    for (const StampedPose& p : est)
        if (p.t < before) head.push_back(p);
    const TrajectoryErrors e = evaluateTrajectory(f.truth, head, Alignment::SE3);
    for (const StampedPose& p : est)
        if (std::abs(p.t - t) < 1e-6) {
            const Vec3d aligned = e.transform.apply(p.position);
            for (const StampedPose& g : f.truth)
                if (std::abs(g.t - t) < 1e-6) return cv::norm(aligned - g.position);
        }
    return std::numeric_limits<double>::infinity();
}

/** The image cases: each degraded frame is skipped (status imu-bridging with the IMU, lost without) and the
    odometry tracks again afterwards. */
void checkSkippedFrames(DegradationCase kind) {
    for (bool imu : {true, false}) {
        const DegradedRun run = runDegraded(office(), degradation(kind), imu);
        expectFinite(run);
        ASSERT_GE(run.degradedTimes.size(), 5u);
        int skipped = 0;
        for (const VoFrameResult& r : run.results) {
            const bool degraded =
                std::find(run.degradedTimes.begin(), run.degradedTimes.end(), r.t) != run.degradedTimes.end();
            EXPECT_EQ(degraded, r.hasEvent(VoEventType::DARK_FRAME_SKIPPED)) << "frame " << r.frame << " " << imu;
            if (!degraded) continue;
            ++skipped;
            EXPECT_EQ(imu ? VoTrackingStatus::IMU_BRIDGING : VoTrackingStatus::LOST, r.status) << r.frame;
            EXPECT_EQ(imu, r.poseValid) << r.frame;
        }
        EXPECT_EQ((int)run.degradedTimes.size(), skipped);
        EXPECT_TRUE(run.tracksAtTheEnd()) << imu;
    }
}

TEST(Omnivio_DegradedData, black_frames_are_skipped) { checkSkippedFrames(DegradationCase::BLACK_FRAMES); }

TEST(Omnivio_DegradedData, blank_frames_are_skipped) { checkSkippedFrames(DegradationCase::BLANK_FRAMES); }

TEST(Omnivio_DegradedData, overexposed_frames_are_skipped) { checkSkippedFrames(DegradationCase::OVEREXPOSED_FRAMES); }

// The blackout starts at 5 s: the fused velocity of these small images needs the first seconds to settle.
TEST(Omnivio_DegradedData, lens_covered_for_2s_is_bridged_by_the_imu_then_reattached) {
    const RenderedFlight& f = office();
    const DegradedRun run = runDegraded(f, degradation(DegradationCase::LENS_COVERED, 5, 2), true);
    expectFinite(run);
    double lastCovariance = 0;
    int bridged = 0, firstBack = -1;
    for (const VoFrameResult& r : run.results) {
        const bool covered = r.t >= 5 && r.t < 7;
        if (covered) {
            EXPECT_EQ(VoTrackingStatus::IMU_BRIDGING, r.status) << r.frame;
            ASSERT_TRUE(r.poseValid) << r.frame;
            // Propagation only: the position uncertainty grows frame by frame.
            const double trace = r.covariance(3, 3) + r.covariance(4, 4) + r.covariance(5, 5);
            if (bridged++ > 0) EXPECT_GT(trace, lastCovariance) << r.frame;
            lastCovariance = trace;
        } else if (r.t >= 7 && firstBack < 0) {
            firstBack = (int)r.frame;
            EXPECT_TRUE(r.hasEvent(VoEventType::FRAME_GAP)) << r.eventText();  // the stale tracks are dropped
            EXPECT_EQ(VoTrackingStatus::LOST, r.status);
        }
    }
    EXPECT_EQ(60, bridged);
    ASSERT_GE(firstBack, 0);
    // Re-initialised as segment 1 and tracking again; every frame after the blackout has a pose (the EKF's while
    // the VO initialises).
    int reinitialising = 0, trackedAfter = 0;
    for (const VoFrameResult& r : run.results) {
        if (r.frame <= firstBack) continue;
        EXPECT_TRUE(r.poseValid) << r.frame;
        reinitialising += r.status == VoTrackingStatus::REINITIALIZING;
        if (r.status == VoTrackingStatus::TRACKING) {
            ++trackedAfter;
            EXPECT_EQ(1, r.segment) << r.frame;
        }
    }
    EXPECT_GE(reinitialising, 1);
    EXPECT_GT(trackedAfter, 60);
    // The returned frames were matched against the map of the last frame before the blackout (relocalizationSeconds),
    // while the new segment initialised, within the next second.
    EXPECT_GE(run.countEvent(VoEventType::RELOCALIZED), 1);
    for (const VoFrameResult& r : run.results)
        if (r.hasEvent(VoEventType::RELOCALIZED)) {
            EXPECT_GE(r.t, 7.0) << r.eventText();
            EXPECT_LE(r.t, 8.0) << r.eventText();
        }
    // The new segment continues the relocalised pose: 1 s after the camera's return the error is within 2x the
    // pre-blackout error + 0.15 m (the bench's "recovered"; measured here: see the log).
    const double before = errorAt(f, run.estimate, 5.0, f.truth[149].t);
    for (int i : {90, 120, 149, 165, 180, 195, 210, 225, 240, 270, 299})
        std::cout << "t " << f.truth[i].t << " error " << errorAt(f, run.estimate, 5.0, f.truth[i].t) << std::endl;
    const double after = errorAt(f, run.estimate, 5.0, f.truth[240].t);
    std::cout << "lens covered 5-7 s: error " << before << " m before, " << after << " m at 8 s" << std::endl;
    ASSERT_TRUE(std::isfinite(before) && std::isfinite(after));
    EXPECT_LT(after, 2 * before + 0.15);
}

TEST(Omnivio_DegradedData, lens_covered_without_imu_starts_a_new_segment) {
    const DegradedRun run = runDegraded(office(), degradation(DegradationCase::LENS_COVERED, 3, 2), false);
    expectFinite(run);
    int covered = 0, maxSegment = -1;
    for (const VoFrameResult& r : run.results) {
        if (r.t >= 3 && r.t < 5) {
            ++covered;
            EXPECT_EQ(VoTrackingStatus::LOST, r.status) << r.frame;
            EXPECT_FALSE(r.poseValid) << r.frame;
        }
        maxSegment = std::max(maxSegment, r.segment);
    }
    EXPECT_EQ(60, covered);
    EXPECT_EQ(1, maxSegment);  // one new segment after the blackout
    EXPECT_EQ(1, run.countEvent(VoEventType::FRAME_GAP));
    EXPECT_GE(run.countStatus(VoTrackingStatus::REINITIALIZING), 1);
    EXPECT_TRUE(run.tracksAtTheEnd());
}

TEST(Omnivio_DegradedData, dropped_frames) {
    for (bool imu : {true, false}) {
        const DegradedRun run = runDegraded(office(), degradation(DegradationCase::DROPPED_FRAMES, 3, 2, 0.3), imu);
        expectFinite(run);
        EXPECT_LT(run.delivered, 300 - 10) << imu;
        EXPECT_GT(run.countStatus(VoTrackingStatus::TRACKING), run.delivered * 3 / 4) << imu;
        EXPECT_TRUE(run.tracksAtTheEnd()) << imu;
    }
}

/** The timestamp cases: each frame whose time does not increase is rejected with an event, the others go on. */
void checkRejectedTimestamps(DegradationCase kind) {
    const RenderedFlight& f = office();
    std::vector<double> times;
    for (const StampedPose& p : f.truth) times.push_back(p.t);
    const std::vector<double> delivered = SequenceDegradation(degradation(kind)).frameTimes(times);
    int backwards = 0;
    double latest = -1;
    for (double t : delivered) {
        backwards += !(t > latest);
        latest = std::max(latest, t);
    }
    ASSERT_GE(backwards, 5);
    for (bool imu : {true, false}) {
        const DegradedRun run = runDegraded(f, degradation(kind), imu);
        expectFinite(run);
        EXPECT_EQ(backwards, run.countStatus(VoTrackingStatus::REJECTED)) << imu;
        EXPECT_EQ(backwards, run.countEvent(VoEventType::FRAME_REJECTED)) << imu;
        for (const VoFrameResult& r : run.results)
            if (r.status == VoTrackingStatus::REJECTED) EXPECT_FALSE(r.poseValid);
        EXPECT_TRUE(run.tracksAtTheEnd()) << imu;
    }
}

TEST(Omnivio_DegradedData, duplicate_timestamps_are_rejected_per_frame) {
    checkRejectedTimestamps(DegradationCase::DUPLICATE_TIMESTAMPS);
}

TEST(Omnivio_DegradedData, nonmonotonic_timestamps_are_rejected_per_frame) {
    checkRejectedTimestamps(DegradationCase::NONMONOTONIC_TIMESTAMPS);
}

TEST(Omnivio_DegradedData, imu_gap_is_reported) {
    const DegradedRun run = runDegraded(office(), degradation(DegradationCase::IMU_GAP, 3, 0.5), true);
    expectFinite(run);
    EXPECT_GE(run.countEvent(VoEventType::IMU_GAP), 1);
    EXPECT_TRUE(run.tracksAtTheEnd());
}

TEST(Omnivio_DegradedData, imu_spikes_are_rejected) {
    const DegradedRun run = runDegraded(office(), degradation(DegradationCase::IMU_SPIKES, 3, 2, 0.05), true);
    expectFinite(run);
    int rejected = 0;
    for (const VoFrameResult& r : run.results) rejected += r.hasEvent(VoEventType::IMU_SAMPLE_REJECTED);
    EXPECT_GE(rejected, 5);  // 400 samples in the window, 5 % spiking
    EXPECT_TRUE(run.tracksAtTheEnd());
    // Without the rejection the spikes (50 rad/s, 300 m/s^2) throw the EKF off; with it the error stays as clean.
    const DegradedRun clean = runDegraded(office(), degradation(DegradationCase::NONE), true);
    const TrajectoryErrors e = evaluateTrajectory(office().truth, run.estimate, Alignment::SE3);
    const TrajectoryErrors c = evaluateTrajectory(office().truth, clean.estimate, Alignment::SE3);
    std::cout << "imu spikes: ATE " << e.ate_rmse_m << " m (clean " << c.ate_rmse_m << " m)" << std::endl;
    EXPECT_LT(e.ate_rmse_m, 2 * c.ate_rmse_m + 0.05);
}

TEST(Omnivio_DegradedData, imu_saturation_is_reported) {
    OmniVoOptions o = smallImageOptions(true);
    const DegradationOptions d = degradation(DegradationCase::IMU_SATURATION, 3, 2);
    o.imuGyroRange = d.gyroRange;  // 0.2 rad/s: the flight's rates stay below before 3 s, reach 0.31 in 3-5 s
    o.imuAccRange = d.accRange;
    const DegradedRun run = runDegraded(office(), d, true, o);
    expectFinite(run);
    EXPECT_GE(run.countEvent(VoEventType::IMU_SATURATED), 1);
    for (const VoFrameResult& r : run.results)
        if (r.hasEvent(VoEventType::IMU_SATURATED)) EXPECT_GE(r.t, 3.0) << r.frame;  // not before the window
    EXPECT_TRUE(run.tracksAtTheEnd());
}

TEST(Omnivio_DegradedData, camera_imu_clock_jump_shows_as_an_imu_gap) {
    DegradationOptions d = degradation(DegradationCase::CLOCK_JUMP, 3);
    d.clockJump = 0.2;
    const DegradedRun run = runDegraded(office(), d, true);
    expectFinite(run);
    EXPECT_GE(run.countEvent(VoEventType::IMU_GAP), 1);
    for (const VoFrameResult& r : run.results) EXPECT_TRUE(r.poseValid || r.t < 1.0) << r.frame;
}

TEST(Omnivio_DegradedData, sudden_fast_yaw) {
    Flight flight(SceneType::OFFICE_EIGHT);
    flight.addYawTurn(3.0, 0.5, CV_PI);  // 180 degrees in 0.5 s: peak 11.8 rad/s
    const RenderedFlight f(SceneType::OFFICE_EIGHT, 180, 320, "good", &flight);
    for (bool imu : {true, false}) {
        const DegradedRun run = runDegraded(f, degradation(DegradationCase::NONE), imu);
        expectFinite(run);
        int lost = 0;
        for (const VoFrameResult& r : run.results) lost += r.status == VoTrackingStatus::LOST;
        std::cout << (imu ? "with" : "without") << " the IMU: " << lost << " lost frames, last segment "
                  << run.results.back().segment << std::endl;
        EXPECT_TRUE(run.tracksAtTheEnd()) << imu;
    }
}

TEST(Omnivio_DegradedData, timestamps_of_rejected_frames_do_not_move_the_state) {
    // A repeated frame changes nothing: the next good frame gives the same pose as without the repeat.
    const RenderedFlight& f = office();
    OmniVisualOdometry a(f.camera, smallImageOptions(), f.mask), b(f.camera, smallImageOptions(), f.mask);
    for (int i = 0; i < 60; ++i) {
        a.feedImage(f.truth[i].t, f.images[i]);
        b.feedImage(f.truth[i].t, f.images[i]);
        if (i == 40) EXPECT_EQ(VoTrackingStatus::REJECTED, b.feedImage(f.truth[i].t, f.images[i + 1]).status);
    }
    ASSERT_TRUE(a.lastResult().poseValid);
    EXPECT_EQ(a.lastResult().pose.position, b.lastResult().pose.position);
    EXPECT_EQ(a.lastResult().frame + 1, b.lastResult().frame);
}

}  // namespace
}  // namespace opencv_test
