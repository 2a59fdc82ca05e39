// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed of FeatureTracker at 480x480 with the default 160 tracks (brief of issue #5: flow + forward-backward
// <= 1.5 ms, detection <= 1 ms on one core). Run e.g.
//   opencv_perf_omnivio --gtest_filter='*Tracker*' --perf_threads=1
// Besides the cycle time, each test prints the mean of the tracker's own stage timings (lastStats()).
#include "perf_precomp.hpp"
#include "opencv2/omnivio/feature_tracker.hpp"
#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <map>

namespace opencv_test {
namespace {

/** A short clip and its valid mask: "rendered" = the indoor flight through the exact mirror at 30 Hz,
"texture" = blurred noise in an annulus moving by (0.6, -0.4) px per frame. */
struct Clip {
    std::vector<Mat> frames;
    Mat mask;
};

const int kClipFrames = 16;

Clip makeClip(const std::string& kind) {
    Clip clip;
    clip.frames.resize(kClipFrames);
    if (kind == "rendered") {
        const OmniRenderer renderer{HyperbolicCamera(HyperbolicMirrorParams::standard())};
        const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
        const Flight flight(SceneType::INDOOR);
        for (int i = 0; i < kClipFrames; ++i) {
            const double t = 10.0 + i / 30.0;
            const FlightState st = flight.state(t);
            renderer.render(scene, StampedPose::fromRotation(t, st.position, st.R), clip.frames[i], nullptr, uint64(i));
        }
        clip.mask = renderer.mask().clone();
        return clip;
    }
    Mat noise(480, 480, CV_32F), first;
    RNG rng(1);
    rng.fill(noise, RNG::UNIFORM, 0.0, 1.0);
    GaussianBlur(noise, noise, Size(), 1.5);
    normalize(noise, noise, 0, 255, NORM_MINMAX);
    noise.convertTo(first, CV_8U);
    for (int i = 0; i < kClipFrames; ++i)
        warpAffine(first, clip.frames[i], Matx23d(1, 0, 0.6 * i, 0, 1, -0.4 * i), first.size(), INTER_LINEAR,
                   BORDER_REFLECT_101);
    clip.mask = Mat::zeros(480, 480, CV_8U);
    circle(clip.mask, Point(240, 240), 230, Scalar(255), FILLED);
    circle(clip.mask, Point(240, 240), 60, Scalar(0), FILLED);
    return clip;
}

/** The clip, made once per process (rendering 16 frames takes about a second). */
const Clip& clipOf(const std::string& kind) {
    static std::map<std::string, Clip> clips;
    auto it = clips.find(kind);
    if (it == clips.end()) it = clips.emplace(kind, makeClip(kind)).first;
    return it->second;
}

typedef perf::TestBaseWithParam<std::string> Omnivio_TrackerFrames;

/** Tracking along the clip, forth and back (0, 1, ..., 15, 14, ..., 1, 0, 1, ...) so motion stays smooth
except at the two turns; all tracks stay inside the frames, so calls without re-detection dominate. */
struct TrackingRun {
    std::string kind;
    FeatureTrackerOptions options;
    const Clip& clip;
    FeatureTracker tracker;
    int detected = 0, calls = 0, tracked = 0, redetections = 0;
    int lost[4] = {0, 0, 0, 0};  // flow, forward-backward, patch, mask
    double flowMs = 0, refineMs = 0;
    long refined = 0, reanchored = 0, iterations = 0;

