// Tests of rv::cli against hand-written command lines and folders.
#include "robovision/cli.hpp"
#include "robovision/image_output.hpp"

#include <gtest/gtest.h>

namespace {

using rv::cli::Args;
using rv::cli::BadInput;
namespace fs = std::filesystem;

const std::vector<rv::cli::Option> kOptions = {{"--out", true, "output folder"},
                                               {"--rate", true, "Hz"},
                                               {"--frames", true, "count"},
                                               {"--mode", true, "fast|exact"},
                                               {"--force", false, "write into a non-empty folder"}};

Args parse(std::vector<std::string> words) {
    std::vector<char*> argv{const_cast<char*>("prog")};
    for (std::string& w : words) argv.push_back(&w[0]);
    return Args(int(argv.size()), argv.data(), kOptions, "--out DIR");
}

std::string badInputMessage(const std::function<void()>& f) {
    try {
        f();
    } catch (const BadInput& e) {
        return e.message;
    }
    return "";
}

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("rv_cli_test_" + name);
    fs::remove_all(d);
    return d;
}

TEST(Common_Cli, parses_values_and_switches) {
    const Args a = parse({"--out", "x", "--rate", "30.5", "--frames", "12", "--force"});
    EXPECT_EQ(a.str("--out"), "x");
    EXPECT_DOUBLE_EQ(a.real("--rate", 0), 30.5);
    EXPECT_EQ(a.integer("--frames", 0), 12);
    EXPECT_TRUE(a.flag("--force"));
    EXPECT_FALSE(a.has("--mode"));
    EXPECT_EQ(a.choice("--mode", {"fast", "exact"}, "fast"), "fast");
    EXPECT_FALSE(a.helpRequested());
}

TEST(Common_Cli, rejects_unknown_repeated_and_missing_values) {
    EXPECT_NE(badInputMessage([] { parse({"--bogus"}); }).find("unknown option '--bogus'"), std::string::npos);
    EXPECT_NE(badInputMessage([] { parse({"positional"}); }).find("unknown option"), std::string::npos);
    EXPECT_NE(badInputMessage([] { parse({"--out", "a", "--out", "b"}); }).find("given twice"), std::string::npos);
    EXPECT_NE(badInputMessage([] { parse({"--out"}); }).find("needs a value"), std::string::npos);
    EXPECT_NE(badInputMessage([] { parse({}).required("--out"); }).find("--out is required"), std::string::npos);
}

TEST(Common_Cli, rejects_bad_numbers_naming_the_option) {
    EXPECT_NE(badInputMessage([] { parse({"--rate", "fast"}).real("--rate", 0); }).find("--rate"), std::string::npos);
    EXPECT_NE(badInputMessage([] { parse({"--rate", "nan"}).real("--rate", 0); }).find("finite"), std::string::npos);
    EXPECT_NE(badInputMessage([] {
                  parse({"--rate", "0"}).real("--rate", 1, 1e-3, 1e3);
              }).find("outside"),
              std::string::npos);
    EXPECT_NE(badInputMessage([] {
                  parse({"--frames", "1.5"}).integer("--frames", 0);
              }).find("not an integer"),
              std::string::npos);
    EXPECT_NE(badInputMessage([] {
                  parse({"--frames", "99999999999999999999"}).integer("--frames", 0);
              }).find("not an integer"),
              std::string::npos);
    EXPECT_NE(badInputMessage([] {
                  parse({"--frames", "-3"}).integer("--frames", 0, 1, 100);
              }).find("outside [1, 100]"),
              std::string::npos);
    EXPECT_NE(badInputMessage([] {
                  parse({"--mode", "slow"}).choice("--mode", {"fast", "exact"}, "fast");
              }).find("fast, exact"),
              std::string::npos);
}

