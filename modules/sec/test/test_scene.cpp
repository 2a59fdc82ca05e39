// Scene files: parse / write round trip and every rejection case (issue 3, "Data model").
#include "test_precomp.hpp"
#include <fstream>

namespace opencv_test {
namespace {

using namespace cv::sec;

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class Sec_SceneFiles : public testing::TestWithParam<std::string> {};

TEST_P(Sec_SceneFiles, write_back_gives_the_same_file) {
    std::string path = cvtest::findDataFile("sec/" + GetParam());
    Scene scene = readScene(path);
    EXPECT_EQ(readAll(path), formatScene(scene));
    Scene again = parseScene(formatScene(scene), "again");
    EXPECT_EQ(scene.sem, again.sem);
    EXPECT_EQ(scene.supports, again.supports);
    ASSERT_EQ(scene.size(), again.size());
    for (int i = 0; i < scene.size(); ++i) {
        EXPECT_EQ(scene.objects[i].name, again.objects[i].name);
        EXPECT_EQ(scene.objects[i].properties, again.objects[i].properties);
    }
}

INSTANTIATE_TEST_CASE_P(Sec, Sec_SceneFiles,
                        testing::Values("scenario1_push.yml", "scenario2_pick_and_place.yml", "scenario3_pour.yml",
                                        "scenario4_cut.yml", "affordance_scene1.yml", "affordance_scene2.yml",
                                        "affordance_scene3.yml"));

TEST(Sec_Scene, sem_rows_as_printed_in_the_thesis) {
    // Scenario 2 of thesis 3.3.3: the cutting board (id 3) touches the table, both apples; the plate touches
    // only the table.
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    ASSERT_EQ(5, s.size());
    EXPECT_EQ("cutting_board", s.name(3));
    EXPECT_EQ(REL_TOUCHING, s.sem.at(3, 1));
    EXPECT_EQ(REL_TOUCHING, s.sem.at(1, 3));
    EXPECT_EQ(REL_NOT_TOUCHING, s.sem.at(0, 1));
    EXPECT_EQ(std::vector<int>{0}, s.supports);
    EXPECT_EQ("T T T 3 N", s.sem.rows()[3]);
    Scene pour = loadTestScene("scenario3_pour.yml");
    EXPECT_TRUE(pour.isAbsent(4));
    EXPECT_FALSE(pour.isAbsent(1));
    EXPECT_TRUE(pour.objects[1].hasProperty("container"));
}

TEST(Sec_Scene, touching_list_and_sem_rows_give_the_same_relations) {
    Scene a = parseScene("objects: [t, x, y]\nsupports: [t]\ntouching: [\"t x\", \"x y\"]\n", "a.yml");
    Scene b = parseScene("objects: [t, x, y]\nsupports: [t]\nsem: [\"0 T N\", \"T 1 T\", \"N T 2\"]\n", "b.yml");
    EXPECT_EQ(a.sem, b.sem);
    EXPECT_TRUE(a.touchingList);
    EXPECT_FALSE(b.touchingList);
}

struct BadScene {
    const char* text;
    std::vector<const char*> mustMention;
};

void PrintTo(const BadScene& b, std::ostream* os) { *os << b.mustMention.back(); }

class Sec_SceneRejects : public testing::TestWithParam<BadScene> {};

TEST_P(Sec_SceneRejects, message_names_file_key_and_entry) {
    std::string msg = cvErrorMessage([&] { parseScene(GetParam().text, "bad_scene.yml"); });
    ASSERT_FALSE(msg.empty()) << "accepted: " << GetParam().text;
    for (const char* word : GetParam().mustMention)
        EXPECT_NE(std::string::npos, msg.find(word)) << msg << " lacks " << word;
}

INSTANTIATE_TEST_CASE_P(
    Sec, Sec_SceneRejects,
    testing::Values(
        // asymmetric matrix: row 1 says x touches y, row 2 says it does not
        BadScene{"objects: [t, x, y]\nsupports: [t]\nsem: [\"0 T N\", \"T 1 T\", \"N N 2\"]\n",
                 {"bad_scene.yml", "'sem'", "entry 1 column 2", "not symmetric"}},
        BadScene{"objects: [t, x]\nsupports: [t]\ntouching: [\"t z\"]\n",
                 {"bad_scene.yml", "'touching'", "entry 0", "'z'"}},
        BadScene{"objects: [t, x]\nsupports: [table]\ntouching: [\"t x\"]\n",
                 {"bad_scene.yml", "'supports'", "'table'"}},
        BadScene{"objects: [t, x]\nsupports: [t]\ntouching: [\"t x\"]\nproperties: { q: [container] }\n",
                 {"bad_scene.yml", "'properties'", "'q'"}},
        BadScene{"objects: [t, x, x]\nsupports: [t]\ntouching: [\"t x\"]\n",
                 {"bad_scene.yml", "'objects'", "entry 2", "duplicated", "'x'"}},
        BadScene{"objects: [t, x]\ntouching: [\"t x\"]\n", {"bad_scene.yml", "'supports'", "support"}},
        BadScene{"objects: [t, x]\nsupports: []\ntouching: [\"t x\"]\n", {"bad_scene.yml", "'supports'"}},
        BadScene{"objects: [t, x]\nsupports: [t]\nsem: [\"0 Q\", \"T 1\"]\n", {"bad_scene.yml", "'sem'", "'Q'"}},
        BadScene{"objects: [t, x]\nsupports: [t]\nsem: [\"0 T\", \"T 7\"]\n",
                 {"bad_scene.yml", "'sem'", "entry 1", "diagonal"}},
        BadScene{"objects: [t, x]\nsupports: [t]\nsem: [\"0 T\"]\n", {"bad_scene.yml", "'sem'", "1 rows"}},
        BadScene{"objects: [t, x]\nsupports: [t]\nsem: [\"0 T N\", \"T 1\"]\n", {"bad_scene.yml", "'sem' entry 0"}},
        BadScene{"objects: [t, x]\nsupports: [t]\n", {"bad_scene.yml", "'sem'", "'touching'"}},
        BadScene{"objects: [t, x]\nsupports: [t]\ntouching: [\"t\"]\n",
                 {"bad_scene.yml", "'touching' entry 0", "two names"}},
        BadScene{"objects: [t, x]\nsupports: [t]\ntouching: [\"x x\"]\n", {"bad_scene.yml", "'touching' entry 0"}},
        BadScene{"supports: [t]\n", {"bad_scene.yml", "'objects'"}},
        BadScene{"objects: [t, x\n", {"bad_scene.yml", "YAML"}}));

TEST(Sec_Scene, missing_file_is_named) {
    std::string msg = cvErrorMessage([] { readScene("/nonexistent/scene.yml"); });
    EXPECT_NE(std::string::npos, msg.find("/nonexistent/scene.yml"));
}

// OpenCV 4.6's YAML parser hangs or aborts on some binary input (fuzz/regressions/sec_*): every reader
// rejects bytes that are not UTF-8 text first, naming the source and the line.
TEST(Sec_Scene, binary_bytes_are_rejected_with_their_line) {
    const std::string good = "objects: [table, cup]\nsupports: [table]\ntouching: [\"table cup\"]\n";
    EXPECT_NO_THROW(parseScene(good, "good"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] {
                                     parseScene(good + "# \xff\n", "s.yml");
                                 }).find("s.yml: line 4: byte 0xFF is not YAML text"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] {
                                     parseScene(std::string("objects:\n  - a\0b\n", 17), "s.yml");
                                 }).find("s.yml: line 2: byte 0x00"));
    EXPECT_NE(std::string::npos,
              cvErrorMessage([&] { Ontology::parse("actions: []\n\x01", "o.yml"); }).find("o.yml: line 2"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { SymbolicRules::parse("rules: [\xc3]", "r.yml"); }).find("0xC3"));
    EXPECT_NO_THROW(
        parseScene("objects: [table, \"gr\xc3\xbcn\"]\nsupports: [table]\ntouching: []\n", "utf8"));  // UTF-8 names
}

TEST(Sec_SemanticEventMatrix, symmetric_set_and_changes) {
    SemanticEventMatrix a(3), b(3);
    a.set(0, 2, REL_TOUCHING);
    EXPECT_EQ(REL_TOUCHING, a.at(2, 0));
    EXPECT_EQ(1, a.countChanges(b));
    b.set(1, 2, REL_ABSENT);
    EXPECT_EQ(2, a.countChanges(b));
    EXPECT_THROW(a.set(1, 1, REL_TOUCHING), cv::Exception);
    EXPECT_THROW(a.at(3, 0), cv::Exception);
    EXPECT_EQ(3, a.addObject(REL_ABSENT));
    EXPECT_EQ(REL_ABSENT, a.at(3, 1));
    EXPECT_EQ(REL_TOUCHING, a.at(0, 2));
}

}  // namespace
}  // namespace opencv_test
