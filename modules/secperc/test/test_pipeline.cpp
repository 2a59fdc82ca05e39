// The whole pipeline on a rendered push and a rendered pick-and-place, and its bad inputs.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

/** Runs SecPerception over a rendered sequence (noise seed @p noiseSeed + frame); returns the chain's short form
    with the true names. */
std::vector<std::string> perceive(const ActionSequence& seq, SecPerception& perception, ObjectMatcher& matcher,
                                  uint64 noiseSeed = 11) {
    RenderView view = RenderView::lookAt(cv::Vec3d(0.05, -0.85, 0.75), cv::Vec3d(0, 0.02, 0.05));
    for (size_t f = 0; f < seq.frames.size(); ++f) {
        RenderedFrame r = renderFrame(seq.frames[f].primitives(), view, DepthNoise(), noiseSeed + f);
        RgbdFrame frame;
        frame.points = depthToPoints(r.depth, view.camera);
        frame.colour = r.colour;
        FrameResult res = perception.process(frame);
        matcher.add(res.objects, r.labels);
    }
    return perception.chain().shortForm();
}

TEST(Secperc_Pipeline, rendered_actions_give_the_true_sec) {
    for (int action : {0, 1}) {  // push, pick_and_place
        ActionSequence seq = randomActionSequence(21, action, 3);
        SCOPED_TRACE(seq.action);
        SecPerception perception;
        ObjectMatcher matcher;
        perceive(seq, perception, matcher);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        std::vector<cv::sec::SemanticEventMatrix> none(seq.frames.size(),
                                                       cv::sec::SemanticEventMatrix(seq.relations[0].size()));
        ChainScore s = compareChains(seq.chain(), seq.keyframes(), seq.relations, perception.chain(),
                                     perception.keyframes(), none, trueIdOf);
        EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        EXPECT_LE(s.meanKeyframeOffset, 1.0);
        ASSERT_GE(perception.hand(), 0);
        EXPECT_EQ(trueIdOf[perception.hand()], seq.frames[0].hand());
    }
}

/** True if some keyframe of @p perception's chain has the hand touching an object matched to @p trueId. */
bool handTouches(const SecPerception& perception, const std::vector<int>& trueIdOf, int trueId) {
    cv::sec::SemanticEventChain c = perception.chain();
    for (int k = 0; k < c.length(); ++k)
        for (int e = 0; e < c.sem(k).size(); ++e)
            if (e != perception.hand() && trueIdOf[e] == trueId &&
                c.sem(k).at(perception.hand(), e) == cv::sec::REL_TOUCHING)
                return true;
    return false;
}

TEST(Secperc_Pipeline, hand_pushing_away_from_the_camera_touches_main) {
    // push_apart: the gripper pushes main away from the camera, so its contact side is hidden and the seen
    // surfaces are up to a gripper radius (2 cm) apart; the fitted capsule holds the hidden side
    for (uint64 seed : {1, 2, 3}) {
        ActionSequence seq = randomActionSequence(seed, 4, 3);
        ASSERT_EQ(seq.action, "push_apart");
        SCOPED_TRACE(seed);
        SecPerception perception;
        ObjectMatcher matcher;
        perceive(seq, perception, matcher);
        ASSERT_GE(perception.hand(), 0);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        EXPECT_TRUE(handTouches(perception, trueIdOf, seq.roles.main));
    }
}

/** Relation of the perceived objects matched to true objects @p a and @p b in the first keyframe (the first
    perceived object of each, as compareChains maps them); A if one has no perceived object. */
cv::sec::Relation firstRelation(const SecPerception& perception, const std::vector<int>& trueIdOf, int a, int b) {
    auto perceived = [&](int t) { return int(std::find(trueIdOf.begin(), trueIdOf.end(), t) - trueIdOf.begin()); };
    const int pa = perceived(a), pb = perceived(b);
    if (pa >= (int)trueIdOf.size() || pb >= (int)trueIdOf.size()) return cv::sec::REL_ABSENT;
    return perception.chain().sem(0).at(pa, pb);
}