    TrackingRun(const std::string& k, const FeatureTrackerOptions& o)
        : kind(k), options(o), clip(clipOf(k)), tracker(o, clip.mask) {
        tracker.track(clip.frames[0]);
        detected = tracker.lastStats().detected;
    }
    void step() {
        ++calls;
        const int period = 2 * (kClipFrames - 1), phase = calls % period;
        tracker.track(clip.frames[phase < kClipFrames ? phase : period - phase]);
        flowMs += tracker.lastStats().flowMs;
        refineMs += tracker.lastStats().refineMs;
        refined += tracker.lastStats().refined;
        reanchored += tracker.lastStats().reanchored;
        iterations += tracker.lastStats().refineIterations;
        tracked += tracker.lastStats().tracked;
        redetections += tracker.lastStats().detected > 0;
        const TrackerFrameStats& st = tracker.lastStats();
        lost[0] += st.lostFlow;
        lost[1] += st.lostForwardBackward;
        lost[2] += st.lostPatchError;
        lost[3] += st.lostMask;
    }
    void report() const {
        std::printf(
            "[ tracker  ] %s, predictionLevels %d, backwardLevels %d: %d corners detected; per call: %.1f "
            "tracks kept, flow stage %.3f ms (mean over %d calls, %d with re-detection)\n",
            kind.c_str(), options.predictionLevels, options.backwardLevels, detected, double(tracked) / calls,
            flowMs / calls, calls, redetections);
        std::printf("[ tracker  ]   lost per call: flow %.2f, forward-backward %.2f, patch %.2f, mask %.2f\n",
                    double(lost[0]) / calls, double(lost[1]) / calls, double(lost[2]) / calls, double(lost[3]) / calls);
        std::printf(
            "[ tracker  ]   refineHalfWindow %d: refinement %.3f ms per call (part of the flow stage), %.1f "
            "tracks refined, %.2f re-anchored, %.2f iterations per refined track\n",
            options.refineHalfWindow, refineMs / calls, double(refined) / calls, double(reanchored) / calls,
            double(iterations) / std::max(refined, 1L));
        EXPECT_GT(tracked, 0);
    }
};

typedef perf::TestBaseWithParam<tuple<std::string, int, int, int>> Omnivio_TrackerClipMode;

// (clip, predictionLevels, backwardLevels, refineHalfWindow): the defaults (-1, -1, 10), the cheap modes and the
// affine refinement off.
PERF_TEST_P(Omnivio_TrackerClipMode, track,
            testing::Combine(testing::Values("texture", "rendered"), testing::Values(-1, 0), testing::Values(-1, 0),
                             testing::Values(10, 0))) {
    FeatureTrackerOptions o;
    o.predictionLevels = get<1>(GetParam());
    o.backwardLevels = get<2>(GetParam());
    o.refineHalfWindow = get<3>(GetParam());
    TrackingRun run(get<0>(GetParam()), o);
    TEST_CYCLE() run.step();
    run.report();
    SANITY_CHECK_NOTHING();
}

// Detection only (after reset): pyramid + FAST + buckets + distance checks.
PERF_TEST_P(Omnivio_TrackerFrames, detect_after_reset, testing::Values("texture", "rendered")) {
    const Clip& clip = clipOf(GetParam());
    FeatureTracker tracker(FeatureTrackerOptions(), clip.mask);
    int calls = 0, detected = 0;
    double detectMs = 0, pyramidMs = 0;
    TEST_CYCLE() {
        tracker.reset();
        tracker.track(clip.frames[0]);
        ++calls;
        detectMs += tracker.lastStats().detectMs;
        pyramidMs += tracker.lastStats().flowMs;  // no tracks: the flow stage is the pyramid build alone
        detected += tracker.lastStats().detected;
    }
    std::printf(
        "[ tracker  ] %s: per detection call: %.1f corners, detection %.3f ms, pyramid %.3f ms "
        "(mean over %d calls)\n",
        GetParam().c_str(), double(detected) / calls, detectMs / calls, pyramidMs / calls, calls);
    EXPECT_GT(detected, 0);
    SANITY_CHECK_NOTHING();
}

// Replenishing: half of the tracks removed (as if rejected by the geometry), the next frame refills them.
PERF_TEST_P(Omnivio_TrackerFrames, replenish_half, testing::Values("texture", "rendered")) {
    const Clip& clip = clipOf(GetParam());
    FeatureTracker tracker(FeatureTrackerOptions(), clip.mask);
    tracker.track(clip.frames[0]);
    std::vector<int64> drop;
    int calls = 0, detected = 0;
    double detectMs = 0;
    TEST_CYCLE() {
        drop.clear();
        for (size_t i = 0; i < tracker.features().size(); i += 2) drop.push_back(tracker.features()[i].id);
        tracker.remove(drop);
        ++calls;
        tracker.track(clip.frames[calls % 2]);
        detectMs += tracker.lastStats().detectMs;
        detected += tracker.lastStats().detected;
    }
    std::printf("[ tracker  ] %s: per replenishing call: %.1f corners added, detection %.3f ms (mean over %d calls)\n",
                GetParam().c_str(), double(detected) / calls, detectMs / calls, calls);
    EXPECT_GT(detected, 0);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
