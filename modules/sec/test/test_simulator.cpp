// Forward simulation (3.2.6, Table 3.4 made concrete): analytic cases per effect.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::sec;

TEST(Sec_Simulator, pick_and_place_detaches_and_attaches) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    Scene next = simulateAction(s, o.get("pick_and_place"), RoleBinding{1, -1, 0});  // red apple onto the table
    EXPECT_EQ(REL_NOT_TOUCHING, next.sem.at(1, 3));
    EXPECT_EQ(REL_TOUCHING, next.sem.at(1, 0));
    EXPECT_EQ(2, relationChanges(s.sem, next.sem));
    EXPECT_EQ(structureBit(STRUCT_ALONE), structuresAround(next, 1));  // Table 3.4: alone on the support
    EXPECT_EQ(s.sem.at(2, 3), next.sem.at(2, 3));                      // nothing else moves
}

TEST(Sec_Simulator, push_together_and_push_apart) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario1_push.yml");
    Scene joined = simulateAction(s, o.get("push_together"), RoleBinding{1, -1, 2});
    EXPECT_EQ(REL_TOUCHING, joined.sem.at(1, 2));
    EXPECT_EQ(REL_TOUCHING, joined.sem.at(1, 0));                       // main keeps its support
    EXPECT_EQ(structureBit(STRUCT_SIDE), structuresAround(joined, 1));  // Table 3.4 row 28
    Scene apart = simulateAction(joined, o.get("push_apart"), RoleBinding{1, 2, -1});
    EXPECT_EQ(s.sem, apart.sem);
}

TEST(Sec_Simulator, cut_creates_a_piece_beside_main) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario4_cut.yml");
    Scene cut = simulateAction(s, o.get("cut"), RoleBinding{1, -1, 5});
    ASSERT_EQ(s.size() + 1, cut.size());
    int piece = cut.find("cucumber_piece");
    ASSERT_EQ(s.size(), piece);
    EXPECT_EQ(REL_TOUCHING, cut.sem.at(piece, 1));
    EXPECT_EQ(REL_TOUCHING, cut.sem.at(piece, 0));  // on the cucumber's support
    EXPECT_EQ(REL_NOT_TOUCHING, cut.sem.at(piece, 5));
    EXPECT_EQ(structureBit(STRUCT_SIDE), structuresAround(cut, 1));  // Table 3.4 row 6: side
    // A -> T twice, A -> N for the other four objects.
    EXPECT_EQ(6, relationChanges(s.sem, cut.sem));
    Scene again = simulateAction(cut, o.get("cut"), RoleBinding{1, -1, 5});
    EXPECT_GE(again.find("cucumber_piece_2"), 0);
}

TEST(Sec_Simulator, pour_brings_the_load_into_the_container) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario3_pour.yml");
    Scene poured = simulateAction(s, o.get("pour"), RoleBinding{3, -1, 1});
    EXPECT_FALSE(poured.isAbsent(4));
    EXPECT_EQ(REL_TOUCHING, poured.sem.at(4, 1));
    EXPECT_EQ(REL_NOT_TOUCHING, poured.sem.at(4, 3));
    EXPECT_THROW(simulateAction(s, o.get("pour"), RoleBinding{7, -1, 1}), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
