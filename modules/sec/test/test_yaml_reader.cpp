// The sec YAML reader (src/yaml_reader.cpp, issue #17): reads what cv::FileStorage writes and the bundled files
// exactly as cv::FileStorage reads them, and answers malformed text (the inputs that hang OpenCV 4.6's parser,
// deep nesting) with a cv::Exception naming source and line instead of hanging or overflowing the stack.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::sec;

const std::string kScene = "objects: [table, cup, box]\nsupports: [table]\ntouching: [\"table cup\", \"cup box\"]\n";

/** Every sec reader on @p text: each must throw, and the message must name the source. */
std::vector<std::string> errorsOfAllReaders(const std::string& text) {
    return {cvErrorMessage([&] { parseScene(text, "in.yml"); }),
            cvErrorMessage([&] { Ontology::parse(text, "in.yml"); }),
            cvErrorMessage([&] { SymbolicRules::parse(text, "in.yml"); })};
}

TEST(Sec_Yaml, inputs_that_hang_opencv46_are_errors_with_their_line) {
    // fuzz/regressions/sec_*/opencv46_* : cv::FileStorage::open loops forever on these (OpenCV 4.6.0).
    const std::string minimal = " x: 0\n- a-\n \n";
    for (const std::string& msg : errorsOfAllReaders(minimal)) {
        EXPECT_NE(std::string::npos, msg.find("in.yml: line 2: not valid YAML")) << msg;
        EXPECT_NE(std::string::npos, msg.find("indentation")) << msg;
    }
    const std::string blockInFlowPosition = " .%YA:ML1.0\n-\r0-\n ";
    for (const std::string& msg : errorsOfAllReaders(blockInFlowPosition))
        EXPECT_NE(std::string::npos, msg.find("in.yml: line 2")) << msg;
    const std::string properties = "\n   - able\n   er\n  - green_asurface\n   knife:\n      - tool\n";
    for (const std::string& msg : errorsOfAllReaders(properties))
        EXPECT_NE(std::string::npos, msg.find("in.yml: line 3")) << msg;
}

TEST(Sec_Yaml, deep_nesting_is_rejected_not_recursed) {
    const std::string depthError = "nested deeper than 64 levels";
    const std::vector<std::string> deep = {
        "objects: " + std::string(100000, '['),
        [] {
            std::string s = "objects: ";
            for (int i = 0; i < 100000; ++i) s += "{a: ";
            return s;
        }(),
        [] {
            std::string s;
            for (int i = 0; i < 100000; ++i) s += "- ";
            return s + "x\n";
        }(),
        [] {
            std::string s;
            for (int i = 0; i < 200; ++i) s += std::string(i, ' ') + "k:\n";
            return s;
        }(),
    };
    for (const std::string& text : deep)
        for (const std::string& msg : errorsOfAllReaders(text))
            EXPECT_NE(std::string::npos, msg.find(depthError)) << msg.substr(0, 200);
    // 64 levels are still read (the files use 4)
    const std::string ok = "objects: " + std::string(63, '[') + std::string(63, ']') + "\n";
    EXPECT_NE(std::string::npos,
              cvErrorMessage([&] { parseScene(ok, "ok.yml"); }).find("entry 0 (line 1): expected a name"));
}

TEST(Sec_Yaml, header_and_line_end_variants_read_the_same) {
    const std::string expected = formatScene(parseScene(kScene, "plain"));
    for (const std::string& head : {"%YAML:1.0\n---\n", "%YAML:1.0\n", "%YAML 1.2\n---\n", "---\n",
                                    "# comment\n\n---   # comment\n", "\xEF\xBB\xBF"})
        EXPECT_EQ(expected, formatScene(parseScene(head + kScene, "head"))) << head;
    EXPECT_EQ(expected, formatScene(parseScene(kScene + "...\n", "end marker")));
    std::string crlf;
    for (char c : kScene) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    EXPECT_EQ(expected, formatScene(parseScene(crlf, "crlf")));
    const std::string block =
        "objects:\n- table   # comment\n- 'cup'\n-    \"box\"\nsupports:\n  - table\n"
        "touching:\n  -  table cup\n  - [cup, box]\n";
    EXPECT_EQ(expected, formatScene(parseScene(block, "block")));
    const std::string multiLineFlow = "objects: [ table,\n   cup , # comment\n box ]\nsupports: {\n}\n";
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { parseScene(multiLineFlow, "f.yml"); }).find("'supports'"));
}

