// Readers and writers: depth PNG + colour + intrinsics, PCD, PLY, the MANIAC layout; their bad inputs.
#include "test_precomp.hpp"
#include <opencv2/imgcodecs.hpp>

namespace opencv_test {
namespace {

using namespace cv::secperc;

RgbdFrame smallFrame() {
    RgbdFrame f;
    f.points.create(4, 5, CV_32FC3);
    f.colour.create(4, 5, CV_8UC3);
    f.labels.create(4, 5, CV_32SC1);
    for (int v = 0; v < 4; ++v)
        for (int u = 0; u < 5; ++u) {
            f.points.at<cv::Vec3f>(v, u) = cv::Vec3f(0.01f * u, -0.02f * v, 1.0f + 0.1f * (u + v));
            f.colour.at<cv::Vec3b>(v, u) = cv::Vec3b((uchar)(10 * u), (uchar)(20 * v), 200);
            f.labels.at<int>(v, u) = u + 10 * v;
        }
    float nan = std::numeric_limits<float>::quiet_NaN();
    f.points.at<cv::Vec3f>(2, 3) = cv::Vec3f(nan, nan, nan);
    return f;
}

void expectSameCloud(const RgbdFrame& a, const RgbdFrame& b) {
    ASSERT_EQ(a.points.size(), b.points.size());
    for (int v = 0; v < a.points.rows; ++v)
        for (int u = 0; u < a.points.cols; ++u) {
            cv::Vec3f p = a.points.at<cv::Vec3f>(v, u), q = b.points.at<cv::Vec3f>(v, u);
            if (std::isnan(p[2])) {
                EXPECT_TRUE(std::isnan(q[2]));
                continue;
            }
            EXPECT_EQ(p, q);
            EXPECT_EQ(a.colour.at<cv::Vec3b>(v, u), b.colour.at<cv::Vec3b>(v, u));
        }
}

TEST(Secperc_FrameIO, pcd_and_ply_round_trips_keep_the_organization) {
    RgbdFrame f = smallFrame();
    std::string pcd = cv::tempfile(".pcd"), ply = cv::tempfile(".ply");
    writePcd(pcd, f);
    expectSameCloud(f, readPcd(pcd));
    writePly(ply, f);
    RgbdFrame back = readPly(ply);
    expectSameCloud(f, back);
    std::remove(pcd.c_str());
    std::remove(ply.c_str());
}

TEST(Secperc_FrameIO, maniac_layout_round_trip_and_listing) {
    std::string dir = secpercTempDir("maniac");
    RgbdFrame f = smallFrame();
    writeManiacFrame(dir, 0, f);
    writeManiacFrame(dir, 3, f);
    EXPECT_EQ(listManiacFrames(dir), std::vector<int>({0, 3}));
    RgbdFrame back = readManiacFrame(dir, 3);
    expectSameCloud(f, back);
    EXPECT_EQ(cv::norm(back.labels, f.labels, cv::NORM_INF), 0.0);
    // a label matrix of the wrong size names the file
    {
        std::ofstream out(dir + "/00003_left-labels.dat");
        out << "1 2 3\n4 5 6\n";
    }
    EXPECT_NE(cvErrorMessage([&] { readManiacFrame(dir, 3); }).find("00003_left-labels.dat"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { readManiacFrame(dir, 7); }).find("00007_pc.pcd"), std::string::npos);
    std::string empty = secpercTempDir("maniac_empty");
    EXPECT_NE(cvErrorMessage([&] { listManiacFrames(empty); }).find("not a MANIAC sequence"), std::string::npos);
    cv::utils::fs::remove_all(dir);
    cv::utils::fs::remove_all(empty);
}

TEST(Secperc_FrameIO, depth_png_with_colour_and_intrinsics) {
    std::string dir = secpercTempDir("depthframe");
    PinholeCamera cam;
    cam.width = 64;
    cam.height = 48;
    cam.fx = cam.fy = 50;
    cam.cx = 31.5;
    cam.cy = 23.5;
    writeCamera(dir + "/intrinsics.yml", cam);
    cv::Mat depth(48, 64, CV_16UC1, cv::Scalar(1500)), colour(48, 64, CV_8UC3, cv::Scalar(1, 2, 3));
    cv::imwrite(dir + "/depth.png", depth);
    cv::imwrite(dir + "/colour.png", colour);
    RgbdFrame f = readDepthFrame(dir + "/depth.png", dir + "/colour.png", dir + "/intrinsics.yml");
    EXPECT_FLOAT_EQ(f.points.at<cv::Vec3f>(0, 0)[0], float((0 - 31.5) / 50 * 1.5));
    EXPECT_EQ(f.colour.at<cv::Vec3b>(5, 5), cv::Vec3b(1, 2, 3));
    // bad inputs: missing file, 8-bit depth, size mismatch, camera of another size
    EXPECT_NE(cvErrorMessage([&] { readDepthFrame(dir + "/nope.png", "", dir + "/intrinsics.yml"); }).find("nope.png"),
              std::string::npos);
    cv::imwrite(dir + "/depth8.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(9)));
    EXPECT_NE(cvErrorMessage([&] { readDepthFrame(dir + "/depth8.png", "", dir + "/intrinsics.yml"); }).find("16-bit"),
              std::string::npos);
    cv::imwrite(dir + "/colour_small.png", cv::Mat(40, 64, CV_8UC3, cv::Scalar(0)));
    EXPECT_NE(cvErrorMessage([&] {
                  readDepthFrame(dir + "/depth.png", dir + "/colour_small.png", dir + "/intrinsics.yml");
              }).find("differ in size"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { readDepthFrame(dir + "/depth.png", dir + "/colour.png"); }).find("640x480"),
              std::string::npos);
    cv::utils::fs::remove_all(dir);
}

TEST(Secperc_FrameIO, bad_clouds_are_named) {
    EXPECT_NE(cvErrorMessage([] { readPcd("/nonexistent/x.pcd"); }).find("/nonexistent/x.pcd"), std::string::npos);
    std::string bad = cv::tempfile(".pcd");
    {
        std::ofstream out(bad);
        out << "this is not a point cloud\n";
    }
    EXPECT_NE(cvErrorMessage([&] { readPcd(bad); }).find(bad), std::string::npos);
    std::remove(bad.c_str());
    RgbdFrame line;
    line.points = cv::Mat(1, 10, CV_32FC3, cv::Scalar(0, 0, 1));
    EXPECT_NE(cvErrorMessage([&] { checkOrganizedFrame(line, "input"); }).find("unorganized"), std::string::npos);
    RgbdFrame mismatch = smallFrame();
    mismatch.colour = cv::Mat(3, 5, CV_8UC3);
    EXPECT_NE(cvErrorMessage([&] { checkOrganizedFrame(mismatch, "input"); }).find("input.colour"), std::string::npos);
}

/** readCamera of @p yaml (written to a temp file): the error message, empty if it read. */
std::string cameraError(const std::string& yaml, PinholeCamera* read = nullptr) {
    const std::string file = cv::tempfile(".yml");
    std::ofstream(file, std::ios::binary) << yaml;
    std::string msg = cvErrorMessage([&] {
        const PinholeCamera c = readCamera(file);
        if (read) *read = c;
    });
    std::remove(file.c_str());
    return msg;
}

TEST(Secperc_Camera, opencv_calibration_file_with_the_matrix_tag_reads) {
    PinholeCamera c;
    ASSERT_EQ("", cameraError("%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\ncamera_matrix: !!opencv-matrix\n"
                              "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 2.6e+02, 0., 1.595e+02, 0.,\n"
                              "       2.7e+02, 1.195e+02, 0., 0., 1. ]\n",
                              &c));
    EXPECT_EQ(320, c.width);
    EXPECT_EQ(240, c.height);
    EXPECT_EQ(260.0, c.fx);
    EXPECT_EQ(270.0, c.fy);
    EXPECT_EQ(159.5, c.cx);
    EXPECT_EQ(119.5, c.cy);
    EXPECT_NE(std::string::npos, cameraError("image_width: 320\nimage_height: 240\ncamera_matrix: !!opencv-matrix\n"
                                             "   rows: 2\n   cols: 3\n   data: [1, 0, 1, 0, 1, 1]\n")
                                     .find("must be 3x3"));
}

TEST(Secperc_Camera, image_size_past_the_limit_is_refused_naming_it) {
    // the limit itself reads; one more pixel on a side, or more than kMaxPixels in all, does not
    const std::string focal = "fx: 500\nfy: 500\ncx: 100\ncy: 100\n";
    PinholeCamera c;
    EXPECT_EQ("", cameraError("width: 16384\nheight: 4096\n" + focal, &c));
    EXPECT_EQ(PinholeCamera::kMaxSide, c.width);
    std::string msg = cameraError("width: 16385\nheight: 480\n" + focal);
    EXPECT_NE(std::string::npos, msg.find("'width' (line 1) must be an integer in [1, 16384], got 16385")) << msg;
    msg = cameraError("width: 16384\nheight: 16384\n" + focal);
    EXPECT_NE(std::string::npos, msg.find("kMaxSide/kMaxPixels")) << msg;
    // 1e30 was cast to int before the check (undefined behaviour); a fraction is not a size either
    EXPECT_NE(std::string::npos, cameraError("width: 1e30\nheight: 480\n" + focal).find("got 1e30"));
    EXPECT_NE(std::string::npos, cameraError("width: 640.5\nheight: 480\n" + focal).find("got 640.5"));
    PinholeCamera big;
    big.width = big.height = 10000;
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { big.validate("cam"); }).find("cam: image size width=10000"));
}

TEST(Secperc_Camera, malformed_yaml_is_an_error_with_its_line_not_a_hang) {
    // fuzz/regressions/sec_*/opencv46_yaml_minimal.yml: cv::FileStorage of OpenCV 4.6 loops forever on it
    std::string msg = cameraError(" x: 0\n- a-\n \n");
    EXPECT_NE(std::string::npos, msg.find("line 2: not valid YAML")) << msg;
    msg = cameraError(std::string("width: 6\0", 9));
    EXPECT_NE(std::string::npos, msg.find("byte 0x00")) << msg;
    msg = cameraError("- 1\n- 2\n");
    EXPECT_NE(std::string::npos, msg.find("not a YAML map")) << msg;
    msg = cameraError("width: 640\nheight: 480\nfx: \"500\"\nfy: 500\ncx: 300\ncy: 200\n");
    EXPECT_NE(std::string::npos, msg.find("'fx' (line 3) missing or not a number")) << msg;
}

TEST(Secperc_FrameIO, maniac_label_file_errors_name_file_and_line) {
    std::string dir = secpercTempDir("maniac_labels");
    writeManiacFrame(dir, 0, smallFrame());  // 5 x 4
    const std::string labels = dir + "/00000_left-labels.dat";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"1 2 3 4 5\n1 2 3 4 5\n1 2 3 4 5\n1 2 3 4\n", "line 4 must hold 5 integers"},
        {"1 2 3 4 5\n1 2 3 4 5 6\n", "line 2 has more than 5 labels"},
        {"1 2 3 4 5\n1 2 x 4 5\n", "line 2 must hold 5 integers"},
        {"1 2 3 4 99999999999\n", "line 1 must hold 5 integers"},  // past int: not wrapped
        {"1 2 3 4 5\n", "1 label rows, the cloud has 4"},
    };
    for (const auto& c : cases) {
        std::ofstream(labels) << c.first;
        const std::string msg = cvErrorMessage([&] { readManiacFrame(dir, 0); });
        EXPECT_NE(std::string::npos, msg.find(labels + ": " + c.second)) << msg;
    }
    std::ofstream(labels) << "\n 0 1 2 3 4\r\n\t5 6 7 8 9\n\n-1 -2 -3 -4 -5\n0 0 0 0 0\n \n";
    const RgbdFrame f = readManiacFrame(dir, 0);
    EXPECT_EQ(9, f.labels.at<int>(1, 4));
    EXPECT_EQ(-3, f.labels.at<int>(2, 2));
    cv::utils::fs::remove_all(dir);
}

}  // namespace
}  // namespace opencv_test
