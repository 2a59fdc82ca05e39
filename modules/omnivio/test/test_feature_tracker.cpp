// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// FeatureTracker (thesis 2.2.3 "Feature Set") on synthetic textures with known motion.
#include "test_precomp.hpp"
#include "opencv2/omnivio/feature_tracker.hpp"
#include <opencv2/imgproc.hpp>
#include <opencv2/features2d.hpp>

#include <map>

namespace opencv_test {
namespace {

/** Blurred uniform noise stretched to [128 - 127 c, 128 + 127 c]: corners everywhere, smooth enough for LK. */
Mat makeTexture(Size size, uint64 seed, double contrast = 1.0, double sigma = 1.5) {
    Mat noise(size, CV_32F);
    RNG rng(seed);
    rng.fill(noise, RNG::UNIFORM, 0.0, 1.0);
    GaussianBlur(noise, noise, Size(), sigma);
    normalize(noise, noise, 128 - 127 * contrast, 128 + 127 * contrast, NORM_MINMAX);
    Mat out;
    noise.convertTo(out, CV_8U);
    return out;
}

/** Like makeTexture, but blurred in the Fourier domain, so the texture is periodic: shiftImage() then moves it
without ringing at the image border (a non-periodic texture wraps with a jump there, and the ringing of that jump
reaches the templates of the tracks near the border). */
Mat makePeriodicTexture(Size size, uint64 seed, double sigma = 1.5) {
    Mat noise(size, CV_32F), spectrum;
    RNG rng(seed);
    rng.fill(noise, RNG::UNIFORM, 0.0, 1.0);
    dft(noise, spectrum, DFT_COMPLEX_OUTPUT);
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u) {
            const double fu = (u <= size.width / 2 ? u : u - size.width) / double(size.width);
            const double fv = (v <= size.height / 2 ? v : v - size.height) / double(size.height);
            spectrum.at<Vec2f>(v, u) *= float(std::exp(-2 * CV_PI * CV_PI * sigma * sigma * (fu * fu + fv * fv)));
        }
    idft(spectrum, noise, DFT_REAL_OUTPUT | DFT_SCALE);
    normalize(noise, noise, 1, 255, NORM_MINMAX);
    Mat out;
    noise.convertTo(out, CV_8U);
    return out;
}

/** The image content moved by (dx, dy) pixels, out(x, y) = in(x - dx, y - dy), exactly for the band-limited
texture: a phase ramp in the Fourier domain (periodic borders). cv::warpAffine would quantise the shift to
1/32 px (INTER_TAB_SIZE), too coarse for a 0.05 px check. */
Mat shiftImage(const Mat& in, double dx, double dy) {
    Mat f, spectrum;
    in.convertTo(f, CV_32F);
    dft(f, spectrum, DFT_COMPLEX_OUTPUT);
    const int w = in.cols, h = in.rows;
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const double fu = (u <= w / 2 ? u : u - w) / double(w), fv = (v <= h / 2 ? v : v - h) / double(h);
            const double phase = -2 * CV_PI * (fu * dx + fv * dy);
            const Vec2f z = spectrum.at<Vec2f>(v, u);
            const double c = std::cos(phase), s = std::sin(phase);
            spectrum.at<Vec2f>(v, u) = Vec2f(float(z[0] * c - z[1] * s), float(z[0] * s + z[1] * c));
        }
    Mat back, out;
    idft(spectrum, back, DFT_REAL_OUTPUT | DFT_SCALE);
    back.convertTo(out, CV_8U);
    return out;
}

/** Mirror-like annulus mask (255 between the radii). */
Mat annulusMask(Size size, double inner, double outer) {
    Mat mask(size, CV_8U, Scalar(0));
    const Point c(size.width / 2, size.height / 2);
    circle(mask, c, cvRound(outer), Scalar(255), FILLED);
    circle(mask, c, cvRound(inner), Scalar(0), FILLED);
    return mask;
}

std::map<int64, TrackedFeature> byId(const std::vector<TrackedFeature>& features) {
    std::map<int64, TrackedFeature> m;
    for (const TrackedFeature& f : features) m[f.id] = f;
    return m;
}

int64 maxId(const std::vector<TrackedFeature>& features) {
    int64 m = -1;
    for (const TrackedFeature& f : features) m = std::max(m, f.id);
    return m;
}

/** Shear along x by the Fourier shift theorem: the content at (x, y) moves to (x + k (y - cy), y), exactly for
band-limited rows (periodic borders). */
void shearRows(Mat& f, double k, double cy) {
    Mat spectrum;
    dft(f, spectrum, DFT_ROWS | DFT_COMPLEX_OUTPUT);
    const int w = f.cols;
    for (int y = 0; y < f.rows; ++y) {
        const double shift = k * (y - cy);
        Vec2f* row = spectrum.ptr<Vec2f>(y);
        for (int u = 0; u < w; ++u) {
            const double phase = -2 * CV_PI * (u <= w / 2 ? u : u - w) / double(w) * shift;
            const double c = std::cos(phase), s = std::sin(phase);
            const Vec2f z = row[u];
            row[u] = Vec2f(float(z[0] * c - z[1] * s), float(z[0] * s + z[1] * c));
        }
    }
    idft(spectrum, f, DFT_ROWS | DFT_REAL_OUTPUT | DFT_SCALE);
}

