// Affordance (3.2.5) and the reproduction of thesis Table 3.8 on the scenes of Fig. 3.13 (3.3.1, 3.3.2).
#include "test_precomp.hpp"
#include <set>

namespace opencv_test {
namespace {

using namespace cv::sec;

struct Column {
    const char* scene;
    const char* main;
    const char* primary;
    const char* secondary;
};

const Column kColumns[6] = {
    {"affordance_scene1.yml", "apple", "red_pedestal", "box"},
    {"affordance_scene1.yml", "cup", "box", "red_pedestal"},
    {"affordance_scene2.yml", "apple", "yellow_pedestal", "blue_plate"},
    {"affordance_scene2.yml", "yellow_pedestal", "green_plate", "blue_plate"},
    {"affordance_scene3.yml", "orange", "board", "cup"},
    {"affordance_scene3.yml", "apple", "cup", "board"},
};

// Thesis Table 3.8 as printed (y = check mark), rows 1-26 and 28-29; row 27/30 are both "grasp".
const std::pair<const char*, const char*> kThesis[] = {
    {"punch", "yyyyyy"},        {"flick", "yyyyyy"},         {"poke", "yyyyyy"},
    {"chop", "y---y-"},         {"bore", "yyyyyy"},          {"cut", "y---y-"},
    {"scratch", "yyyyyy"},      {"scissor_cut", "y---y-"},   {"squash", "yyy-yy"},
    {"draw", "yyyyyy"},         {"push", "yyy-yy"},          {"stir", "nnnnnn"},
    {"knead", "yyy-yy"},        {"rub", "yyyyyy"},           {"lever", "nnnnnn"},
    {"scoop", "yyy-yy"},        {"take_down", "y---y-"},     {"push_down", "y---y-"},
    {"rip_off", "y---y-"},      {"break_off", "nnnnnn"},     {"uncover_pick_and_place", "nnnnnn"},
    {"uncover_push", "nnnnnn"}, {"put_on_top", "y-y-y-"},    {"push_on_top", "------"},
    {"put_over", "nnnnnn"},     {"push_over", "nnnnnn"},     {"grasp", "yyy-yy"},
    {"push_apart", "-yy--y"},   {"push_together", "------"},
};

// Cells where Table 3.8 contradicts the thesis' own Table 3.3 (our ontology follows Table 3.3): the
// side-structure (Fig. 3.9b) columns 2, 3, 6 and, for draw / rub, column 4 (side + tower). See README.
const std::set<std::pair<std::string, int>> kKnownDifferences = {
    {"chop", 1},      {"chop", 2},      {"chop", 5},      {"squash", 1},    {"squash", 2},
    {"squash", 5},    {"draw", 1},      {"draw", 2},      {"draw", 3},      {"draw", 5},
    {"rub", 1},       {"rub", 2},       {"rub", 3},       {"rub", 5},       {"take_down", 1},
    {"take_down", 2}, {"take_down", 5}, {"push_down", 1}, {"push_down", 2}, {"push_down", 5},
};

char cellOf(AffordanceStatus s) { return s == AFFORD_ALLOWED ? 'y' : s == AFFORD_UNDECIDABLE ? 'n' : '-'; }

TEST(Sec_Affordance, reproduces_table_3_8) {
    Ontology ontology = loadTestOntology();
    int agree = 0, total = 0;
    for (int c = 0; c < 6; ++c) {
        Scene scene = loadTestScene(kColumns[c].scene);
        RoleBinding roles;
        roles.main = scene.require(kColumns[c].main, "main");
        roles.primary = scene.require(kColumns[c].primary, "primary");
        roles.secondary = scene.require(kColumns[c].secondary, "secondary");
        for (const auto& row : kThesis) {
            Affordance a = evaluateAffordance(scene, ontology.get(row.first), roles);
            bool differs = kKnownDifferences.count({row.first, c}) > 0;
            char ours = cellOf(a.status);
            ++total;
            agree += ours == row.second[c];
            if (differs)
                EXPECT_NE(row.second[c], ours) << row.first << " column " << c + 1 << ": " << a.reason;
            else
                EXPECT_EQ(row.second[c], ours) << row.first << " column " << c + 1 << ": " << a.reason;
        }
    }
    EXPECT_EQ(total - (int)kKnownDifferences.size(), agree);
}

TEST(Sec_Affordance, reasons_name_the_failed_precondition) {
    Ontology ontology = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    RoleBinding r;
    r.main = s.find("cutting_board");
    r.secondary = s.find("plate");
    Affordance a = evaluateAffordance(s, ontology.get("pick_and_place"), r);
    EXPECT_EQ(AFFORD_DENIED, a.status);
    EXPECT_NE(std::string::npos, a.reason.find("tower")) << a.reason;
    EXPECT_NE(std::string::npos, a.reason.find("red_apple")) << a.reason;

    r.secondary = s.find("red_apple");  // already touching
    EXPECT_NE(std::string::npos,
              evaluateAffordance(s, ontology.get("pick_and_place"), r).reason.find("already touches"));
    r.secondary = -1;
    EXPECT_EQ(AFFORD_UNDECIDABLE, evaluateAffordance(s, ontology.get("pick_and_place"), r).status);
    EXPECT_EQ(AFFORD_UNDECIDABLE, evaluateAffordance(s, ontology.get("stir"), r).status);
    r.main = 0;
    EXPECT_NE(std::string::npos, evaluateAffordance(s, ontology.get("push"), r).reason.find("is a support"));
    r.main = 9;
    EXPECT_THROW(evaluateAffordance(s, ontology.get("push"), r), cv::Exception);
}

TEST(Sec_Affordance, pour_into_an_obstructed_bowl_is_denied) {
    // Scenario 3: the bowl (secondary of pour) carries the apple, a tower (Fig. 3.9c).
    Ontology ontology = loadTestOntology();
    Scene s = loadTestScene("scenario3_pour.yml");
    RoleBinding r;
    r.main = s.find("bottle");
    r.secondary = s.find("bowl");
    Affordance a = evaluateAffordance(s, ontology.get("pour"), r);
    EXPECT_EQ(AFFORD_DENIED, a.status);
    EXPECT_NE(std::string::npos, a.reason.find("secondary 'bowl'")) << a.reason;
}

TEST(Sec_Ontology, holds_every_action_of_the_issue) {
    Ontology o = loadTestOntology();
    for (const char* name : {"punch",          "flick",        "poke",
                             "chop",           "bore",         "cut",
                             "scratch",        "scissor_cut",  "squash",
                             "draw",           "push",         "stir",
                             "knead",          "rub",          "lever",
                             "scoop",          "take_down",    "push_down",
                             "rip_off",        "break_off",    "uncover_pick_and_place",
                             "uncover_push",   "put_on_top",   "push_on_top",
                             "put_over",       "push_over",    "push_apart",
                             "push_together",  "push_from_to", "grasp",
                             "pick_and_place", "pour"})
        EXPECT_GE(o.find(name), 0) << name;
    // Table 3.3 row 6 (cut) and Table 3.4 row 28 (push together) spot checks.
    const ActionDefinition& cut = o.get("cut");
    EXPECT_EQ(structureBit(STRUCT_ALONE), cut.preMain);
    EXPECT_EQ(structureBit(STRUCT_ALONE) | structureBit(STRUCT_SIDE), cut.preSecondary);
    EXPECT_EQ(structureBit(STRUCT_SIDE), o.get("push_together").postMain);
    EXPECT_TRUE(o.get("pick_and_place").changesStructure);
    EXPECT_FALSE(o.get("draw").changesStructure);
    EXPECT_TRUE(o.get("lever").needsHighLevel);
    EXPECT_EQ("load_container", o.get("pour").category);
    EXPECT_THROW(o.get("fly"), cv::Exception);
}

TEST(Sec_Ontology, user_actions_without_recompiling_and_rejections) {
    const char* good =
        "actions:\n  - { name: slide, category: with_main_support, roles: [main, secondary],\n"
        "      pre_main: [alone], pre_secondary: n, post_main: [side], changes_structure: true,\n"
        "      same_support: true, effect: { attach: secondary } }\n";
    Ontology o = Ontology::parse(good, "user.yml");
    ASSERT_EQ(1u, o.actions().size());
    EXPECT_TRUE(o.actions()[0].effect.attachSecondary);
    EXPECT_FALSE(o.actions()[0].secondaryRelevant);

    struct Bad {
        const char* text;
        const char* word;
    };
    const Bad bad[] = {
        {"actions:\n  - { name: x, category: flying, roles: [main], pre_main: [alone], pre_secondary: n, post_main: "
         "[alone] }\n",
         "'category'"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [main], pre_main: [round], pre_secondary: n, "
         "post_main: [alone] }\n",
         "'round'"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [main], pre_secondary: n, post_main: [alone] "
         "}\n",
         "'pre_main'"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [hand], pre_main: [a], pre_secondary: n, "
         "post_main: [a] }\n",
         "'hand'"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [main], pre_main: [a], pre_secondary: n, "
         "post_main: [a], effect: { attach: secondary } }\n",
         "no secondary"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [main], pre_main: [a], pre_secondary: n, "
         "post_main: [a], effect: { detach: some } }\n",
         "'some'"},
        {"actions:\n  - { name: x, category: with_main_support, roles: [main], pre_main: [a], pre_secondary: n, "
         "post_main: [a] }\n"
         "  - { name: x, category: with_main_support, roles: [main], pre_main: [a], pre_secondary: n, post_main: [a] "
         "}\n",
         "duplicated"},
        {"nothing: 1\n", "'actions'"},
    };
    for (const Bad& b : bad) {
        std::string msg = cvErrorMessage([&] { Ontology::parse(b.text, "user.yml"); });
        EXPECT_NE(std::string::npos, msg.find("user.yml")) << msg;
        EXPECT_NE(std::string::npos, msg.find(b.word)) << msg;
    }
}

}  // namespace
}  // namespace opencv_test