TEST(Secperc_Pipeline, part_separating_from_a_seen_object_inherits_its_relations) {
    // push_apart seed 1 (a tuning seed): main and primary (purple and magenta: one chromaticity) are one
    // segment until the gripper moves main; then main separates from it, cut in two by the gripper in front
    ActionSequence seq = randomActionSequence(1, 4, 3);
    ASSERT_EQ(seq.action, "push_apart");
    for (bool inherit : {false, true}) {
        SCOPED_TRACE(inherit);
        PerceptionParams params;
        if (!inherit) params.splitShare = 2;  // never: main is a new object, absent before it separates
        SecPerception perception(params);
        ObjectMatcher matcher;
        perceive(seq, perception, matcher);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        const cv::sec::Relation mainTable = firstRelation(perception, trueIdOf, seq.roles.main, 0);
        const cv::sec::Relation mainPrimary = firstRelation(perception, trueIdOf, seq.roles.main, seq.roles.primary);
        std::vector<cv::sec::SemanticEventMatrix> none(seq.frames.size(),
                                                       cv::sec::SemanticEventMatrix(seq.relations[0].size()));
        ChainScore s = compareChains(seq.chain(), seq.keyframes(), seq.relations, perception.chain(),
                                     perception.keyframes(), none, trueIdOf);
        if (inherit) {
            EXPECT_EQ(mainTable, cv::sec::REL_TOUCHING);
            EXPECT_EQ(mainPrimary, cv::sec::REL_TOUCHING);
            // not asserted: SEC equality (the hand touched the joined segment, so the perceived hand - primary
            // touches while main and primary were one segment: one extra keyframe here)
            EXPECT_TRUE(handTouches(perception, trueIdOf, seq.roles.main));
        } else {
            EXPECT_EQ(mainTable, cv::sec::REL_ABSENT);  // the cause this test guards against
        }
    }
}

TEST(Secperc_Pipeline, after_a_separation_the_hand_touches_only_the_part_it_pushes) {
    // push_apart seed 3 (a tuning seed, the noise of secperc_bench_actions --seed 3): main and primary are one
    // segment when the gripper reaches main; main's slivers beside the gripper are under the minimum size, so
    // the sliver that separates at frame 10 was no object the frame before; the gripper passes 1.1 cm from
    // primary, inside the release threshold, so the joined segment's contact would stay with primary
    ActionSequence seq = randomActionSequence(3, 4, 4);
    ASSERT_EQ(seq.action, "push_apart");
    struct Case {
        bool parentAtHand, rejudge;
    };
    for (Case c : {Case{true, true}, Case{false, true}, Case{true, false}}) {
        SCOPED_TRACE(cv::format("parentAtHand %d rejudgeSeparated %d", c.parentAtHand, c.rejudge));
        PerceptionParams params;
        params.parentAtHand = c.parentAtHand;
        params.rejudgeSeparated = c.rejudge;
        SecPerception perception(params);
        ObjectMatcher matcher;
        perceive(seq, perception, matcher, 3000);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        const cv::sec::Relation mainTable = firstRelation(perception, trueIdOf, seq.roles.main, 0);
        std::vector<cv::sec::SemanticEventMatrix> none(seq.frames.size(),
                                                       cv::sec::SemanticEventMatrix(seq.relations[0].size()));
        ChainScore s = compareChains(seq.chain(), seq.keyframes(), seq.relations, perception.chain(),
                                     perception.keyframes(), none, trueIdOf);
        if (!c.parentAtHand) {
            EXPECT_EQ(mainTable, cv::sec::REL_ABSENT);  // the cause: main a new object, absent before
            continue;
        }
        EXPECT_EQ(mainTable, cv::sec::REL_TOUCHING);
        EXPECT_TRUE(handTouches(perception, trueIdOf, seq.roles.main));
        if (c.rejudge) {
            EXPECT_FALSE(handTouches(perception, trueIdOf, seq.roles.primary));
            EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        } else {
            EXPECT_TRUE(handTouches(perception, trueIdOf, seq.roles.primary));  // the cause
            EXPECT_FALSE(s.equal);
        }
    }
}

/** Score of @p perception's chain of @p seq against the truth (objects matched by @p matcher). */
ChainScore chainScore(const ActionSequence& seq, const SecPerception& perception, const ObjectMatcher& matcher) {
    std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
    std::vector<cv::sec::SemanticEventMatrix> none(seq.frames.size(),
                                                   cv::sec::SemanticEventMatrix(seq.relations[0].size()));
    return compareChains(seq.chain(), seq.keyframes(), seq.relations, perception.chain(), perception.keyframes(), none,
                         trueIdOf);
}