/** The image rotated by theta about centre with three Fourier shears (x by -tan(theta/2), y by sin(theta), x
again): no interpolation kernel, so no smoothing that a tracker could mistake for motion. */
Mat rotateImage(const Mat& in, double theta, Point2d centre) {
    Mat f, out;
    in.convertTo(f, CV_32F);
    const double a = -std::tan(theta / 2), b = std::sin(theta);
    shearRows(f, a, centre.y);
    Mat t = f.t();
    shearRows(t, b, centre.x);
    f = t.t();
    shearRows(f, a, centre.y);
    f.convertTo(out, CV_8U);
    return out;
}

/** Where rotateImage() moves a point (the same three shears applied to the point). */
Point2d rotatePoint(Point2d p, double theta, Point2d centre) {
    const double a = -std::tan(theta / 2), b = std::sin(theta);
    p.x += a * (p.y - centre.y);
    p.y += b * (p.x - centre.x);
    p.x += a * (p.y - centre.y);
    return p;
}

double wrapAngle(double a) {
    while (a > CV_PI) a -= 2 * CV_PI;
    while (a < -CV_PI) a += 2 * CV_PI;
    return a;
}

double median(std::vector<double> v) {
    CV_Assert(!v.empty());
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

/** Tracks first into second (rotateImage(first, theta, centre)); the median position error and the median
relative error of the tracks' azimuth change about the centre (the yaw-rate bias). */
void trackRotation(const FeatureTrackerOptions& o, const Mat& mask, const Mat& first, double theta, Point2d centre,
                   double& medianError, double& azimuthBias) {
    FeatureTracker tracker(o, mask);
    const std::map<int64, TrackedFeature> before = byId(tracker.track(first));
    const std::vector<TrackedFeature>& after = tracker.track(rotateImage(first, theta, centre));
    std::vector<double> errors, ratios;
    for (const TrackedFeature& f : after) {
        const auto it = before.find(f.id);
        if (it == before.end()) continue;
        const Point2d p0(it->second.pixel), p1(f.pixel), expected = rotatePoint(p0, theta, centre);
        errors.push_back(cv::norm(p1 - expected));
        const double a0 = std::atan2(p0.y - centre.y, p0.x - centre.x);
        const double measured = wrapAngle(std::atan2(p1.y - centre.y, p1.x - centre.x) - a0);
        const double truth = wrapAngle(std::atan2(expected.y - centre.y, expected.x - centre.x) - a0);
        ratios.push_back(measured / truth);
    }
    ASSERT_GE(errors.size(), size_t(0.8 * o.maxFeatures));
    medianError = median(errors);
    azimuthBias = median(ratios) - 1;
}

void expectTracksFollowShift(const FeatureTrackerOptions& options) {
    const Mat base = makePeriodicTexture(Size(320, 320), 1);
    FeatureTracker tracker(options);
    const FeatureTrackerOptions& o = tracker.options();
    std::vector<TrackedFeature> previous = tracker.track(base);
    ASSERT_GE(previous.size(), size_t(0.9 * o.maxFeatures));
    for (const TrackedFeature& f : previous) EXPECT_EQ(1, f.age);
    for (size_t i = 1; i < previous.size(); ++i) EXPECT_LT(previous[i - 1].id, previous[i].id);

    const Point2d step(0.37, -0.61);
    for (int k = 1; k <= 3; ++k) {
        const std::vector<TrackedFeature>& now = tracker.track(shiftImage(base, k * step.x, k * step.y));
        ASSERT_LE(now.size(), size_t(o.maxFeatures));
        const std::map<int64, TrackedFeature> before = byId(previous);
        int survivors = 0;
        for (const TrackedFeature& f : now) {
            const auto it = before.find(f.id);
            if (it == before.end()) {
                EXPECT_EQ(1, f.age);  // a new corner
                continue;
            }
            ++survivors;
            EXPECT_EQ(it->second.age + 1, f.age) << "id " << f.id;
            const Point2d expected = Point2d(it->second.pixel) + step;
            const double err = cv::norm(Point2d(f.pixel) - expected);
            EXPECT_LT(err, 0.05) << "id " << f.id << " frame " << k << " at " << f.pixel;
        }
        EXPECT_GE(survivors, int(0.95 * previous.size())) << "frame " << k;
        EXPECT_EQ(survivors, tracker.lastStats().tracked);
        EXPECT_EQ(int(previous.size()) - survivors,
                  tracker.lastStats().lostFlow + tracker.lastStats().lostForwardBackward +
                      tracker.lastStats().lostPatchError + tracker.lastStats().lostMask);
        previous = now;
    }
}

TEST(Omnivio_FeatureTracker, subpixel_shift_moves_every_track_by_the_shift) {
    expectTracksFollowShift(FeatureTrackerOptions());
}

TEST(Omnivio_FeatureTracker, subpixel_shift_without_the_affine_refinement) {
    FeatureTrackerOptions o;
    o.refineHalfWindow = 0;
    expectTracksFollowShift(o);
}

TEST(Omnivio_FeatureTracker, subpixel_shift_with_the_full_backward_check) {
    FeatureTrackerOptions o;
    o.backwardLevels = -1;
    expectTracksFollowShift(o);
}

TEST(Omnivio_FeatureTracker, subpixel_shift_with_the_full_searches) {
    FeatureTrackerOptions o;
    o.predictionLevels = -1;
    o.backwardLevels = -1;
    expectTracksFollowShift(o);
}

TEST(Omnivio_FeatureTracker, prediction_falls_back_to_the_full_search_after_a_jerk) {
    // Smooth motion of 0.5 px per frame, then a jump of 12 px (e.g. dropped frames): the prediction (0.5 px,
    // searched at full resolution only) misses, the full pyramid search of the second pass finds it.
    const Mat base = makeTexture(Size(320, 320), 12);
    FeatureTrackerOptions o;
    o.predictionLevels = 0;
    FeatureTracker tracker(o);
    tracker.track(base);
    tracker.track(shiftImage(base, 0.5, 0));
    tracker.track(shiftImage(base, 1.0, 0));
    const std::vector<TrackedFeature> before = tracker.features();
    ASSERT_GT(before.size(), 100u);
    const std::vector<TrackedFeature>& after = tracker.track(shiftImage(base, 13.0, 0));
    const std::map<int64, TrackedFeature> m = byId(before);
    int followed = 0;
    for (const TrackedFeature& f : after) {
        const auto it = m.find(f.id);
        if (it == m.end()) continue;
        EXPECT_LT(cv::norm(Point2d(f.pixel) - Point2d(it->second.pixel) - Point2d(12, 0)), 0.1) << "id " << f.id;
        ++followed;
    }
    EXPECT_GE(followed, int(0.8 * before.size()));  // some leave the image on the right
}

TEST(Omnivio_FeatureTracker, detections_cover_the_buckets_inside_the_eroded_mask) {
    const Size size(480, 480);
    const Mat mask = annulusMask(size, 60, 230);
    // Strong texture on the left, weak (but detectable) on the right: without buckets the strongest corners
    // would all be on the left.
    Mat image = makeTexture(size, 2, 1.0);
    makeTexture(size, 3, 0.3)(Rect(240, 0, 240, 480)).copyTo(image(Rect(240, 0, 240, 480)));
    FeatureTrackerOptions o;
    FeatureTracker tracker(o, mask);
    const std::vector<TrackedFeature>& f = tracker.track(image);
    ASSERT_EQ(size_t(o.maxFeatures), f.size());
    EXPECT_EQ(o.maxFeatures, tracker.lastStats().detected);

    // Inside the mask with borderMargin to spare (distance to the nearest invalid pixel of the raw mask).
    Mat distance;
    distanceTransform(mask, distance, DIST_L2, DIST_MASK_PRECISE);
    for (const TrackedFeature& t : f)
        EXPECT_GE(distance.at<float>(cvRound(t.pixel.y), cvRound(t.pixel.x)), o.borderMargin - 1.0f) << t.pixel;

    // minDistance between all new corners.
    for (size_t i = 0; i < f.size(); ++i)
        for (size_t j = i + 1; j < f.size(); ++j)
            EXPECT_GE(cv::norm(f[i].pixel - f[j].pixel), o.minDistance) << f[i].pixel << " " << f[j].pixel;

    // The bucket grid spans the eroded annulus: centre +- (230 - margin).
    const Rect area = boundingRect(tracker.erodedMask());
    EXPECT_NEAR(240 - 230 + o.borderMargin, area.x, 1.5);
    EXPECT_NEAR(2 * (230 - o.borderMargin) + 1, area.width, 2.5);

    // Cells at least a third inside the eroded mask get corners.
    std::vector<int> perCell(o.gridCols * o.gridRows, 0);
    for (const TrackedFeature& t : f) {
        const int c = std::min(int((t.pixel.x - area.x) * o.gridCols / area.width), o.gridCols - 1);
        const int r = std::min(int((t.pixel.y - area.y) * o.gridRows / area.height), o.gridRows - 1);
        ++perCell[r * o.gridCols + c];
    }
    int textured = 0, covered = 0;
    for (int r = 0; r < o.gridRows; ++r)
        for (int c = 0; c < o.gridCols; ++c) {
            const Rect cell(area.x + c * area.width / o.gridCols, area.y + r * area.height / o.gridRows,
                            area.width / o.gridCols, area.height / o.gridRows);
            if (countNonZero(tracker.erodedMask()(cell)) < cell.area() / 3) continue;
            ++textured;
            covered += perCell[r * o.gridCols + c] > 0;
        }
    EXPECT_GT(textured, 30);
    EXPECT_GE(covered, int(0.9 * textured)) << covered << " of " << textured;
    int right = 0;
    for (const TrackedFeature& t : f) right += t.pixel.x > 240;
    EXPECT_GE(right, int(0.35 * f.size()));
}

TEST(Omnivio_FeatureTracker, weak_buckets_retry_with_half_the_threshold) {
    // The right half is so flat that FAST at the threshold finds (almost) nothing there, at half of it plenty.
    const Size size(320, 320);
    Mat image = makeTexture(size, 14, 1.0);
    const Rect right(160, 0, 160, 320);
    makeTexture(size, 15, 0.12)(right).copyTo(image(right));
    const FeatureTrackerOptions o;
    std::vector<KeyPoint> full, half;
    FAST(image(right), full, o.fastThreshold, true);
    FAST(image(right), half, o.fastThreshold / 2, true);
    ASSERT_LT(full.size(), 5u) << "test texture too strong";
    ASSERT_GT(half.size(), 100u) << "test texture too weak";

    FeatureTracker tracker(o);
    int inRight = 0;
    for (const TrackedFeature& f : tracker.track(image)) inRight += f.pixel.x >= 163;
    EXPECT_GE(inRight, 20);  // right-half buckets retried; without the retry at most full.size()
}

TEST(Omnivio_FeatureTracker, replenishes_after_most_tracks_are_removed) {
    const Mat base = makeTexture(Size(320, 320), 4);
    FeatureTracker tracker;
    const FeatureTrackerOptions& o = tracker.options();
    const std::vector<TrackedFeature> first = tracker.track(base);
    ASSERT_GE(first.size(), size_t(0.9 * o.maxFeatures));

    tracker.remove({-7, 1000000});  // not live: ignored
    EXPECT_EQ(first.size(), tracker.features().size());
    std::vector<int64> drop;
    std::vector<int64> keep;
    for (size_t i = 0; i < first.size(); ++i) (i % 4 ? drop : keep).push_back(first[i].id);
    tracker.remove(drop);
    ASSERT_EQ(keep.size(), tracker.features().size());

    const std::vector<TrackedFeature>& now = tracker.track(shiftImage(base, 0.5, 0.25));
    EXPECT_GE(double(now.size()), o.replenishRatio * o.maxFeatures);
    EXPECT_GT(tracker.lastStats().detected, 0);
    const std::map<int64, TrackedFeature> m = byId(now);
    int kept = 0;
    for (int64 id : keep) kept += m.count(id) ? 1 : 0;
    EXPECT_GE(kept, int(0.95 * keep.size()));
    for (int64 id : drop) EXPECT_EQ(0u, m.count(id)) << "removed id " << id << " came back";
    for (const TrackedFeature& f : now)
        if (f.age == 1) EXPECT_GT(f.id, maxId(first));
}

TEST(Omnivio_FeatureTracker, no_replenish_while_tracks_are_enough) {
    const Mat base = makeTexture(Size(320, 320), 5);
    FeatureTracker tracker;
    const std::vector<TrackedFeature> first = tracker.track(base);
    std::vector<int64> drop;
    for (size_t i = 0; i < first.size() / 5; ++i) drop.push_back(first[i].id);  // 80 % stay (> 70 %)
    tracker.remove(drop);
    tracker.track(shiftImage(base, 0.2, 0.2));
    EXPECT_EQ(0, tracker.lastStats().detected);
}

/** The texture zoomed out by `scale` about the image centre (tracks there converge, like points near a focus of
contraction). */
Mat zoomAboutCentre(const Mat& in, double scale) {
    const Point2f c((in.cols - 1) * 0.5f, (in.rows - 1) * 0.5f);
    Mat out;
    warpAffine(in, out, getRotationMatrix2D(c, 0, scale), in.size(), INTER_LINEAR, BORDER_REFLECT_101);
    return out;
}

/** Smallest distance between two live tracks. */
double closestPair(const std::vector<TrackedFeature>& f) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < f.size(); ++i)
        for (size_t j = i + 1; j < f.size(); ++j) best = std::min(best, double(cv::norm(f[i].pixel - f[j].pixel)));
    return best;
}

