// Touching relations on constructed distances, the SEC builder, the tracker and recognition.
#include "test_precomp.hpp"
#include <opencv2/sec/ontology.hpp>
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;
using cv::sec::REL_ABSENT;
using cv::sec::REL_NOT_TOUCHING;
using cv::sec::REL_TOUCHING;

TEST(Secperc_Relations, threshold_grows_with_depth) {
    TouchingParams p;
    EXPECT_DOUBLE_EQ(touchingThreshold(0.5, p), p.minGap);
    EXPECT_GT(touchingThreshold(2.0, p), touchingThreshold(1.0, p));
    // at 2 m: 3 sigma = 3 (1.2 + 1.9 * 2.56) mm = 18.2 mm plus one disparity step 4 / 348 m = 11.5 mm
    EXPECT_NEAR(touchingThreshold(2.0, p), 0.0182 + 0.0115, 0.0005);
}

TEST(Secperc_Relations, filter_ignores_single_frame_noise_and_dates_real_changes) {
    TouchingParams p;
    p.minDuration = 3;
    RelationFilter f(p);
    const double z = 1.0, on = touchingThreshold(z, p);
    EXPECT_EQ(f.observe(0, 0.1, z), REL_NOT_TOUCHING);  // first evidence is taken as it is
    EXPECT_EQ(f.observe(1, 0.0, z), REL_NOT_TOUCHING);  // one touching frame: noise
    EXPECT_EQ(f.observe(2, 0.1, z), REL_NOT_TOUCHING);
    EXPECT_EQ(f.observe(3, 0.5 * on, z), REL_NOT_TOUCHING);
    EXPECT_EQ(f.observe(4, 0.5 * on, z), REL_NOT_TOUCHING);
    EXPECT_EQ(f.observe(5, 0.5 * on, z), REL_TOUCHING);
    EXPECT_TRUE(f.changed());
    EXPECT_EQ(f.changeStart(), 3);  // the keyframe is where the contact began
    // hysteresis: slightly above the threshold stays touching
    for (int k = 6; k < 12; ++k) EXPECT_EQ(f.observe(k, 1.3 * on, z), REL_TOUCHING);
    for (int k = 12; k < 14; ++k) EXPECT_EQ(f.observe(k, 2.0 * on, z), REL_TOUCHING);
    EXPECT_EQ(f.observe(14, 2.0 * on, z), REL_NOT_TOUCHING);
    EXPECT_EQ(f.changeStart(), 12);
    EXPECT_EQ(f.absent(15), REL_ABSENT);
}

TEST(Secperc_Relations, segment_distance_of_two_point_grids) {
    std::vector<cv::Vec3f> a, b;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 30; ++j) {
            a.push_back(cv::Vec3f(0.002f * i, 0.002f * j, 1.0f));
            b.push_back(cv::Vec3f(0.002f * i + 0.1f, 0.002f * j, 1.0f));  // 0.1 - 0.058 = 0.042 apart
        }
    double depth = 0;
    EXPECT_NEAR(segmentDistance(a, b, &depth), 0.042, 1e-6);
    EXPECT_NEAR(depth, 1.0, 1e-6);
    EXPECT_NE(cvErrorMessage([&] { segmentDistance({}, b); }).find("a is empty"), std::string::npos);
}

/** Plain reference: the smallest distance over all point pairs. */
double bruteForceDistance(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b) {
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Vec3f& p : a)
        for (const cv::Vec3f& q : b) best = std::min(best, (double)cv::norm(p - q));
    return best;
}

TEST(Secperc_Relations, segment_distance_equals_the_brute_force_minimum) {
    cv::RNG rng(12);
    for (int trial = 0; trial < 40; ++trial) {
        SCOPED_TRACE(trial);
        // two noisy blobs of random size, from overlapping to 1 m apart, some of them elongated
        std::vector<cv::Vec3f> a, b;
        cv::Vec3f offset = rv::uniformVec(rng, cv::Vec3f(-0.5f, -0.1f, 0.f), cv::Vec3f(0.5f, 0.1f, 0.6f));
        float stretch = trial % 4 == 0 ? 0.4f : 0.03f;
        for (int i = 0; i < rng.uniform(1, 400); ++i)
            a.push_back(rv::uniformVec(rng, cv::Vec3f(-stretch, -0.03f, 0.f), cv::Vec3f(stretch, 0.03f, 0.05f)) +
                        cv::Vec3f(0, 0, 1));
        for (int i = 0; i < rng.uniform(1, 400); ++i)
            b.push_back(offset + rv::uniformVec(rng, cv::Vec3f(-0.03f, -stretch, 1.f), cv::Vec3f(0.03f, stretch, 1.f)));
        double depth = 0;
        EXPECT_NEAR(segmentDistance(a, b, &depth), bruteForceDistance(a, b), 1e-6);
        EXPECT_GE(depth, 1.0 - 1e-6);
        EXPECT_LE(depth, 1.65 + 1e-6);
    }
}

