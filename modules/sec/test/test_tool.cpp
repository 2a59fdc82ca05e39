// The `sec` tool: exit codes 0 / 1 / 2, JSON shapes, refusing non-empty output folders.
#include "test_precomp.hpp"
#include <cstdlib>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace opencv_test {
namespace {

struct ToolRun {
    int code;
    std::string out;
    std::string err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

ToolRun runTool(const std::string& args) {
    static int counter = 0;
    std::string base = cv::tempfile("sec_tool") + std::to_string(counter++);
    std::string cmd = std::string("\"") + SEC_TOOL_PATH + "\" " + args + " --ontology \"" +
                      cvtest::findDataFile("sec/ontology.yml") + "\" >" + base + ".out 2>" + base + ".err";
    int status = std::system(cmd.c_str());
    ToolRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

std::string scene(const std::string& name) { return "--scene \"" + cvtest::findDataFile("sec/" + name) + "\""; }

int lineCount(const std::string& s) { return (int)std::count(s.begin(), s.end(), '\n'); }

TEST(Sec_Tool, plan_json_ok) {
    ToolRun r = runTool("plan " + scene("scenario2_pick_and_place.yml") +
                        " --goal \"pick_and_place cutting_board plate\" --json");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_EQ(0u, r.out.find("{\"status\": \"ok\", \"plans\": [{\"steps\": [{\"action\": \"pick_and_place\", "
                             "\"main\": \"red_apple\", \"secondary\": \"table\"}, "))
        << r.out;
    EXPECT_NE(std::string::npos, r.out.find("\"actions\": 3, \"relation_changes\": 6}]"));
    EXPECT_NE(std::string::npos, r.out.find("\"expanded_nodes\": "));
    EXPECT_NE(std::string::npos, r.out.find("\"time_ms\": "));
}

TEST(Sec_Tool, plan_symbolic_and_all) {
    ToolRun r =
        runTool("plan " + scene("scenario4_cut.yml") + " --goal \"cut cucumber knife\" --symbolic --rules x.yml");
    EXPECT_EQ(2, r.code);
    r = runTool("plan " + scene("scenario4_cut.yml") + " --goal \"cut cucumber knife\" --rules \"" +
                cvtest::findDataFile("sec/rules.yml") + "\"");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_NE(std::string::npos, r.out.find("2. pick_and_place cucumber cutting_board")) << r.out;
    r = runTool("plan " + scene("scenario2_pick_and_place.yml") +
                " --goal \"pick_and_place cutting_board plate\" "
                "--all --max-length 4 --json");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_GT(std::count(r.out.begin(), r.out.end(), '{'), 20);
}

TEST(Sec_Tool, no_plan_exits_1) {
    ToolRun r = runTool("plan " + scene("scenario2_pick_and_place.yml") +
                        " --goal \"pick_and_place cutting_board plate\" "
                        "--max-length 2 --json");
    EXPECT_EQ(1, r.code);
    EXPECT_EQ(0u, r.out.find("{\"status\": \"no_plan\", \"plans\": [], \"expanded_nodes\": ")) << r.out;
}

TEST(Sec_Tool, bad_input_exits_2_with_one_line) {
    const char* cases[] = {
        "plan --goal \"pick_and_place cutting_board plate\"",  // no scene
        "plan --scene /nonexistent.yml --goal \"push red_apple\"",
        "fly",
        "",
        "plan --scene SCENE --goal \"pick_and_place pear plate\"",
        "plan --scene SCENE --goal \"pick_and_place cutting_board plate\" --max-length x",
        "plan --scene SCENE --goal \"pick_and_place cutting_board plate\" --max-length 0",
        "plan --scene SCENE --goal \"pick_and_place cutting_board plate\" --max-length 65",  // kMaxPlanLength
        "afford --scene SCENE",
        "afford --scene SCENE --main red_apple --wobble",
        "show --scene SCENE --main pear",
        "pddl --scene SCENE --goal \"pick_and_place cutting_board plate\"",
    };
    for (const char* c : cases) {
        std::string args = c;
        size_t at = args.find("SCENE");
        if (at != std::string::npos)
            args.replace(at, 5, "\"" + cvtest::findDataFile("sec/scenario2_pick_and_place.yml") + "\"");
        ToolRun r = runTool(args);
        EXPECT_EQ(2, r.code) << c;
        EXPECT_EQ(1, lineCount(r.err)) << c << ": " << r.err;
        EXPECT_EQ(0u, r.err.find("sec: ")) << r.err;
    }
    // A broken scene file: the message names the file and the key.
    std::string bad = cv::tempfile(".yml");
    std::ofstream(bad) << "objects: [t, x]\nsupports: [t]\nsem: [\"0 T\", \"N 1\"]\n";
    ToolRun r = runTool("show --scene " + bad);
    EXPECT_EQ(2, r.code);
    EXPECT_NE(std::string::npos, r.err.find(bad));
    EXPECT_NE(std::string::npos, r.err.find("'sem'"));
    std::remove(bad.c_str());
}

TEST(Sec_Tool, table38_reads_the_bundled_table) {
    // Read with the sec YAML reader since issue #17 (before: cv::FileStorage); the numbers are those the
    // cv::FileStorage version printed for the bundled table (README "Table 3.8").
    ToolRun r = runTool("table38");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_EQ(0u, r.out.find("| row | thesis action | ours (action) | apple/red_pedestal/box | cup/box/red_pedestal |"))
        << r.out;
    EXPECT_NE(std::string::npos,
              r.out.find("\n| 17 | take down | take_down | y | y (thesis -) | y (thesis -) | - | y | y (thesis -) |\n"))
        << r.out;
    EXPECT_NE(std::string::npos, r.out.find("\n160 of 180 cells agree; differing cells:\n")) << r.out;
}

TEST(Sec_Tool, table38_bad_table_exits_2_naming_file_and_line) {
    // the table names its scenes relative to its own folder: a private folder with a copy of one scene
    const std::string folder = cv::tempfile("sec_table");
    ASSERT_EQ(0, mkdir(folder.c_str(), 0700));
    const std::string table = folder + "/table.yml", scene = folder + "/scene1.yml";
    std::ofstream(scene) << slurp(cvtest::findDataFile("sec/affordance_scene1.yml"));
    const std::string scenario =
        "scenarios:\n  - { scene: scene1.yml, main: apple, primary: red_pedestal, secondary: box }\n";
    const std::vector<std::pair<std::string, std::string>> cases{
        {scenario + "rows:\n  - { row: 1, thesis: punch, action: punch, cells: \"y y\" }\n", "wrong number of cells"},
        {scenario + "rows:\n  - { row: one, thesis: punch, action: punch, cells: y }\n", "line 4: 'row'"},
        {scenario + "rows:\n  - { row: 1, action: punch, cells: y }\n", "line 4: 'thesis'"},
        {scenario, "'rows' missing or not a list"},
        {" x: 0\n- a-\n \n", "line 2: not valid YAML"},  // hangs OpenCV 4.6's cv::FileStorage
        {std::string("rows: [\0]\n", 10), "byte 0x00"},
    };
    for (const auto& c : cases) {
        std::ofstream(table, std::ios::binary) << c.first;
        ToolRun r = runTool("table38 --table " + table);
        EXPECT_EQ(2, r.code) << c.first;
        EXPECT_EQ(1, lineCount(r.err)) << r.err;
        EXPECT_NE(std::string::npos, r.err.find(table)) << r.err;
        EXPECT_NE(std::string::npos, r.err.find(c.second)) << c.second << ": " << r.err;
    }
    std::ofstream(table) << scenario << "rows:\n  - { row: 1, thesis: punch, action: punch, cells: y }\n";
    ToolRun ok = runTool("table38 --table " + table);
    EXPECT_EQ(0, ok.code) << ok.err;
    EXPECT_NE(std::string::npos, ok.out.find("\n| 1 | punch | punch | y |\n")) << ok.out;
    std::remove(table.c_str());
    std::remove(scene.c_str());
    rmdir(folder.c_str());
}

TEST(Sec_Tool, afford_and_show_json) {
    ToolRun r = runTool("afford " + scene("affordance_scene1.yml") +
                        " --main apple --primary red_pedestal --secondary box --json");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_EQ(0u, r.out.find("{\"actions\": {\"punch\": {\"status\": \"allowed\", \"reason\": ")) << r.out;
    EXPECT_NE(std::string::npos, r.out.find("\"stir\": {\"status\": \"undecidable\""));
    EXPECT_NE(std::string::npos, r.out.find("\"push_apart\": {\"status\": \"denied\""));
    r = runTool("show " + scene("scenario2_pick_and_place.yml") + " --main cutting_board --json");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_NE(std::string::npos, r.out.find("\"sem\": [\"0 N N T T\", \"N 1 N T N\""));
    EXPECT_NE(std::string::npos,
              r.out.find("{\"type\": \"tower\", \"main\": \"cutting_board\", \"primary\": \"red_apple\""));
}

TEST(Sec_Tool, pddl_refuses_non_empty_folder) {
    std::string dir = cv::tempfile("_pddl");
    ToolRun r = runTool("pddl " + scene("scenario2_pick_and_place.yml") +
                        " --goal \"pick_and_place cutting_board plate\" --out " + dir);
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_NE(std::string::npos, slurp(dir + "/domain.pddl").find("(define (domain sec)"));
    EXPECT_NE(std::string::npos, slurp(dir + "/problem.pddl").find("(:goal (goal-reached))"));
    r = runTool("pddl " + scene("scenario2_pick_and_place.yml") +
                " --goal \"pick_and_place cutting_board plate\" --out " + dir);
    EXPECT_EQ(2, r.code);
    EXPECT_NE(std::string::npos, r.err.find("--force"));
    r = runTool("pddl " + scene("scenario2_pick_and_place.yml") +
                " --goal \"pick_and_place cutting_board plate\" --out " + dir + " --force");
    EXPECT_EQ(0, r.code) << r.err;
    std::remove((dir + "/domain.pddl").c_str());
    std::remove((dir + "/problem.pddl").c_str());
    rmdir(dir.c_str());
}

/** Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian); (0, 0) if it is no PNG. */
cv::Size pngSize(const std::string& path) {
    const std::string bytes = slurp(path);
    if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return cv::Size();
    auto be32 = [&](size_t at) {
        return (int)(((unsigned char)bytes[at] << 24) | ((unsigned char)bytes[at + 1] << 16) |
                     ((unsigned char)bytes[at + 2] << 8) | (unsigned char)bytes[at + 3]);
    };
    return cv::Size(be32(16), be32(20));
}

TEST(Sec_Tool, draw_plan_strip_has_a_panel_per_step) {
    const std::string png = cv::tempfile(".png");
    ToolRun r = runTool("draw " + scene("scenario2_pick_and_place.yml") + " --main cutting_board" +
                        " --goal \"pick_and_place cutting_board plate\" --out " + png);
    ASSERT_EQ(0, r.code) << r.err;
    // the start scene and one panel after each of the plan's three steps (plan_json_ok), 420 x 300 each
    EXPECT_EQ(cv::Size(4 * 420, 300), pngSize(png));
    r = runTool("draw " + scene("scenario2_pick_and_place.yml") + " --out " + png);
    EXPECT_EQ(2, r.code);
    EXPECT_NE(std::string::npos, r.err.find("--force")) << r.err;
    EXPECT_EQ(1, lineCount(r.err));
    r = runTool("draw " + scene("scenario2_pick_and_place.yml") + " --out " + png + " --force");
    ASSERT_EQ(0, r.code) << r.err;
    EXPECT_EQ(cv::Size(420, 300), pngSize(png));
    std::remove(png.c_str());
}

TEST(Sec_Tool, draw_without_plan_exits_1_with_the_start_scene) {
    const std::string png = cv::tempfile(".png");
    ToolRun r = runTool("draw " + scene("scenario2_pick_and_place.yml") +
                        " --goal \"pick_and_place cutting_board plate\" --max-length 1 --out " + png);
    EXPECT_EQ(1, r.code);
    EXPECT_NE(std::string::npos, r.err.find("no plan")) << r.err;
    EXPECT_EQ(cv::Size(420, 300), pngSize(png));
    std::remove(png.c_str());
}

TEST(Sec_Tool, draw_bad_input_exits_2) {
    const std::string png = cv::tempfile(".png");
    for (const std::string& args :
         {std::string(" --out ") + cv::tempfile(".jpg"), " --main nothing --out " + png, std::string("")}) {
        ToolRun r = runTool("draw " + scene("scenario2_pick_and_place.yml") + args);
        EXPECT_EQ(2, r.code) << args;
        EXPECT_EQ(1, lineCount(r.err)) << args << ": " << r.err;
    }
    EXPECT_EQ(cv::Size(), pngSize(png));  // nothing written on bad input
}

}  // namespace
}  // namespace opencv_test