/** Zooms out 4 % per frame for 12 frames; returns the closest pair of live tracks seen and the crowded drops. */
std::pair<double, int> convergeTracks(int crowdDistance, std::vector<TrackedFeature>* last = nullptr) {
    const Mat base = makeTexture(Size(320, 320), 21);
    FeatureTrackerOptions o;
    o.crowdDistance = crowdDistance;
    FeatureTracker tracker(o);
    tracker.track(base);
    double closest = std::numeric_limits<double>::infinity();
    int dropped = 0;
    for (int k = 1; k <= 12; ++k) {
        const std::vector<TrackedFeature>& f = tracker.track(zoomAboutCentre(base, std::pow(0.96, k)));
        closest = std::min(closest, closestPair(f));
        dropped += tracker.lastStats().lostCrowded;
        if (last) *last = f;
    }
    return std::make_pair(closest, dropped);
}

TEST(Omnivio_FeatureTracker, converging_tracks_are_thinned_to_the_crowd_distance) {
    const FeatureTrackerOptions defaults;
    ASSERT_GT(defaults.crowdDistance, 0);
    // Without the check the zoom brings tracks closer than crowdDistance (so the check below can fail).
    EXPECT_LT(convergeTracks(0).first, defaults.crowdDistance);
    EXPECT_EQ(0, convergeTracks(0).second);
    std::vector<TrackedFeature> last;
    const std::pair<double, int> thinned = convergeTracks(defaults.crowdDistance, &last);
    EXPECT_GE(thinned.first, defaults.crowdDistance);
    EXPECT_GT(thinned.second, 0);
    // The freed budget is spent on new corners: the tracker stays near its target.
    EXPECT_GE(double(last.size()), defaults.replenishRatio * defaults.maxFeatures);
    for (size_t i = 1; i < last.size(); ++i) EXPECT_LT(last[i - 1].id, last[i].id);
}

