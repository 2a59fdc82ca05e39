// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed of FeatureTracker at 480x480 with the default 160 tracks (brief of issue #5: flow + forward-backward
// <= 1.5 ms, detection <= 1 ms on one core). Run e.g.
//   opencv_perf_omnivo --gtest_filter='*Tracker*' --perf_threads=1
// Besides the cycle time, each test prints the mean of the tracker's own stage timings (lastStats()).
#include "perf_precomp.hpp"
#include "opencv2/omnivo/feature_tracker.hpp"
#include <opencv2/imgproc.hpp>
#include <cstdio>

namespace opencv_test {
namespace {

using namespace cv::omnivo;

/** Two frames of one motion and the valid mask: "rendered" = the indoor flight through the exact mirror
(1/30 s apart), "texture" = blurred noise in an annulus moved by (0.6, -0.4) px. */
struct FramePair {
    Mat first, second, mask;
};

FramePair makeFrames(const std::string& kind) {
    FramePair p;
    if (kind == "rendered") {
        const OmniRenderer renderer{HyperbolicCamera(HyperbolicMirrorParams::standard())};
        const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
        const Flight flight(SceneType::INDOOR);
        const double t[2] = {10.0, 10.0 + 1.0 / 30};
        Mat* out[2] = {&p.first, &p.second};
        for (int i = 0; i < 2; ++i) {
            const FlightState st = flight.state(t[i]);
            renderer.render(scene, StampedPose::fromRotation(t[i], st.position, st.R), *out[i], nullptr, uint64(i));
        }
        p.mask = renderer.mask().clone();
        return p;
    }
    Mat noise(480, 480, CV_32F);
    RNG rng(1);
    rng.fill(noise, RNG::UNIFORM, 0.0, 1.0);
    GaussianBlur(noise, noise, Size(), 1.5);
    normalize(noise, noise, 0, 255, NORM_MINMAX);
    noise.convertTo(p.first, CV_8U);
    warpAffine(p.first, p.second, Matx23d(1, 0, 0.6, 0, 1, -0.4), p.first.size(), INTER_LINEAR, BORDER_REFLECT_101);
    p.mask = Mat::zeros(480, 480, CV_8U);
    circle(p.mask, Point(240, 240), 230, Scalar(255), FILLED);
    circle(p.mask, Point(240, 240), 60, Scalar(0), FILLED);
    return p;
}

typedef perf::TestBaseWithParam<std::string> TrackerFrames;

/** Tracking only: the frames alternate, so every step moves all tracks and none needs replacing. */
struct TrackingRun {
    std::string kind;
    FeatureTrackerOptions options;
    FramePair frames;
    FeatureTracker tracker;
    int detected = 0, calls = 0, tracked = 0, redetections = 0;
    double flowMs = 0;

    TrackingRun(const std::string& k, const FeatureTrackerOptions& o)
        : kind(k), options(o), frames(makeFrames(k)), tracker(o, frames.mask) {
        tracker.track(frames.first);
        detected = tracker.lastStats().detected;
    }
    void step() {
        tracker.track(calls % 2 ? frames.first : frames.second);
        ++calls;
        flowMs += tracker.lastStats().flowMs;
        tracked += tracker.lastStats().tracked;
        redetections += tracker.lastStats().detected > 0;
    }
    void report() const {
        std::printf("[ tracker  ] %s, backwardLevels %d: %d corners detected; per tracking call: %.1f tracks kept, "
                    "flow stage %.3f ms (mean over %d calls, %d with re-detection)\n", kind.c_str(),
                    options.backwardLevels, detected, double(tracked) / calls, flowMs / calls, calls, redetections);
        EXPECT_GT(tracked, 0);
    }
};

PERF_TEST_P(TrackerFrames, trackFlowAndForwardBackward, testing::Values("texture", "rendered")) {
    TrackingRun run(GetParam(), FeatureTrackerOptions());
    TEST_CYCLE() run.step();
    run.report();
    SANITY_CHECK_NOTHING();
}

PERF_TEST_P(TrackerFrames, trackCheapBackward, testing::Values("texture", "rendered")) {
    FeatureTrackerOptions o;
    o.backwardLevels = 0;
    TrackingRun run(GetParam(), o);
    TEST_CYCLE() run.step();
    run.report();
    SANITY_CHECK_NOTHING();
}

// Detection only (after reset): pyramid + FAST + buckets + distance checks.
PERF_TEST_P(TrackerFrames, detectAfterReset, testing::Values("texture", "rendered")) {
    const FramePair frames = makeFrames(GetParam());
    FeatureTracker tracker(FeatureTrackerOptions(), frames.mask);
    int calls = 0, detected = 0;
    double detectMs = 0, pyramidMs = 0;
    TEST_CYCLE() {
        tracker.reset();
        tracker.track(frames.first);
        ++calls;
        detectMs += tracker.lastStats().detectMs;
        pyramidMs += tracker.lastStats().flowMs;  // no tracks: the flow stage is the pyramid build alone
        detected += tracker.lastStats().detected;
    }
    std::printf("[ tracker  ] %s: per detection call: %.1f corners, detection %.3f ms, pyramid %.3f ms "
                "(mean over %d calls)\n", GetParam().c_str(), double(detected) / calls, detectMs / calls,
                pyramidMs / calls, calls);
    EXPECT_GT(detected, 0);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