TEST(Secperc_SecBuilder, keyframes_redated_within_the_window) {
    SecBuilder b(3);
    b.addObject("table");
    int box = b.addObject("box");
    for (int f = 0; f < 10; ++f) {
        b.beginFrame(f);
        if (f == 0) b.set(0, box, REL_TOUCHING, 0);
        if (f == 6) b.set(0, box, REL_NOT_TOUCHING, 4);  // accepted at 6, began at 4
    }
    EXPECT_EQ(b.keyframes(), std::vector<int>({0, 4}));
    int hand = b.addObject("hand");  // appears later: absent before
    b.beginFrame(10);
    b.set(box, hand, REL_TOUCHING, 10);
    cv::sec::SemanticEventChain c = b.chain();
    ASSERT_EQ(c.length(), 3);
    EXPECT_EQ(c.sem(0).at(box, hand), REL_ABSENT);
    EXPECT_EQ(c.keyframe(2), 10);
    EXPECT_NE(cvErrorMessage([&] { b.beginFrame(10); }).find("does not follow"), std::string::npos);
}

TEST(Secperc_SecBuilder, rewrite_reaches_finalised_keyframes_and_run_start_spans_them) {
    // the box touches the table from 0; the hand touches it from 3 (a keyframe), which is found wrong at 9,
    // long after the 2-frame window passed it: rewritten from 3, the keyframe at 3 marks no change any more
    SecBuilder b(2);
    b.addObject("table");
    const int box = b.addObject("box"), hand = b.addObject("hand");
    for (int f = 0; f < 10; ++f) {
        b.beginFrame(f);
        if (f == 0) {
            b.set(0, box, REL_TOUCHING, 0);
            b.set(0, hand, REL_NOT_TOUCHING, 0);
            b.set(box, hand, REL_NOT_TOUCHING, 0);
        }
        if (f == 3) b.set(box, hand, REL_TOUCHING, 3);
        if (f == 6) b.set(0, box, REL_NOT_TOUCHING, 6);
    }
    ASSERT_EQ(b.keyframes(), std::vector<int>({0, 3, 6}));
    EXPECT_EQ(b.runStart(box, hand), 3);
    EXPECT_EQ(b.runStart(hand, box), 3);
    EXPECT_EQ(b.runStart(0, box), 6);
    EXPECT_EQ(b.runStart(0, hand), 0);
    b.rewrite(box, hand, REL_NOT_TOUCHING, b.runStart(box, hand));
    EXPECT_EQ(b.keyframes(), std::vector<int>({0, 6}));
    EXPECT_EQ(b.chain().sem(1).at(box, hand), REL_NOT_TOUCHING);
    EXPECT_EQ(b.runStart(box, hand), 0);
    // from a finalised frame that is no keyframe: it becomes one
    b.rewrite(0, hand, REL_TOUCHING, 4);
    EXPECT_EQ(b.keyframes(), std::vector<int>({0, 4, 6}));
    EXPECT_EQ(b.chain().sem(1).at(0, hand), REL_TOUCHING);
    EXPECT_EQ(b.chain().sem(1).at(0, box), REL_TOUCHING);
    EXPECT_EQ(b.runStart(0, hand), 4);
    EXPECT_NE(cvErrorMessage([&] { b.rewrite(box, box, REL_TOUCHING, 0); }).find("i 1 / j 1"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { b.runStart(0, 7); }).find("j 7"), std::string::npos);
    SecBuilder empty;
    empty.addObject("table");
    empty.addObject("box");
    EXPECT_NE(cvErrorMessage([&] { empty.runStart(0, 1); }).find("beginFrame"), std::string::npos);
}

TEST(Secperc_SecBuilder, inherited_object_copies_the_parents_history) {
    // a box appears at frame 2, the hand touches it at 5; at 8 a part of it separates (push_apart): the part
    // had the box's relations all along and touched it from the box's first frame
    SecBuilder b(2);
    b.addObject("table");
    const int hand = b.addObject("hand");
    b.beginFrame(0);
    b.set(0, hand, REL_NOT_TOUCHING, 0);
    b.beginFrame(1);
    const int box = b.addObject("box");
    for (int f = 2; f < 8; ++f) {
        b.beginFrame(f);
        if (f == 2) {
            b.set(0, box, REL_TOUCHING, 2);
            b.set(box, hand, REL_NOT_TOUCHING, 2);
        }
        if (f == 5) b.set(box, hand, REL_TOUCHING, 5);
    }
    const int part = b.addObject("part");
    b.inheritObject(part, box);
    b.beginFrame(8);
    b.set(box, hand, REL_NOT_TOUCHING, 8);  // the hand kept the part, not the rest
    b.set(box, part, REL_NOT_TOUCHING, 8);
    cv::sec::SemanticEventChain c = b.chain();
    ASSERT_EQ(b.keyframes(), std::vector<int>({0, 2, 5, 8}));
    EXPECT_EQ(c.sem(0).at(part, 0), REL_ABSENT);  // before the box existed
    EXPECT_EQ(c.sem(0).at(part, box), REL_ABSENT);
    EXPECT_EQ(c.sem(1).at(part, 0), REL_TOUCHING);
    EXPECT_EQ(c.sem(1).at(part, box), REL_TOUCHING);
    EXPECT_EQ(c.sem(1).at(part, hand), REL_NOT_TOUCHING);
    EXPECT_EQ(c.sem(2).at(part, hand), REL_TOUCHING);
    EXPECT_EQ(c.sem(3).at(part, hand), REL_TOUCHING);
    EXPECT_EQ(c.sem(3).at(part, box), REL_NOT_TOUCHING);
    EXPECT_NE(cvErrorMessage([&] { b.inheritObject(part, 0); }).find("parent 0"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { b.inheritObject(box, box); }).find("child 2 / parent 2"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { b.inheritObject(9, box); }).find("child 9"), std::string::npos);
}