TEST(Omnivio_FeatureTracker, unrelated_frame_or_fast_flip_loses_the_tracks) {
    const Size size(320, 320);
    const Mat a = makeTexture(size, 6);
    Mat flipped;
    flip(a, flipped, -1);  // 180 degree turn of the view
    const Mat jumps[] = {makeTexture(size, 7), flipped};
    for (const Mat& jump : jumps) {
        const char* what = &jump == &jumps[0] ? "unrelated texture" : "flip";
        // The full forward-backward check alone (patch check off) drops most tracks ...
        FeatureTrackerOptions fbOnly;
        fbOnly.maxPatchError = 256;
        fbOnly.predictionLevels = fbOnly.backwardLevels = -1;
        FeatureTracker tracker(fbOnly);
        const int n = int(tracker.track(a).size());
        ASSERT_GT(n, 100);
        tracker.track(jump);
        const TrackerFrameStats& s = tracker.lastStats();
        EXPECT_LE(s.tracked, n * 15 / 100) << what;
        EXPECT_GE(s.lostForwardBackward, n / 2) << what;
        EXPECT_EQ(n, s.tracked + s.lostFlow + s.lostForwardBackward + s.lostPatchError + s.lostMask);
        EXPECT_GT(s.detected, 0);  // replenished on the new view
        // ... and with the default patch check (nearly) none survive.
        FeatureTrackerOptions fullOptions;
        fullOptions.predictionLevels = fullOptions.backwardLevels = -1;
        FeatureTracker full(fullOptions);
        full.track(a);
        full.track(jump);
        EXPECT_LE(full.lastStats().tracked, n / 20) << what;
        // The cheap modes (the defaults: prediction, backward flow from the origin) with the patch check still
        // lose (nearly) all.
        FeatureTracker fast;
        fast.track(a);
        fast.track(jump);
        EXPECT_LE(fast.lastStats().tracked, n / 20) << what;
    }
}