TEST(Sec_Yaml, reads_back_what_cv_file_storage_writes) {
    // Values with the characters cv::FileStorage quotes or escapes, written by cv::FileStorage itself (a value
    // starting with '[' or '{' would open a collection there).
    const std::vector<std::string> words = {"plain_word",
                                            "with space",
                                            "7starts_with_digit",
                                            "-dash",
                                            "quote\"d",
                                            "apo'strophe",
                                            "back\\slash",
                                            "hash#tag",
                                            "colon: x",
                                            "in[bracket]",
                                            "in{brace}",
                                            "comma,",
                                            "gr\xc3\xbcn",
                                            "tab\there",
                                            "new\nline",
                                            "12",
                                            "1.5",
                                            "true",
                                            "~"};
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "actions"
       << "[";
    for (size_t i = 0; i < words.size(); ++i)
        fs << "{"
           << "name" << cv::format("a%d", (int)i) << "goal" << words[i] << "category"
           << "with_main_support"
           << "roles"
           << "[:"
           << "main"
           << "]"
           << "pre_main"
           << "["
           << "alone"
           << "]"
           << "pre_secondary"
           << "n"
           << "post_main"
           << "[:"
           << "alone"
           << "side"
           << "]"
           << "}";
    fs << "]";
    const std::string text = fs.releaseAndGetString();
    ASSERT_EQ(0u, text.find("%YAML:1.0\n---\n"));
    Ontology written = Ontology::parse(text, "written");
    ASSERT_EQ(words.size(), written.actions().size()) << text;
    for (size_t i = 0; i < words.size(); ++i) EXPECT_EQ(words[i], written.actions()[i].goal) << text;
    Ontology o = Ontology::parse(
        "actions:\n  - { name: x, number: 12, type: -3, category: with_main_support, "
        "roles: [main], pre_main: [alone], pre_secondary: n, post_main: [alone], "
        "changes_structure: 1, priority: +7 }\n",
        "o.yml");
    EXPECT_EQ(12, o.actions()[0].number);
    EXPECT_EQ(-3, o.actions()[0].type);
    EXPECT_EQ(7, o.actions()[0].priority);
    EXPECT_TRUE(o.actions()[0].changesStructure);
}

TEST(Sec_Yaml, bundled_files_read_as_cv_file_storage_reads_them) {
    // cv::FileStorage is safe on these trusted files and is the independent reference here.
    cv::FileStorage ref(cvtest::findDataFile("sec/ontology.yml"), cv::FileStorage::READ);
    Ontology o = loadTestOntology();
    cv::FileNode list = ref["actions"];
    ASSERT_EQ(list.size(), o.actions().size());
    for (size_t i = 0; i < list.size(); ++i) {
        const ActionDefinition& a = o.actions()[i];
        EXPECT_EQ((std::string)list[(int)i]["name"], a.name);
        EXPECT_EQ((int)list[(int)i]["number"], a.number);
        EXPECT_EQ((int)list[(int)i]["type"], a.type);
        EXPECT_EQ((std::string)list[(int)i]["goal"], a.goal);
        EXPECT_EQ((std::string)list[(int)i]["category"], a.category);
    }
    cv::FileStorage refRules(cvtest::findDataFile("sec/rules.yml"), cv::FileStorage::READ);
    SymbolicRules rules = SymbolicRules::load(cvtest::findDataFile("sec/rules.yml"));
    cv::FileNode rlist = refRules["rules"];
    ASSERT_EQ(rlist.size(), rules.rules().size());
    for (size_t i = 0; i < rlist.size(); ++i) {
        EXPECT_EQ((std::string)rlist[(int)i]["action"], rules.rules()[i].action);
        EXPECT_EQ((std::string)rlist[(int)i]["role"], rules.rules()[i].role);
        const std::string on = (std::string)rlist[(int)i]["on"], is = (std::string)rlist[(int)i]["is"];
        EXPECT_EQ(on.empty() ? is : on, rules.rules()[i].property);
    }
}

