// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheels0/data.csv: writer and reader agree, the sequence finds the file, malformed files give errors that
// name file, line and entry.
#include "test_precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <fstream>

namespace opencv_test {
namespace {

std::string writeText(const std::string& text) {
    const std::string path = cv::tempfile(".csv");
    std::ofstream(path) << text;
    return path;
}

/** The message of the exception f throws ("" if none). */
template <typename F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const cv::Exception& e) {
        return e.err;
    }
    return "";
}

TEST(Omnidata_Wheels, writerAndReaderAgree) {
    std::vector<WheelSample> in;
    for (int i = 1; i <= 20; ++i) in.push_back(WheelSample{i * 0.02, 0.5 + 0.01 * i, -0.25 + 1e-4 * i});
    const std::string path = cv::tempfile(".csv");
    writeWheelCsv(path, in);
    const std::vector<WheelSample> out = readWheelCsv(path);
    ASSERT_EQ(out.size(), in.size());
    for (size_t i = 0; i < in.size(); ++i) {
        EXPECT_NEAR(out[i].t, in[i].t, 1e-9);  // integer nanoseconds
        EXPECT_NEAR(out[i].left, in[i].left, 1e-9);
        EXPECT_NEAR(out[i].right, in[i].right, 1e-9);
    }
    std::ifstream f(path);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header, "#timestamp [ns],v_left [m s^-1],v_right [m s^-1]");
}

TEST(Omnidata_Wheels, sequenceFindsTheWheelFile) {
    const std::string dir = cv::tempfile("_wseq");
    cv::utils::fs::createDirectories(dir);
    SequenceWriter w(dir);
    const Trajectory poses = Flight(SceneType::INDOOR).sample(30);
    for (int i = 1; i <= 3; ++i) w.addFrame(i, poses[i].t, poses[i]);
    w.finish();
    EXPECT_EQ(OmniSequence::open(dir).wheelCsv, "");
    cv::utils::fs::createDirectories(w.path("wheels0"));
    writeWheelCsv(w.path("wheels0/data.csv"), {WheelSample{0.02, 1, 1}});
    EXPECT_EQ(OmniSequence::open(dir).wheelCsv, w.path("wheels0/data.csv"));
}

TEST(Omnidata_Wheels, malformedFilesNameFileLineAndEntry) {
    const std::string head = "#timestamp [ns],v_left [m s^-1],v_right [m s^-1]\n";
    const std::string twoColumns = writeText(head + "20000000,1.0,1.0\n40000000,1.0\n");
    EXPECT_NE(errorOf([&] { readWheelCsv(twoColumns); }).find(twoColumns + ":3: expected 3 columns"), std::string::npos);
    const std::string word = writeText(head + "20000000,fast,1.0\n");
    EXPECT_NE(errorOf([&] { readWheelCsv(word); }).find(":2: column 2 'fast' is not a finite number"), std::string::npos);
    const std::string nan = writeText(head + "20000000,nan,1.0\n");
    EXPECT_NE(errorOf([&] { readWheelCsv(nan); }).find("column 2 'nan'"), std::string::npos);
    const std::string back = writeText(head + "40000000,1,1\n20000000,1,1\n");
    EXPECT_NE(errorOf([&] { readWheelCsv(back); }).find(":3: timestamp 20000000 ns does not increase"), std::string::npos);
    const std::string empty = writeText(head);
    EXPECT_NE(errorOf([&] { readWheelCsv(empty); }).find("no wheel samples"), std::string::npos);
    EXPECT_NE(errorOf([&] { readWheelCsv("/nonexistent/wheels.csv"); }).find("cannot open"), std::string::npos);
    EXPECT_THROW(writeWheelCsv("/nonexistent/dir/wheels.csv", {}), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