TEST(Omnivio_FeatureTracker, blank_frames_lose_everything_and_tracking_recovers) {
    const Size size(240, 240);
    const Mat textured = makeTexture(size, 8);
    const Mat blanks[] = {Mat(size, CV_8U, Scalar(0)), Mat(size, CV_8U, Scalar(128))};
    for (const Mat& blank : blanks) {
        FeatureTracker tracker;
        EXPECT_TRUE(tracker.track(blank).empty());  // blank first frame: nothing to detect
        EXPECT_EQ(0, tracker.lastStats().detected);
        const std::vector<TrackedFeature> before = tracker.track(textured);
        const int n = int(before.size());
        ASSERT_GT(n, 100);
        EXPECT_TRUE(tracker.track(blank).empty());
        const TrackerFrameStats& s = tracker.lastStats();
        EXPECT_EQ(0, s.tracked);
        EXPECT_EQ(0, s.detected);
        EXPECT_EQ(n, s.lostFlow + s.lostForwardBackward + s.lostPatchError + s.lostMask);
        const std::vector<TrackedFeature>& again = tracker.track(textured);
        EXPECT_EQ(n, int(again.size()));
        for (const TrackedFeature& f : again) {
            EXPECT_EQ(1, f.age);
            EXPECT_GT(f.id, maxId(before));
        }
    }
}

TEST(Omnivio_FeatureTracker, reset_keeps_ids_increasing) {
    const Mat base = makeTexture(Size(240, 240), 9);
    FeatureTracker tracker;
    const std::vector<TrackedFeature> first = tracker.track(base);
    tracker.reset();
    EXPECT_TRUE(tracker.features().empty());
    const std::vector<TrackedFeature>& second = tracker.track(base);
    ASSERT_EQ(first.size(), second.size());  // same image, same corners
    for (size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].pixel, second[i].pixel);
        EXPECT_GT(second[i].id, maxId(first));
        EXPECT_EQ(1, second[i].age);
    }
}

TEST(Omnivio_FeatureTracker, colour_input_tracks_like_grey) {
    const Mat grey = makeTexture(Size(240, 240), 10);
    Mat colour;
    cvtColor(grey, colour, COLOR_GRAY2BGR);
    FeatureTracker a, b;
    const std::vector<TrackedFeature>& fa = a.track(grey);
    const std::vector<TrackedFeature>& fb = b.track(colour);
    ASSERT_EQ(fa.size(), fb.size());
    for (size_t i = 0; i < fa.size(); ++i) EXPECT_EQ(fa[i].pixel, fb[i].pixel);
}