TEST(Sec_Yaml, syntax_errors_name_source_line_and_key) {
    struct Bad {
        std::string text;
        std::vector<std::string> parts;
    };
    const std::vector<Bad> bad = {
        {"objects:\n  - a\n  - 'b\n", {"s.yml: line 3: not valid YAML", "not closed", "'objects/1'"}},
        {"objects: [a, b\n", {"s.yml: line 2", "'[' of line 1 is not closed", "'objects'"}},
        {"objects: [a, b\nsupports: [a]\n", {"s.yml: line 2", "expected ',' or ']', found 's'"}},
        {"objects: [a, b]\nobjects: [c]\n", {"s.yml: line 2", "duplicated key 'objects'"}},
        {"objects: [a, b]\nsupports:\n\t- a\n", {"s.yml: line 3", "tab"}},
        {"objects: &x [a, b]\n", {"s.yml: line 1", "anchors"}},
        {"objects: [a, b]\n---\nobjects: [c]\n", {"s.yml: line 2", "second document"}},
        {"objects: [a, b]\nsupports: a: b\n", {"s.yml: line 2", "unexpected ':'", "'supports'"}},
        {"objects: [a, b]\ntouching: [\"a \\q\"]\n", {"s.yml: line 2", "unknown escape", "'touching/0'"}},
        {"objects: [\"a\\x00\"]\n", {"s.yml: line 1", "U+0000"}},
        {"objects: [a, b]\n  supports: [a]\n", {"s.yml: line 2", "indentation"}},
        {"objects:\n  - a\n  b: c\n", {"s.yml: line 3", "indentation"}},
        {"objects: [a]\n- b\n", {"s.yml: line 2", "sequence entry where a key was expected"}},
    };
    for (const Bad& b : bad) {
        const std::string msg = cvErrorMessage([&] { parseScene(b.text, "s.yml"); });
        for (const std::string& part : b.parts) EXPECT_NE(std::string::npos, msg.find(part)) << b.text << " -> " << msg;
    }
}

TEST(Sec_Yaml, scene_names_and_properties_are_single_words) {
    // cv::FileStorage writes a scene back; a word with blanks or a leading quote would not read back the same.
    const std::string head = "objects: [t, x]\nsupports: [t]\ntouching: [\"t x\"]\n";
    EXPECT_NE(std::string::npos, cvErrorMessage([&] {
                                     parseScene(head + "properties: {x: [ok, \"a b\"]}\n", "s.yml");
                                 }).find("s.yml: key 'properties/x' entry 1: 'a b' is not a single word"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] {
                                     parseScene(head + "properties: {x: [\"'q'\"]}\n", "s.yml");
                                 }).find("'properties/x' entry 0"));
    EXPECT_NE(std::string::npos, cvErrorMessage([] {
                                     parseScene("objects: [t, \"'x'\"]\nsupports: [t]\ntouching: []\n", "s.yml");
                                 }).find("key 'objects' entry 1: ''x'' is not a single word"));
}

TEST(Sec_Yaml, numbers_are_not_names_and_quoted_numbers_are_not_integers) {
    EXPECT_NE(std::string::npos, cvErrorMessage([] {
                                     parseScene("objects: [t, 1]\nsupports: [t]\ntouching: []\n", "s.yml");
                                 }).find("key 'objects' entry 1 (line 1): expected a name"));
    EXPECT_NO_THROW(parseScene("objects: [t, \"1\"]\nsupports: [t]\ntouching: []\n", "s.yml"));
    const std::string action =
        "actions:\n  - { name: x, number: NUMBER, category: with_main_support, roles: [main], "
        "pre_main: [alone], pre_secondary: n, post_main: [alone] }\n";
    for (const std::string number : {"\"3\"", "3.5", "99999999999", "0x10"}) {
        std::string text = action;
        text.replace(text.find("NUMBER"), 6, number);
        EXPECT_NE(std::string::npos,
                  cvErrorMessage([&] { Ontology::parse(text, "o.yml"); }).find("field 'number': expected an integer"))
            << number;
    }
}

TEST(Sec_Yaml, a_path_that_is_not_a_regular_file_is_refused_not_read) {
    // /dev/zero never ends: it was read until memory ran out (a table may name any scene path)
    for (const char* path : {"/dev/zero", "/tmp"}) {
        const std::string msg = cvErrorMessage([&] { readScene(path); });
        EXPECT_NE(std::string::npos, msg.find(std::string("'") + path + "' cannot be read (not a regular file)"))
            << msg;
    }
}

}  // namespace
}  // namespace opencv_test
