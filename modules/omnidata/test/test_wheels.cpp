// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheels0/data.csv: writer and reader agree, the sequence finds the file, malformed files give errors that
// name file, line and entry.
#include "test_precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <fstream>

namespace opencv_test {
namespace {

std::string writeText(const std::string& text) {
    const std::string path = cv::tempfile("_wheels.csv");
    std::ofstream(path) << text;
    return path;
}

/** Writes text to a temporary file and expects readWheelCsv to fail with a message holding fragment. */
void expectReadFails(const std::string& text, const std::string& fragment) {
    const std::string path = writeText(text);
    EXPECT_TRUE(throwsCvErrorNaming([&] { readWheelCsv(path); }, fragment)) << text;
}

TEST(Omnidata_Wheels, writer_and_reader_agree) {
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

TEST(Omnidata_Wheels, sequence_finds_the_wheel_file) {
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

TEST(Omnidata_Wheels, malformed_files_name_file_line_and_entry) {
    const std::string head = "#timestamp [ns],v_left [m s^-1],v_right [m s^-1]\n";
    expectReadFails(head + "20000000,1.0,1.0\n40000000,1.0\n", ":3: expected 3 columns");
    expectReadFails(head + "20000000,fast,1.0\n", ":2: column 2 'fast' is not a finite number");
    expectReadFails(head + "20000000,nan,1.0\n", "column 2 'nan'");
    expectReadFails(head + "40000000,1,1\n20000000,1,1\n", ":3: timestamp 20000000 ns does not increase");
    expectReadFails(head, "no wheel samples");
    EXPECT_THROW(readWheelCsv("/nonexistent/wheels.csv"), cv::Exception);
    EXPECT_THROW(writeWheelCsv("/nonexistent/dir/wheels.csv", {}), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