TEST(Omnivio_FeatureTracker, tracks_follow_the_rendered_indoor_flight) {
    // Ground truth from the renderer: a track's ray distance in frame k gives its 3-D point, which the exact
    // mirror model projects into frame k + 1 (30 Hz). Corners often sit on depth edges, where the depth of
    // the rounded pixel belongs to the wrong surface, so the check is on the bulk of the tracks (85 % pass when
    // written). The tracks move 1.7 px per frame on average, so a tracker that stands still fails.
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(240));
    const OmniRenderer renderer(camera);
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
    const Flight flight(SceneType::INDOOR);
    FeatureTrackerOptions o;
    o.maxFeatures = 80;
    FeatureTracker tracker(o, renderer.mask());
    std::map<int64, Vec3d> world;  // 3-D points of the previous frame's tracks
    int checked = 0, close = 0;
    for (int k = 0; k < 5; ++k) {
        const double t = 8.0 + k / 30.0;
        const FlightState st = flight.state(t);
        Mat image, depth;
        renderer.render(scene, StampedPose::fromRotation(t, st.position, st.R), image, &depth, uint64(k));
        const std::vector<TrackedFeature>& f = tracker.track(image);
        EXPECT_GE(double(f.size()), o.replenishRatio * o.maxFeatures) << "frame " << k;
        for (const TrackedFeature& tf : f) {
            EXPECT_NE(0, tracker.erodedMask().at<uchar>(cvRound(tf.pixel.y), cvRound(tf.pixel.x))) << tf.pixel;
            const auto it = world.find(tf.id);
            if (it == world.end()) continue;
            Point2d expected;
            if (!camera.project(st.R.t() * (it->second - st.position), expected)) continue;
            ++checked;
            close += cv::norm(Point2d(tf.pixel) - expected) < 0.5;
        }
        world.clear();
        for (const TrackedFeature& tf : f) {
            Vec3d ray;
            const float d = depth.at<float>(cvRound(tf.pixel.y), cvRound(tf.pixel.x));
            if (d > 0 && camera.unproject(Point2d(tf.pixel), ray))
                world[tf.id] = st.position + st.R * (ray * double(d));
        }
    }
    EXPECT_GT(checked, 4 * 40);
    EXPECT_GE(close, int(0.7 * checked)) << close << " of " << checked << " within 0.5 px of the projection";
}

TEST(Omnivio_FeatureTracker, affine_refinement_follows_a_rotated_texture) {
    // Analytic case: a 3 degree rotation of a band-limited texture. The translation-only flow is biased by the
    // rotation inside its window; the affine refinement against the first frame's template is not.
    const Mat base = makeTexture(Size(320, 320), 21);
    const Point2d centre(159.5, 159.5);
    const double theta = 3 * CV_PI / 180;
    FeatureTrackerOptions refined, plain;
    refined.maxFeatures = plain.maxFeatures = 100;
    plain.refineHalfWindow = 0;
    double errRefined = 0, biasRefined = 0, errPlain = 0, biasPlain = 0;
    trackRotation(refined, annulusMask(base.size(), 30, 150), base, theta, centre, errRefined, biasRefined);
    trackRotation(plain, annulusMask(base.size(), 30, 150), base, theta, centre, errPlain, biasPlain);
    EXPECT_LT(errRefined, 0.02) << "translation-only flow: " << errPlain;
    EXPECT_LT(std::fabs(biasRefined), 0.002) << "translation-only flow: " << biasPlain;
    EXPECT_GT(errPlain, 2 * errRefined);  // the case is hard enough for the plain flow to show its bias
}

TEST(Omnivio_FeatureTracker, affine_refinement_removes_the_rotation_bias_on_the_omni_image) {
    // A rendered indoor frame (480 px, exact mirror), slightly blurred so that it is close to band-limited, rotated
    // by 1.2 degrees about the image centre with Fourier shears: the tracks' azimuth change must be 1.2 degrees.
    // When written: plain flow -0.83 %, refined -0.05 % (median position errors 0.073 / 0.028 px).
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(480));
    const OmniRenderer renderer(camera);
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
    const FlightState st = Flight(SceneType::INDOOR).state(10.0);
    Mat frame;
    renderer.render(scene, StampedPose::fromRotation(10.0, st.position, st.R), frame, nullptr, 1);
    GaussianBlur(frame, frame, Size(), 0.7);
    const double theta = 1.2 * CV_PI / 180;
    FeatureTrackerOptions refined, plain;
    plain.refineHalfWindow = 0;
    double errRefined = 0, biasRefined = 0, errPlain = 0, biasPlain = 0;
    trackRotation(refined, renderer.mask(), frame, theta, camera.params().center, errRefined, biasRefined);
    trackRotation(plain, renderer.mask(), frame, theta, camera.params().center, errPlain, biasPlain);
    EXPECT_LT(std::fabs(biasRefined), 0.003) << "plain flow: " << biasPlain;
    EXPECT_LT(errRefined, 0.045) << "plain flow: " << errPlain;
    EXPECT_GT(std::fabs(biasPlain), 0.004);  // the bias the refinement is there for
}