TEST(Common_Cli, lists_are_checked_part_by_part) {
    const std::vector<rv::cli::Option> o = {{"--sizes", true, ""}, {"--sigmas", true, ""}};
    std::vector<std::string> w = {"prog", "--sizes", "3,5,9", "--sigmas", "0.5,2"};
    std::vector<char*> argv;
    for (std::string& x : w) argv.push_back(&x[0]);
    const Args a(int(argv.size()), argv.data(), o);
    EXPECT_EQ(a.integerList("--sizes", {}), (std::vector<long>{3, 5, 9}));
    EXPECT_EQ(a.realList("--sigmas", {}), (std::vector<double>{0.5, 2}));
    EXPECT_NE(badInputMessage([&] { a.integerList("--sizes", {}, 4, 10); }).find("3 is outside [4, 10]"),
              std::string::npos);
    EXPECT_EQ(a.commandLine(), "prog --sizes 3,5,9 --sigmas 0.5,2");
    std::vector<std::string> bad = {"prog", "--sizes", "3,x"};
    std::vector<char*> badArgv;
    for (std::string& x : bad) badArgv.push_back(&x[0]);
    const Args b(int(badArgv.size()), badArgv.data(), o);
    EXPECT_NE(badInputMessage([&] { b.integerList("--sizes", {}); }).find("'x' is not an integer"), std::string::npos);
}

TEST(Common_Cli, repeatable_options_keep_every_value) {
    const std::vector<rv::cli::Option> o = {{"--est", true, "", true}, {"--gt", true, ""}};
    std::vector<std::string> w = {"prog", "--est", "a.txt", "--gt", "g.txt", "--est", "b.txt"};
    std::vector<char*> argv;
    for (std::string& x : w) argv.push_back(&x[0]);
    const Args a(int(argv.size()), argv.data(), o);
    EXPECT_EQ(a.all("--est"), (std::vector<std::string>{"a.txt", "b.txt"}));
    EXPECT_EQ(a.all("--gt"), (std::vector<std::string>{"g.txt"}));
    std::vector<std::string> twice = {"prog", "--gt", "g.txt", "--gt", "h.txt"};
    std::vector<char*> argv2;
    for (std::string& x : twice) argv2.push_back(&x[0]);
    EXPECT_NE(badInputMessage([&] { Args(int(argv2.size()), argv2.data(), o); }).find("--gt given twice"),
              std::string::npos);
}

TEST(Common_Cli, help_lists_every_option) {
    const Args a = parse({"--help"});
    EXPECT_TRUE(a.helpRequested());
    const std::string h = a.helpText("prog");
    for (const rv::cli::Option& o : kOptions) EXPECT_NE(h.find(o.name), std::string::npos) << o.name;
}

TEST(Common_Cli, output_folder_rules) {
    const fs::path d = freshDir("out");
    rv::cli::prepareOutputDir("--out", d.string(), false);  // created
    EXPECT_TRUE(fs::is_directory(d));
    rv::cli::prepareOutputDir("--out", d.string(), false);  // empty: accepted
    std::ofstream(d / "keep.txt") << "user data";
    EXPECT_NE(badInputMessage([&] { rv::cli::prepareOutputDir("--out", d.string(), false); }).find("not empty"),
              std::string::npos);
    rv::cli::prepareOutputDir("--out", d.string(), true);  // forced
    EXPECT_TRUE(fs::exists(d / "keep.txt"));               // and nothing was removed
    EXPECT_NE(badInputMessage([&] {
                  rv::cli::prepareOutputDir("--out", (d / "keep.txt").string(), true);
              }).find("not a folder"),
              std::string::npos);
    // an output inside the input (or the other way round) is refused even with --force
    EXPECT_NE(badInputMessage([&] {
                  rv::cli::prepareOutputDir("--out", (d / "sub").string(), true, {d.string()});
              }).find("overlaps"),
              std::string::npos);
    EXPECT_NE(badInputMessage([&] {
                  rv::cli::prepareOutputDir("--out", d.string(), true, {(d / "sub").string()});
              }).find("overlaps"),
              std::string::npos);
    fs::remove_all(d);
}