TEST(Secperc_Tracker, track_keys_are_unique_and_kept_before_confirmation) {
    TrackerParams p;
    p.confirmFrames = 3;
    ObjectTracker t(p);
    SegmentObservation a, b;
    a.centroid = cv::Vec3f(0, 0, 1);
    b.centroid = cv::Vec3f(0.3f, 0, 1);
    a.chroma = b.chroma = cv::Vec3f(0.3f, 0.3f, 0.4f);
    EXPECT_EQ(t.update({a, b}), std::vector<int>({-1, -1}));
    const std::vector<int> first = t.lastKeys();
    ASSERT_EQ(first.size(), 2u);
    EXPECT_NE(first[0], first[1]);
    t.update({b, a});  // still unconfirmed: the keys follow the tracks, not the order
    EXPECT_EQ(t.lastKeys(), std::vector<int>({first[1], first[0]}));
    t.update({a});
    EXPECT_EQ(t.lastKeys(), std::vector<int>({first[0]}));
    b.centroid = cv::Vec3f(0.6f, 0, 1);  // b's track was forgotten (unconfirmed, missed): a new key
    t.update({a, b});
    EXPECT_NE(t.lastKeys()[1], first[0]);
    EXPECT_NE(t.lastKeys()[1], first[1]);
}

TEST(Secperc_Tracker, persistent_ids_confirmation_and_absence) {
    TrackerParams p;
    p.confirmFrames = 2;
    p.lostFrames = 2;
    ObjectTracker t(p);
    auto obs = [](float x, float c) {
        SegmentObservation o;
        o.centroid = cv::Vec3f(x, 0, 1);
        o.chroma = cv::Vec3f(c, 0.3f, 0.7f - c);
        o.pixels = 500;
        return o;
    };
    EXPECT_EQ(t.update({obs(0, 0.2f), obs(0.3f, 0.5f)}), std::vector<int>({-1, -1}));
    EXPECT_EQ(t.update({obs(0.31f, 0.5f), obs(0.01f, 0.2f)}), std::vector<int>({0, 1}));  // order swapped
    EXPECT_EQ(t.update({obs(0.02f, 0.2f)}), std::vector<int>({1}));
    EXPECT_TRUE(t.present(0));  // missed once: still present
    t.update({obs(0.03f, 0.2f)});
    t.update({obs(0.04f, 0.2f)});
    EXPECT_FALSE(t.present(0));                                                           // lost for 3 frames: absent
    EXPECT_EQ(t.update({obs(0.32f, 0.5f), obs(0.05f, 0.2f)}), std::vector<int>({0, 1}));  // re-found with its id
    EXPECT_EQ(t.objects(), 2);
}

TEST(Secperc_Recognition, scripted_ground_truth_chains_are_recognised) {
    cv::sec::Ontology ontology = cv::sec::Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
    for (int a = 0; a < (int)scriptedActions().size(); ++a) {
        ActionSequence seq = randomActionSequence(7, a, 2);
        SCOPED_TRACE(seq.action);
        std::vector<std::string> names;
        for (const SceneObject& o : seq.frames[0].objects) names.push_back(o.name);
        std::vector<Recognition> r =
            recogniseAction(seq.chain(), names, {0}, seq.frames[0].hand(), ontology, scriptedActions());
        ASSERT_FALSE(r.empty());
        EXPECT_EQ(r[0].action, seq.action);
        EXPECT_EQ(r[0].roles.main, seq.roles.main);
        EXPECT_DOUBLE_EQ(r[0].similarity, 1.0);
    }
    ActionSequence seq = randomActionSequence(7, 0, 2);
    EXPECT_NE(
        cvErrorMessage([&] { recogniseAction(seq.chain(), {"x"}, {0}, 1, ontology, scriptedActions()); }).find("names"),
        std::string::npos);
}

}  // namespace
}  // namespace opencv_test
