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

}  // namespace
}  // namespace opencv_test
