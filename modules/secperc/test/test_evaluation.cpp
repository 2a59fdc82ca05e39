// Segmentation scores on constructed label images, chain frames, and the files secperc_eval reads.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;
using cv::sec::REL_NOT_TOUCHING;
using cv::sec::REL_TOUCHING;

void writeText(const std::string& file, const std::string& text) { std::ofstream(file) << text; }

TEST(Secperc_Evaluation, segmentation_scores_of_constructed_labels) {
    // truth: object 1 = left half of a 10x10 image, object 2 = right half
    cv::Mat truth(10, 10, CV_32S, cv::Scalar(1));
    truth.colRange(5, 10).setTo(2);
    // estimate: columns 0-2 of object 1 in two pieces (3 and 4); segment 7 covers object 2 and columns 3-4
    // of object 1 (40 % of it): object 1 over-segmented, segment 7 under-segmented
    cv::Mat est(10, 10, CV_32S, cv::Scalar(0));
    est(cv::Rect(0, 0, 3, 5)).setTo(3);
    est(cv::Rect(0, 5, 3, 5)).setTo(4);
    est(cv::Rect(3, 0, 7, 10)).setTo(7);
    SegmentationScore s;
    s.add(est, truth);
    EXPECT_EQ(s.trueObjects, 2);
    EXPECT_EQ(s.segments, 3);
    // object 1 (50 px): best IoU 20 / (70 + 50 - 20) = 0.2 with segment 7, 15 / 50 = 0.3 with 3 or 4
    // object 2 (50 px): 50 / 70 with segment 7
    EXPECT_NEAR(s.meanIoU(), (0.3 + 50.0 / 70.0) / 2, 1e-12);
    EXPECT_EQ(s.overSegmented, 1);   // object 1: pieces 3, 4 and 7 each hold >= 10 %
    EXPECT_EQ(s.underSegmented, 1);  // segment 7: 40 % of object 1 and all of object 2
    // a perfect estimate (labels renamed): IoU 1, nothing over- or under-segmented
    SegmentationScore p;
    p.add(truth * 5, truth);
    EXPECT_DOUBLE_EQ(p.meanIoU(), 1.0);
    EXPECT_EQ(p.overSegmented + p.underSegmented, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.add(est.rowRange(0, 5), truth); }, "differ in size"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.add(est, truth, 0.0); }, "minShare"));
    cv::Mat f;
    est.convertTo(f, CV_32F);
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.add(f, truth); }, "estimated"));
}

TEST(Secperc_Evaluation, chain_frames_hold_the_last_keyframe) {
    cv::sec::SemanticEventChain c({"a", "b"});
    cv::sec::SemanticEventMatrix n(2, REL_NOT_TOUCHING), t(2, REL_TOUCHING);
    c.append(n, 2);
    c.append(t, 5);
    std::vector<cv::sec::SemanticEventMatrix> f = chainFrames(c, {2, 5}, 7);
    ASSERT_EQ(f.size(), 7u);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(f[i], i < 5 ? n : t) << i;
    EXPECT_TRUE(throwsCvErrorNaming([&] { chainFrames(c, {2}, 7); }, "keyframes"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { chainFrames(cv::sec::SemanticEventChain({"a"}), {}, 3); }, "empty"));
}

