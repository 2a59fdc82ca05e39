// The tools: exit codes 0 / 1 / 2, one-line errors, no overwriting, perception -> `sec show` / `sec plan`.
#include "test_precomp.hpp"
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

namespace opencv_test {
namespace {

struct ToolRun {
    int code;
    std::string out, err;
};

std::string slurpFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

ToolRun runTool(const std::string& tool, const std::string& args) {
    static int counter = 0;
    std::string base = cv::tempfile("secperc_tool") + std::to_string(counter++);
    std::string cmd = "\"" + tool + "\" " + args + " >" + base + ".out 2>" + base + ".err";
    int status = std::system(cmd.c_str());
    ToolRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurpFile(base + ".out"), slurpFile(base + ".err")};
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

int lines(const std::string& s) { return (int)std::count(s.begin(), s.end(), '\n'); }

#if defined(SECPERC_TOOL_PATH) && defined(SECPERC_SIM_TOOL_PATH) && defined(SEC_TOOL_PATH) && \
    defined(SECPERC_EVAL_TOOL_PATH)

TEST(Secperc_Tools, bad_input_exits_2_with_one_line) {
    for (const std::string& args :
         {std::string(""), std::string("--scene nope --out /tmp/x"), std::string("--scene stacked"),
          std::string("--random 99 --out /tmp/x"), std::string("--scene stacked --action push --out /tmp/x")}) {
        ToolRun r = runTool(SECPERC_SIM_TOOL_PATH, args);
        EXPECT_EQ(r.code, 2) << args;
        if (!args.empty()) EXPECT_EQ(lines(r.err), 1) << args;
    }
    for (const std::string& args :
         {std::string(""), std::string("juggle"), std::string("sec --sequence /nonexistent --out /tmp/x.yml"),
          std::string("segment --depth /nonexistent.png"), std::string("reason --depth")}) {
        ToolRun r = runTool(SECPERC_TOOL_PATH, args);
        EXPECT_EQ(r.code, 2) << args;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    }
    EXPECT_NE(runTool(SECPERC_TOOL_PATH, "segment --depth /nonexistent.png").err.find("/nonexistent.png"),
              std::string::npos);
    // limits (issue #17): past them, one line naming the option and its range, nothing rendered
    for (const std::string& args : {std::string("--action push --frames-per-phase 101 --out /tmp/x"),
                                    std::string("--action push --frames-per-phase 1 --out /tmp/x"),
                                    std::string("--scene stacked --views 11 --out /tmp/x")}) {
        ToolRun r = runTool(SECPERC_SIM_TOOL_PATH, args);
        EXPECT_EQ(r.code, 2) << args;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
        EXPECT_NE(r.err.find(args.find("views") != std::string::npos ? "[1, 10]" : "[2, 100]"), std::string::npos)
            << r.err;
    }
}

TEST(Secperc_Tools, sim_segment_reason_and_no_overwrite) {
    std::string dir = secpercTempDir("secperc_sim_scene");
    ASSERT_EQ(runTool(SECPERC_SIM_TOOL_PATH, "--scene two_boxes --out " + dir).code, 0);
    std::string v0 = dir + "/view_0/";
    ASSERT_FALSE(slurpFile(v0 + "00000_depth.png").empty());
    ASSERT_FALSE(slurpFile(dir + "/ground_truth.yml").empty());
    std::string before = slurpFile(dir + "/ground_truth.yml");
    ToolRun again = runTool(SECPERC_SIM_TOOL_PATH, "--scene stacked --out " + dir);
    EXPECT_EQ(again.code, 2);
    EXPECT_NE(again.err.find("not empty"), std::string::npos);
    EXPECT_EQ(slurpFile(dir + "/ground_truth.yml"), before);  // nothing overwritten
    std::string frame =
        "--depth " + v0 + "00000_depth.png --colour " + v0 + "00000_colour.png --intrinsics " + v0 + "intrinsics.yml";
    ToolRun seg = runTool(SECPERC_TOOL_PATH, "segment " + frame + " --json --overlay " + dir + "/overlay.png");
    EXPECT_EQ(seg.code, 0) << seg.err;
    EXPECT_NE(seg.out.find("\"segments\""), std::string::npos);
    EXPECT_EQ(runTool(SECPERC_TOOL_PATH, "segment " + frame + " --overlay " + dir + "/overlay.png").code, 2);  // exists
    ToolRun rs = runTool(SECPERC_TOOL_PATH, "reason " + frame + " --a object_1 --b object_2 --json");
    EXPECT_EQ(rs.code, 0) << rs.err;
    EXPECT_NE(rs.out.find("largest_free_cone"), std::string::npos);
    EXPECT_EQ(runTool(SECPERC_TOOL_PATH, "reason " + frame + " --a object_1 --b nothing").code, 2);
    cv::utils::fs::remove_all(dir);
}

TEST(Secperc_Tools, perceived_sequence_feeds_sec_show_and_sec_plan) {
    std::string dir = secpercTempDir("secperc_sim_seq");
    ASSERT_EQ(runTool(SECPERC_SIM_TOOL_PATH, "--action put_on_top --seed 4 --frames-per-phase 3 --out " + dir).code, 0);
    std::string scene = dir + "/perceived.yml";
    ToolRun s = runTool(SECPERC_TOOL_PATH, "sec --sequence " + dir + "/view_0 --out " + scene + " --json");
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_NE(s.out.find("short_form"), std::string::npos);
    ToolRun show = runTool(SEC_TOOL_PATH, "show --scene " + scene);
    EXPECT_EQ(show.code, 0) << show.err;
    EXPECT_NE(show.out.find("table"), std::string::npos);
    // the perceived end scene: main stands on the secondary; taking it down again is a plan
    ToolRun plan = runTool(SEC_TOOL_PATH, "plan --scene " + scene + " --goal \"take_down object_1 table\" --ontology " +
                                              cvtest::findDataFile("sec/ontology.yml"));
    EXPECT_NE(plan.code, 2) << plan.err;
    EXPECT_EQ(runTool(SECPERC_TOOL_PATH, "sec --sequence " + dir + "/view_0 --out " + scene).code, 2);  // exists
    ToolRun rec = runTool(SECPERC_TOOL_PATH, "recognise --sequence " + dir + "/view_0 --json");
    EXPECT_EQ(rec.code, 0) << rec.err;
    EXPECT_NE(rec.out.find("\"put_on_top\""), std::string::npos) << rec.out;
    cv::utils::fs::remove_all(dir);
}

TEST(Secperc_Tools, eval_scores_a_perceived_sequence_and_rejects_bad_folders) {
    const std::string dir = secpercTempDir("secperc_eval_tool"), gt = dir + "/gt", est = dir + "/est";
    ASSERT_EQ(runTool(SECPERC_SIM_TOOL_PATH, "--action push --seed 3 --frames-per-phase 2 --out " + gt).code, 0);
    ToolRun s =
        runTool(SECPERC_TOOL_PATH, "sec --sequence " + gt + "/view_0 --out " + est + "/scene.yml --labels " + est);
    ASSERT_EQ(s.code, 0) << s.err;
    ASSERT_FALSE(slurpFile(est + "/00000_objects.png").empty());
    ToolRun e = runTool(SECPERC_EVAL_TOOL_PATH, "--gt " + gt + " --est " + est + " --json");
    ASSERT_EQ(e.code, 0) << e.err;
    for (const char* key : {"\"sec_equal\": ", "\"touching\": {\"tp\": ", "\"recognition\": {\"correct\": ",
                            "\"segmentation\": {\"mean_iou\": ", "\"over_segmented\": "})
        EXPECT_NE(e.out.find(key), std::string::npos) << key << " in " << e.out;
    // a rendered push of a well separated box: perceived as the truth, the box segmented well
    EXPECT_NE(e.out.find("\"sec_equal\": true"), std::string::npos) << e.out;
    const size_t iou = e.out.find("\"mean_iou\": ");
    ASSERT_NE(iou, std::string::npos);
    EXPECT_GT(std::atof(e.out.c_str() + iou + 12), 0.7) << e.out;
    // --labels into a non-empty folder or into the input: refused, nothing written
    EXPECT_EQ(
        runTool(SECPERC_TOOL_PATH, "sec --sequence " + gt + "/view_0 --out " + dir + "/x.yml --labels " + est).code, 2);
    EXPECT_EQ(runTool(SECPERC_TOOL_PATH,
                      "sec --sequence " + gt + "/view_0 --out " + dir + "/y.yml --labels " + gt + "/view_0 --force")
                  .code,
              2);
    // bad input: one line, exit 2, the file or folder named
    const std::string missing = est + "/00003_objects.png";
    ASSERT_EQ(std::rename(missing.c_str(), (dir + "/moved.png").c_str()), 0);
    for (const std::string& args :
         {"--gt " + gt + " --est " + est, "--gt " + est + " --est " + est, "--gt " + gt + " --est " + dir + "/nothing",
          "--gt " + gt, "--gt " + gt + " --est " + est + " --view 12"}) {
        ToolRun r = runTool(SECPERC_EVAL_TOOL_PATH, args);
        EXPECT_EQ(r.code, 2) << args;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    }
    EXPECT_NE(runTool(SECPERC_EVAL_TOOL_PATH, "--gt " + gt + " --est " + est).err.find("00003_objects.png"),
              std::string::npos);
    // a label image of another size
    cv::imwrite(missing, cv::Mat(10, 10, CV_16U, cv::Scalar(1)));
    ToolRun size = runTool(SECPERC_EVAL_TOOL_PATH, "--gt " + gt + " --est " + est);
    EXPECT_EQ(size.code, 2);
    EXPECT_NE(size.err.find("10x10"), std::string::npos) << size.err;
    // a broken ground truth file
    std::ofstream(gt + "/ground_truth.yml") << "objects: [ unclosed\n";
    ToolRun broken = runTool(SECPERC_EVAL_TOOL_PATH, "--gt " + gt + " --est " + est);
    EXPECT_EQ(broken.code, 2);
    EXPECT_NE(broken.err.find("ground_truth.yml"), std::string::npos) << broken.err;
    cv::utils::fs::remove_all(dir);
}

#endif

}  // namespace
}  // namespace opencv_test