TEST(Secperc_Pipeline, pieces_of_main_on_both_sides_of_the_gripper_are_one_object) {
    // push_apart seed 6 (a tuning seed, the noise of secperc_bench_actions --seed 6): the gripper in front of main
    // cuts it in two; the far piece lies 1 cm from the capsule, outside joinBorder, so only the occlusion (the
    // gripper's pixels in front of both) joins it; apart, the evaluation reads main from the piece next to primary
    ActionSequence seq = randomActionSequence(6, 4, 4);
    ASSERT_EQ(seq.action, "push_apart");
    for (bool occluded : {false, true}) {
        SCOPED_TRACE(occluded);
        PerceptionParams params;
        params.joinOccluded = occluded;
        SecPerception perception(params);
        ObjectMatcher matcher;
        perceive(seq, perception, matcher, 6000);
        ChainScore s = chainScore(seq, perception, matcher);
        EXPECT_EQ(s.equal, occluded) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
    }
}

TEST(Secperc_Pipeline, a_new_track_may_separate_from_an_object_until_it_is_confirmed) {
    // push_apart seed 4 (a tuning seed, noise --seed 4): main's sliver beside the gripper is a new segment in
    // frame 8 with no parent (it was under the minimum size before, and the hand touches nothing yet); in frame 9
    // main's far piece, until then one segment with primary, is joined to it across the gripper
    ActionSequence seq = randomActionSequence(4, 4, 4);
    ASSERT_EQ(seq.action, "push_apart");
    for (bool untilConfirmed : {false, true}) {
        SCOPED_TRACE(untilConfirmed);
        PerceptionParams params;
        params.ownerUntilConfirmed = untilConfirmed;
        SecPerception perception(params);
        ObjectMatcher matcher;
        perceive(seq, perception, matcher, 4000);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        const cv::sec::Relation mainPrimary = firstRelation(perception, trueIdOf, seq.roles.main, seq.roles.primary);
        ChainScore s = chainScore(seq, perception, matcher);
        if (untilConfirmed) {
            EXPECT_EQ(mainPrimary, cv::sec::REL_TOUCHING);
            EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        } else {
            EXPECT_EQ(mainPrimary, cv::sec::REL_ABSENT);  // the cause: main a new object, absent before frame 8
        }
    }
}

TEST(Secperc_Pipeline, a_sliver_of_the_object_below_does_not_make_main_touch_the_table) {
    // put_on_top seed 3 (a tuning seed, noise --seed 3): main (light green) placed flush on the secondary (olive)
    // is one LCCP segment with it; the split gives main a strip of the secondary's side down to the table
    ActionSequence seq = randomActionSequence(3, 2, 4);
    ASSERT_EQ(seq.action, "put_on_top");
    for (int points : {1, 10}) {
        SCOPED_TRACE(points);
        PerceptionParams params;
        params.supportContactPoints = points;
        SecPerception perception(params);
        ObjectMatcher matcher;
        perceive(seq, perception, matcher, 3000);
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        const int main = int(std::find(trueIdOf.begin(), trueIdOf.end(), seq.roles.main) - trueIdOf.begin());
        ASSERT_LT(main, (int)trueIdOf.size());
        const cv::sec::SemanticEventChain chain = perception.chain();
        const cv::sec::Relation lastMainTable = chain.sem(chain.length() - 1).at(main, 0);
        ChainScore s = chainScore(seq, perception, matcher);
        if (points == 1) {
            EXPECT_EQ(lastMainTable, cv::sec::REL_TOUCHING);  // the cause: main on the secondary touches the table
        } else {
            EXPECT_EQ(lastMainTable, cv::sec::REL_NOT_TOUCHING);
            EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        }
    }
}

/** Perceives @p seq with params.settleFrames = @p settle (render noise seed @p noiseSeed + frame); returns the
    chain's score against the truth and, in @p first, the first keyframe's relation of true objects @p a, @p b. */
