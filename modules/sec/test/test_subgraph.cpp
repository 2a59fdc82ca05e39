// Subgraph decomposition around main (Fig. 3.9, Fig. 3.10).
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::sec;

TEST(Sec_Subgraph, three_types_of_fig_3_9) {
    // Fig. 3.10: plate with a cup beside it and an apple on top; a bottle stands apart on the table.
    Scene s = parseScene(
        "objects: [table, plate, cup, apple, bottle]\nsupports: [table]\n"
        "touching: [\"table plate\", \"table cup\", \"plate cup\", \"plate apple\", \"table bottle\"]\n",
        "fig310");
    EXPECT_EQ((std::vector<int>{0, 1, 1, 2, 1}), objectLevels(s));
    std::vector<Subgraph> g = decomposeAround(s, 1);
    ASSERT_EQ(2u, g.size());  // the bottle does not touch the plate: disregarded
    EXPECT_EQ(STRUCT_SIDE, g[0].type);
    EXPECT_EQ(2, g[0].primary);
    EXPECT_EQ(STRUCT_TOWER, g[1].type);
    EXPECT_EQ(3, g[1].primary);
    EXPECT_EQ(std::vector<int>{0}, g[1].supports);
    // The apple lies on the plate: alone on its support (the plate).
    g = decomposeAround(s, 3);
    ASSERT_EQ(1u, g.size());
    EXPECT_EQ(STRUCT_ALONE, g[0].type);
    EXPECT_EQ(std::vector<int>{1}, g[0].supports);
    EXPECT_TRUE(decomposeAround(s, 0).empty());  // the support itself
    EXPECT_THROW(decomposeAround(s, 5), cv::Exception);
}

TEST(Sec_Subgraph, scenario2_board_has_two_towers) {
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    std::vector<Subgraph> g = decomposeAround(s, 3);
    ASSERT_EQ(2u, g.size());
    EXPECT_EQ(STRUCT_TOWER, g[0].type);
    EXPECT_EQ(1, g[0].primary);
    EXPECT_EQ(STRUCT_TOWER, g[1].type);
    EXPECT_EQ(2, g[1].primary);
    EXPECT_EQ(structureBit(STRUCT_ALONE), structuresAround(s, 4));  // the plate
}

TEST(Sec_Subgraph, absent_and_hanging_objects_have_no_structure) {
    Scene pour = loadTestScene("scenario3_pour.yml");
    EXPECT_EQ(-1, objectLevels(pour)[4]);
    EXPECT_TRUE(decomposeAround(pour, 4).empty());
    Scene knife = loadTestScene("scenario4_cut.yml");
    EXPECT_EQ(2, objectLevels(knife)[5]);  // the knife lies in the holder
    std::vector<Subgraph> g = decomposeAround(knife, 5);
    ASSERT_EQ(1u, g.size());
    EXPECT_EQ(STRUCT_ALONE, g[0].type);
    EXPECT_EQ(std::vector<int>{4}, g[0].supports);
}

TEST(Sec_Subgraph, structure_names) {
    EXPECT_EQ(STRUCT_TOWER, parseStructure("c"));
    EXPECT_EQ(STRUCT_SIDE, parseStructure("side"));
    EXPECT_EQ(-1, parseStructure("d"));
    EXPECT_STREQ("alone", structureName(STRUCT_ALONE));
}

}  // namespace
}  // namespace opencv_test