TEST(Common_Cli, atomic_write_replaces_whole_files) {
    const fs::path d = freshDir("atomic");
    fs::create_directories(d);
    rv::cli::writeFileAtomic(d / "a.txt", "first");
    rv::cli::writeFileAtomic(d / "a.txt", "second");
    std::ifstream f(d / "a.txt");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "second");
    EXPECT_FALSE(fs::exists(rv::cli::partialPathFor(d / "a.txt")));
    EXPECT_THROW(rv::cli::writeFileAtomic(d / "no_such_dir" / "a.txt", "x"), std::runtime_error);
    fs::remove_all(d);
}

TEST(Common_Cli, atomic_write_keeps_the_old_file_when_the_writer_fails) {
    const fs::path d = freshDir("atomic_fail");
    fs::create_directories(d);
    rv::cli::writeFileAtomic(d / "a.csv", "old");
    EXPECT_THROW(rv::cli::writeViaAtomic(d / "a.csv",
                                         [](const std::string& tmp) {
                                             std::ofstream(tmp) << "half a fi";
                                             throw std::runtime_error("disk full");
                                         }),
                 std::runtime_error);
    std::ifstream f(d / "a.csv");
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>()), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);  // no temporary file left
    EXPECT_EQ(rv::cli::partialPathFor("out/x.png").string(), "out/x.part.png");        // the format stays readable
    fs::remove_all(d);
}

TEST(Common_Cli, atomic_images_decode_and_bad_images_are_refused) {
    const fs::path d = freshDir("atomic_image");
    fs::create_directories(d);
    const cv::Mat image(8, 12, CV_16UC1, cv::Scalar(4000));
    rv::cli::writeImageAtomic(d / "depth.png", image);
    const cv::Mat back = cv::imread((d / "depth.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), CV_16UC1);
    EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
    EXPECT_THROW(rv::cli::writeImageAtomic(d / "empty.png", cv::Mat()), std::runtime_error);
    EXPECT_THROW(rv::cli::writeImageAtomic(d / "image.nosuchformat", image), std::runtime_error);
    EXPECT_FALSE(fs::exists(d / "empty.png"));
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);  // depth.png only
    fs::remove_all(d);
}

TEST(Common_Cli, a_stop_signal_is_recorded_once_then_default) {
    rv::cli::stopSignal = 0;
    rv::cli::stopOnSignals();
    EXPECT_FALSE(rv::cli::stopRequested());
    std::raise(SIGTERM);  // the handler records it instead of ending the test program
    EXPECT_TRUE(rv::cli::stopRequested());
    EXPECT_EQ(rv::cli::stopSignal, SIGTERM);
    rv::cli::stopSignal = 0;
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
}

TEST(Common_Cli, run_main_maps_errors_to_exit_codes) {
    EXPECT_EQ(rv::cli::runMain("prog", [] { return 0; }), 0);
    EXPECT_EQ(rv::cli::runMain("prog", []() -> int { throw BadInput{"bad"}; }), 2);
    EXPECT_EQ(rv::cli::runMain("prog", []() -> int { CV_Error(cv::Error::StsBadArg, "threshold must be >= 0"); }), 2);
    EXPECT_EQ(rv::cli::runMain("prog", []() -> int { throw std::runtime_error("disk full"); }), 1);
}

TEST(Common_Cli, require_file_and_folder) {
    const fs::path d = freshDir("inputs");
    EXPECT_NE(badInputMessage([&] { rv::cli::requireFolder("--sequence", d.string()); }).find("--sequence"),
              std::string::npos);
    fs::create_directories(d);
    EXPECT_NO_THROW(rv::cli::requireFolder("--sequence", d.string()));
    EXPECT_NE(badInputMessage([&] { rv::cli::requireFile("--config", d.string()); }).find("--config"),
              std::string::npos);
    fs::remove_all(d);
}

}  // namespace