TEST(Omnivio_FeatureTracker, refined_tracks_do_not_drift_on_the_rendered_flight) {
    // Ground truth: the first frame's corners back-projected with the rendered depth (corners whose 2x2 depth
    // neighbourhood varies by > 1 % sit on a depth edge and are skipped), projected with the true pose of frame
    // 10 (30 Hz) through the exact mirror. Chained flow accumulates its per-frame error; the refinement against
    // the template does not. When written (median after 10 frames): plain 1.10 px, refined 0.20 px.
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(480));
    const OmniRenderer renderer(camera);
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
    const Flight flight(SceneType::INDOOR);
    const int steps = 10;
    std::vector<Mat> frames(steps + 1);
    std::vector<StampedPose> poses(steps + 1);
    Mat depth;
    for (int k = 0; k <= steps; ++k) {
        const double t = 10.0 + k / 30.0;
        const FlightState st = flight.state(t);
        poses[k] = StampedPose::fromRotation(t, st.position, st.R);
        renderer.render(scene, poses[k], frames[k], k == 0 ? &depth : nullptr, uint64(k + 1));
    }
    auto medianDrift = [&](const FeatureTrackerOptions& o) {
        FeatureTracker tracker(o, renderer.mask());
        std::map<int64, Vec3d> world;
        for (const TrackedFeature& f : tracker.track(frames[0])) {
            const int x = int(f.pixel.x), y = int(f.pixel.y);
            double lo = 1e30, hi = 0;
            for (int dy = 0; dy <= 1; ++dy)
                for (int dx = 0; dx <= 1; ++dx) {
                    lo = std::min(lo, double(depth.at<float>(y + dy, x + dx)));
                    hi = std::max(hi, double(depth.at<float>(y + dy, x + dx)));
                }
            Vec3d ray;
            if (lo > 0 && hi - lo <= 0.01 * lo && camera.unproject(Point2d(f.pixel), ray))
                world[f.id] =
                    poses[0].position +
                    poses[0].rotation() * (ray * double(depth.at<float>(cvRound(f.pixel.y), cvRound(f.pixel.x))));
        }
        for (int k = 1; k < steps; ++k) tracker.track(frames[k]);
        std::vector<double> errors;
        for (const TrackedFeature& f : tracker.track(frames[steps])) {
            const auto it = world.find(f.id);
            Point2d expected;
            if (it == world.end() ||
                !camera.project(poses[steps].rotation().t() * (it->second - poses[steps].position), expected))
                continue;
            errors.push_back(cv::norm(Point2d(f.pixel) - expected));
        }
        EXPECT_GE(errors.size(), size_t(40));
        return errors.empty() ? 1e9 : median(errors);
    };
    FeatureTrackerOptions plain;
    plain.refineHalfWindow = 0;
    const double refined = medianDrift(FeatureTrackerOptions()), chained = medianDrift(plain);
    EXPECT_LT(refined, 0.3) << "chained flow: " << chained;
    EXPECT_GT(chained, 2 * refined);
}

TEST(Omnivio_FeatureTracker, rejects_bad_images) {
    const Mat good = makeTexture(Size(120, 120), 11);
    FeatureTracker tracker;
    EXPECT_TRUE(throwsCvErrorNaming([&] { tracker.track(Mat()); }, "image is empty", Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { tracker.track(Mat(120, 120, CV_32FC1, Scalar(0.5))); }, "CV_32FC1",
                                    Error::StsUnsupportedFormat));
    EXPECT_TRUE(throwsCvErrorNaming([&] { tracker.track(Mat(120, 120, CV_16UC1, Scalar(5))); }, "CV_16UC1",
                                    Error::StsUnsupportedFormat));
    EXPECT_TRUE(throwsCvErrorNaming([&] { tracker.track(Mat(120, 120, CV_8UC4, Scalar(5))); }, "CV_8UC4",
                                    Error::StsUnsupportedFormat));
    tracker.track(good);
    EXPECT_TRUE(throwsCvErrorNaming([&] { tracker.track(Mat(121, 120, CV_8UC1, Scalar(5))); },
                                    "image is 120x121, expected 120x120", Error::StsBadSize));
    FeatureTracker masked(FeatureTrackerOptions(), annulusMask(Size(100, 100), 10, 45));
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { masked.track(good); }, "image is 120x120, expected 100x100", Error::StsBadSize));
}

TEST(Omnivio_FeatureTracker, rejects_bad_masks) {
    const FeatureTrackerOptions o;
    EXPECT_TRUE(throwsCvErrorNaming([&] { FeatureTracker t(o, Mat(100, 100, CV_32FC1, Scalar(1))); },
                                    "mask must be CV_8UC1, got CV_32FC1", Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { FeatureTracker t(o, Mat(100, 100, CV_8UC3, Scalar::all(255))); },
                                    "mask must be CV_8UC1, got CV_8UC3", Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { FeatureTracker t(o, Mat(100, 100, CV_8UC1, Scalar(0))); },
                                    "no valid mask pixel is left after eroding the 100x100 mask", Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { FeatureTracker t(o, Mat(15, 15, CV_8UC1, Scalar(255))); },
                                    "eroding the 15x15 mask by borderMargin = 8 px", Error::StsBadArg));
    FeatureTracker small;
    EXPECT_TRUE(throwsCvErrorNaming([&] { small.track(Mat(15, 15, CV_8UC1, Scalar(9))); },
                                    "eroding the 15x15 mask by borderMargin = 8 px", Error::StsBadArg));
    EXPECT_FALSE(small.track(makeTexture(Size(100, 100), 13)).empty());  // the rejected frame fixed no size
}