TEST(Secperc_Evaluation, perceived_chain_round_trip_and_bad_files) {
    const std::string dir = secpercTempDir("secperc_eval_files");
    cv::sec::SemanticEventChain c({"table", "hand", "object_1"});
    cv::sec::SemanticEventMatrix m(3, REL_NOT_TOUCHING);
    m.set(0, 2, REL_TOUCHING);
    c.append(m, 0);
    m.set(1, 2, REL_TOUCHING);
    c.append(m, 4);
    writeText(dir + "/scene.yml", formatPerceivedChain({"table", "hand", "object_1"}, c, {0, 4}));
    PerceivedChain p = readPerceivedChain(dir + "/scene.yml");
    EXPECT_EQ(p.names, std::vector<std::string>({"table", "hand", "object_1"}));
    EXPECT_EQ(p.hand(), 1);
    EXPECT_EQ(p.keyframes, std::vector<int>({0, 4}));
    ASSERT_EQ(p.chain.length(), 2);
    EXPECT_EQ(p.chain.sem(1), m);
    // bad files: the file and the key are named
    writeText(dir + "/bad1.yml", "chain_objects: [a, b]\nchain:\n   - { frame: 0, sem: [\"0 T\"] }\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readPerceivedChain(dir + "/bad1.yml"); }, "chain.sem"));
    writeText(dir + "/bad2.yml",
              "chain_objects: [a, b]\nchain:\n   - { frame: 3, sem: [\"0 T\", \"T 1\"] }\n"
              "   - { frame: 3, sem: [\"0 N\", \"N 1\"] }\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readPerceivedChain(dir + "/bad2.yml"); }, "not increasing"));
    writeText(dir + "/bad3.yml", "objects: [a]\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readPerceivedChain(dir + "/bad3.yml"); }, "chain_objects"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { readPerceivedChain(dir + "/none.yml"); }, dir + "/none.yml"));
    writeText(dir + "/bad4.yml", "chain_objects: [a, b]\nchain:\n   - { frame: 0, sem: [\"0 T\", \"T\\\" 1\"] }\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readPerceivedChain(dir + "/bad4.yml"); }, "not a SEM row"));
    cv::utils::fs::remove_all(dir);
}

TEST(Secperc_Evaluation, ground_truth_file_reads_back_and_rejects_bad_files) {
    const std::string dir = secpercTempDir("secperc_eval_gt");
    const std::string head =
        "%YAML:1.0\n---\nobjects:\n   -\n      name: table\n      support: 1\n      hand: 0\n   -\n      name: main\n"
        "      size: !!opencv-matrix\n         rows: 3\n         cols: 1\n         dt: d\n"
        "         data: [ 1., 2.,\n             3. ]\n      support: 0\n      hand: 0\n"
        "   -\n      name: hand\n      support: 0\n      hand: 1\n";
    const std::string frames =
        "frames:\n   -\n      index: 0\n      sem:\n         - \"0 T N\"\n         - \"T 1 N\"\n         - \"N N 2\"\n"
        "   -\n      index: 1\n      sem:\n         - \"0 T N\"\n         - \"T 1 T\"\n         - \"N T 2\"\n";
    writeText(dir + "/gt.yml", head + frames +
                                   "keyframes:\n   - 0\n   - 1\naction: push\nroles:\n   main: 1\n"
                                   "   primary: -1\n   secondary: -1\n");
    GroundTruthSequence g = readGroundTruth(dir + "/gt.yml");
    EXPECT_EQ(g.names, std::vector<std::string>({"table", "main", "hand"}));
    EXPECT_EQ(g.supports, std::vector<int>({0}));
    EXPECT_EQ(g.hand, 2);
    ASSERT_EQ(g.relations.size(), 2u);
    EXPECT_EQ(g.relations[1].at(1, 2), REL_TOUCHING);
    EXPECT_EQ(g.chain().length(), 2);
    EXPECT_EQ(g.action, "push");
    EXPECT_EQ(g.roles.main, 1);
    writeText(dir + "/k.yml", head + frames + "keyframes:\n   - 0\n   - 2\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readGroundTruth(dir + "/k.yml"); }, "keyframe 2"));
    writeText(dir + "/r.yml",
              head + frames + "keyframes: [0]\naction: push\nroles: {main: 7, primary: -1, secondary: -1}\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readGroundTruth(dir + "/r.yml"); }, "roles.main"));
    writeText(dir + "/s.yml", head + "frames:\n   - { sem: [\"0 T\", \"T 1\"] }\nkeyframes: [0]\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readGroundTruth(dir + "/s.yml"); }, "frames.sem"));
    writeText(dir + "/g.yml", "objects: [ unclosed\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { readGroundTruth(dir + "/g.yml"); }, dir + "/g.yml"));
    cv::utils::fs::remove_all(dir);
}

}  // namespace
}  // namespace opencv_test
