// Scripted actions: ground-truth SECs against the ontology's effects (cv::sec::simulateAction).
#include "test_precomp.hpp"
#include <opencv2/sec/ontology.hpp>
#include <opencv2/sec/simulator.hpp>

namespace opencv_test {
namespace {

using namespace cv::secperc;

/** The scene of a frame without the hand, as cv::sec sees it. */
cv::sec::Scene withoutHand(const TabletopScene& s) { return s.toSecScene(false); }

TEST(Secperc_ActionScript, push_gives_hand_main_N_T_N) {
    TabletopScene s = makeTabletopScene("two_boxes");
    cv::sec::RoleBinding r;
    s.objects.erase(s.objects.begin() + s.find("green_cube"));  // the hand comes down on main's -x side
    r.main = s.find("blue_cube");
    ActionSequence seq = scriptAction(s, "push", r);
    std::vector<std::string> shortForm = seq.chain().shortForm();
    ASSERT_EQ(shortForm.size(), 1u);
    EXPECT_EQ(shortForm[0], "blue_cube - hand: N T N");
}

TEST(Secperc_ActionScript, pick_and_place_lifts_main_off_the_table) {
    TabletopScene s = makeTabletopScene("two_boxes");
    cv::sec::RoleBinding r;
    r.main = s.find("green_cube");
    r.secondary = 0;
    ActionSequence seq = scriptAction(s, "pick_and_place", r, cv::Vec2d(-0.2, -0.1));
    std::vector<std::string> shortForm = seq.chain().shortForm();
    // Fig. 3.6: five keyframes (hand touches, lifts, places, lets go)
    ASSERT_EQ(shortForm.size(), 2u);
    EXPECT_EQ(shortForm[0], "table - green_cube: T T N T T");
    EXPECT_EQ(shortForm[1], "green_cube - hand: N T T T N");
}

TEST(Secperc_ActionScript, every_scripted_action_ends_as_the_ontology_predicts) {
    cv::sec::Ontology ontology = cv::sec::Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
    for (int a = 0; a < (int)scriptedActions().size(); ++a)
        for (uint64 seed = 1; seed <= 3; ++seed) {
            ActionSequence seq = randomActionSequence(seed, a, 3);
            SCOPED_TRACE(seq.action + " seed " + std::to_string(seed));
            cv::sec::Scene first = withoutHand(seq.frames.front()), last = withoutHand(seq.frames.back());
            cv::sec::Scene predicted = cv::sec::simulateAction(first, ontology.get(seq.action), seq.roles);
            EXPECT_EQ(predicted.sem.rows(), last.sem.rows());
            // the hand touches main at some frame and nothing else ever
            int hand = seq.frames.front().hand();
            bool touchedMain = false;
            for (const cv::sec::SemanticEventMatrix& m : seq.relations)
                for (int j = 0; j < m.size(); ++j) {
                    if (j == hand || m.at(hand, j) != cv::sec::REL_TOUCHING) continue;
                    EXPECT_EQ(j, seq.roles.main);
                    touchedMain = true;
                }
            EXPECT_TRUE(touchedMain);
        }
}

// A seed gives the same scene with every compiler (src/random_draws.hpp: the order of a constructor's
// arguments is unspecified, and the clang sanitizer build drew put_on_top's seed 4 as another scene, which
// Secperc_Tools then recognised as pick_and_place). Independent expectations: the generator's first draws
// replayed in the documented order, and main's size as the GCC Release build's secperc_sim wrote it.
TEST(Secperc_ActionScript, random_scene_is_the_same_with_every_compiler) {
    const uint64 seed = 4;
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ULL + 3);
    const double y = rng.uniform(-0.08, 0.05), x = rng.uniform(-0.15, 0.0);     // main's place, y first
    const double h = rng.uniform(0.03, 0.05);                                   // its height
    const double sy = rng.uniform(0.03, 0.045), sx = rng.uniform(0.03, 0.045);  // its footprint, y first
    const ActionSequence a = randomActionSequence(seed, 2, 3);
    ASSERT_EQ(a.action, "put_on_top");
    const Primitive& main = a.frames[0].objects[a.roles.main].solid;
    EXPECT_DOUBLE_EQ(main.centre[0], x);
    EXPECT_DOUBLE_EQ(main.centre[1], y);
    EXPECT_DOUBLE_EQ(main.size[0], sx);
    EXPECT_DOUBLE_EQ(main.size[1], sy);
    EXPECT_DOUBLE_EQ(main.size[2], h);
    EXPECT_NEAR(main.size[0], 3.5032594263752652e-02, 1e-15);
    EXPECT_NEAR(main.size[1], 3.3087399349177912e-02, 1e-15);
    EXPECT_NEAR(main.size[2], 4.4666856711062727e-02, 1e-15);
}

TEST(Secperc_ActionScript, rejects_unknown_actions_and_missing_roles) {
    TabletopScene s = makeTabletopScene("two_boxes");
    cv::sec::RoleBinding r;
    r.main = 1;
    EXPECT_NE(cvErrorMessage([&] { scriptAction(s, "juggle", r); }).find("juggle"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { scriptAction(s, "put_on_top", r); }).find("secondary"), std::string::npos);
    r.main = 0;
    EXPECT_NE(cvErrorMessage([&] { scriptAction(s, "push", r); }).find("support"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { makeTabletopScene("kitchen"); }).find("kitchen"), std::string::npos);
}

TEST(Secperc_Tabletop, absent_objects_survive_the_scene_file) {
    TabletopScene s = makeTabletopScene("stacked");
    s.objects[s.find("box_b")].solid.visible = false;  // not (yet) in the scene
    cv::sec::Scene scene = s.toSecScene();
    EXPECT_TRUE(scene.isAbsent(scene.find("box_b")));
    std::string file = cv::tempfile(".yml");
    cv::sec::writeScene(file, scene);  // the `touching` form cannot hold A: rows are written
    cv::sec::Scene back = cv::sec::readScene(file);
    EXPECT_EQ(back.sem.rows(), scene.sem.rows());
    std::remove(file.c_str());
}

TEST(Secperc_Tabletop, scene_copies_have_the_relations_of_the_sec_files) {
    for (int k = 1; k <= 3; ++k) {
        SCOPED_TRACE(k);
        cv::sec::Scene expected =
            cv::sec::readScene(cvtest::findDataFile("sec/affordance_scene" + std::to_string(k) + ".yml"));
        cv::sec::Scene made = makeTabletopScene("scene" + std::to_string(k)).toSecScene();
        ASSERT_EQ(made.size(), expected.size());
        for (int i = 0; i < expected.size(); ++i)
            for (int j = i + 1; j < expected.size(); ++j) {
                int mi = made.find(expected.name(i)), mj = made.find(expected.name(j));
                ASSERT_GE(mi, 0);
                ASSERT_GE(mj, 0);
                EXPECT_EQ(made.sem.at(mi, mj), expected.sem.at(i, j)) << expected.name(i) << " " << expected.name(j);
            }
    }
}

}  // namespace
}  // namespace opencv_test