TEST(Omnivio_FeatureTracker, rejects_bad_options) {
    typedef void (*Spoil)(FeatureTrackerOptions&);
    const std::pair<const char*, Spoil> cases[] = {
        {"maxFeatures", [](FeatureTrackerOptions& o) { o.maxFeatures = 0; }},
        {"gridCols", [](FeatureTrackerOptions& o) { o.gridCols = 0; }},
        {"gridRows", [](FeatureTrackerOptions& o) { o.gridRows = -1; }},
        {"fastThreshold", [](FeatureTrackerOptions& o) { o.fastThreshold = 0; }},
        {"fastThreshold", [](FeatureTrackerOptions& o) { o.fastThreshold = 256; }},
        {"minDistance", [](FeatureTrackerOptions& o) { o.minDistance = -1; }},
        {"replenishRatio", [](FeatureTrackerOptions& o) { o.replenishRatio = 0; }},
        {"replenishRatio", [](FeatureTrackerOptions& o) { o.replenishRatio = 1.5; }},
        {"replenishRatio", [](FeatureTrackerOptions& o) { o.replenishRatio = std::nan(""); }},
        {"crowdDistance", [](FeatureTrackerOptions& o) { o.crowdDistance = -1; }},
        {"crowdDistance", [](FeatureTrackerOptions& o) { o.crowdDistance = o.minDistance + 1; }},
        {"lkWindow.width", [](FeatureTrackerOptions& o) { o.lkWindow = Size(2, 21); }},
        {"lkWindow.height", [](FeatureTrackerOptions& o) { o.lkWindow = Size(21, 0); }},
        {"pyramidLevels", [](FeatureTrackerOptions& o) { o.pyramidLevels = -1; }},
        {"pyramidLevels", [](FeatureTrackerOptions& o) { o.pyramidLevels = 9; }},
        {"backwardLevels", [](FeatureTrackerOptions& o) { o.backwardLevels = -2; }},
        {"backwardLevels", [](FeatureTrackerOptions& o) { o.backwardLevels = 9; }},
        {"predictionLevels", [](FeatureTrackerOptions& o) { o.predictionLevels = -3; }},
        {"predictionLevels", [](FeatureTrackerOptions& o) { o.predictionLevels = 9; }},
        {"lkMaxIterations", [](FeatureTrackerOptions& o) { o.lkMaxIterations = 0; }},
        {"lkEpsilon", [](FeatureTrackerOptions& o) { o.lkEpsilon = 0; }},
        {"lkEpsilon", [](FeatureTrackerOptions& o) { o.lkEpsilon = std::numeric_limits<double>::infinity(); }},
        {"maxForwardBackwardError", [](FeatureTrackerOptions& o) { o.maxForwardBackwardError = -0.5; }},
        {"maxForwardBackwardError", [](FeatureTrackerOptions& o) { o.maxForwardBackwardError = std::nan(""); }},
        {"maxPatchError", [](FeatureTrackerOptions& o) { o.maxPatchError = 0; }},
        {"maxPatchError", [](FeatureTrackerOptions& o) { o.maxPatchError = std::nan(""); }},
        {"borderMargin", [](FeatureTrackerOptions& o) { o.borderMargin = -2; }},
        {"refineHalfWindow", [](FeatureTrackerOptions& o) { o.refineHalfWindow = 1; }},
        {"refineHalfWindow", [](FeatureTrackerOptions& o) { o.refineHalfWindow = 21; }},
        {"refineHalfWindow", [](FeatureTrackerOptions& o) { o.refineHalfWindow = -1; }},
        {"refineMaxIterations", [](FeatureTrackerOptions& o) { o.refineMaxIterations = 0; }},
        {"refineMaxDeformation", [](FeatureTrackerOptions& o) { o.refineMaxDeformation = 0; }},
        {"refineMaxDeformation", [](FeatureTrackerOptions& o) { o.refineMaxDeformation = std::nan(""); }},
        {"refineDeformationPrior", [](FeatureTrackerOptions& o) { o.refineDeformationPrior = -0.1; }},
        {"refineDeformationPrior",
         [](FeatureTrackerOptions& o) { o.refineDeformationPrior = std::numeric_limits<double>::infinity(); }},
        {"refineMaxError", [](FeatureTrackerOptions& o) { o.refineMaxError = 0; }},
        {"refineMaxError", [](FeatureTrackerOptions& o) { o.refineMaxError = std::nan(""); }},
        {"refineMaxShift", [](FeatureTrackerOptions& o) { o.refineMaxShift = -1; }},
        {"refineMaxShift",
         [](FeatureTrackerOptions& o) { o.refineMaxShift = std::numeric_limits<double>::infinity(); }},
    };
    EXPECT_NO_THROW(FeatureTrackerOptions().validate());
    for (const auto& c : cases) {
        FeatureTrackerOptions o;
        c.second(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { FeatureTracker t(o); }, c.first, Error::StsBadArg));
    }
}

}  // namespace
}  // namespace opencv_test