ChainScore perceiveSettling(const ActionSequence& seq, int settle, uint64 noiseSeed, int a, int b,
                            cv::sec::Relation& first) {
    PerceptionParams params;
    params.settleFrames = settle;
    SecPerception perception(params);
    ObjectMatcher matcher;
    perceive(seq, perception, matcher, noiseSeed);
    std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
    first = firstRelation(perception, trueIdOf, a, b);
    std::vector<cv::sec::SemanticEventMatrix> none(seq.frames.size(),
                                                   cv::sec::SemanticEventMatrix(seq.relations[0].size()));
    return compareChains(seq.chain(), seq.keyframes(), seq.relations, perception.chain(), perception.keyframes(), none,
                         trueIdOf);
}

TEST(Secperc_Pipeline, a_change_right_after_objects_appear_corrects_their_first_relations) {
    // take_down seed 1 (a tuning seed, the noise of secperc_bench_actions --seed 1): main and its base are one
    // segment touching the table in the first two frames, then the base splits off; main - table N from then
    // on is its true relation since frame 0
    ActionSequence seq = randomActionSequence(1, 3, 4);
    ASSERT_EQ(seq.action, "take_down");
    for (int settle : {0, 2}) {
        SCOPED_TRACE(settle);
        cv::sec::Relation mainTable;
        ChainScore s = perceiveSettling(seq, settle, 1000, seq.roles.main, 0, mainTable);
        if (settle) {
            EXPECT_EQ(mainTable, cv::sec::REL_NOT_TOUCHING);
            EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        } else {
            // the cause this test guards against: main touching the table for the first two frames
            EXPECT_EQ(mainTable, cv::sec::REL_TOUCHING);
            EXPECT_GT(s.estimatedKeyframes, s.trueKeyframes);
        }
    }
}

TEST(Secperc_Pipeline, an_object_first_seen_in_the_first_frames_was_there_from_the_start) {
    // take_down seed 12 (a tuning seed, the noise of secperc_bench_actions --seed 12): the base is first seen in
    // frame 1, so it was absent in frame 0 (one extra keyframe) before the sequence's first frames settled
    ActionSequence seq = randomActionSequence(12, 3, 4);
    ASSERT_EQ(seq.action, "take_down");
    const int base = seq.roles.main + 1;  // randomSequenceOf adds the base right after main
    ASSERT_EQ(seq.frames[0].objects[base].name, "base");
    for (int settle : {0, 2}) {
        SCOPED_TRACE(settle);
        cv::sec::Relation baseTable;
        ChainScore s = perceiveSettling(seq, settle, 12000, base, 0, baseTable);
        if (settle) {
            EXPECT_EQ(baseTable, cv::sec::REL_TOUCHING);
            EXPECT_TRUE(s.equal) << s.estimatedKeyframes << " keyframes perceived, " << s.trueKeyframes << " true";
        } else {
            EXPECT_EQ(baseTable, cv::sec::REL_ABSENT);  // the cause this test guards against
        }
    }
}

TEST(Secperc_Pipeline, rejects_bad_params) {
    PerceptionParams params;
    params.settleFrames = -1;
    EXPECT_NE(cvErrorMessage([&] { SecPerception p(params); }).find("settleFrames"), std::string::npos);
    params = PerceptionParams();
    params.supportContactPoints = 0;
    EXPECT_NE(cvErrorMessage([&] { SecPerception p(params); }).find("supportContactPoints"), std::string::npos);
}

TEST(Secperc_Pipeline, rejects_bad_frames) {
    SecPerception p;
    RgbdFrame empty;
    EXPECT_NE(cvErrorMessage([&] { p.process(empty); }).find("frame.points is empty"), std::string::npos);
    RgbdFrame line;
    line.points = cv::Mat(1, 50, CV_32FC3, cv::Scalar(0, 0, 1));
    line.colour = cv::Mat(1, 50, CV_8UC3);
    EXPECT_NE(cvErrorMessage([&] { p.process(line); }).find("unorganized"), std::string::npos);
    RgbdFrame nan;
    nan.points = cv::Mat(48, 64, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
    nan.colour = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0));
    EXPECT_NE(cvErrorMessage([&] { p.process(nan); }).find("no valid"), std::string::npos);
    RgbdFrame sizes = nan;
    sizes.colour = cv::Mat(40, 64, CV_8UC3);
    EXPECT_NE(cvErrorMessage([&] { p.process(sizes); }).find("frame.colour"), std::string::npos);
}

}  // namespace
}  // namespace opencv_test
