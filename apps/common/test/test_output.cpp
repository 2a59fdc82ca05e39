// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Output folder rules, atomic writers, CSV tables and the evaluation files.
#include "test_precomp.hpp"
#include "robovision/cli.hpp"
#include <opencv2/imgcodecs.hpp>
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
    std::ifstream f(path);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

cv::omnieval::Trajectory line(double noise) {
    cv::omnieval::Trajectory t;
    cv::RNG rng(3);
    for (int i = 0; i < 50; ++i) {
        cv::omnieval::StampedPose p;
        p.t = 0.1 * i;
        p.position = cv::Vec3d(0.1 * i, std::sin(0.2 * i), 1) + rv::gaussianVec(rng, cv::Vec3d(noise, noise, 0));
        t.push_back(p);
    }
    return t;
}

TEST(AppsCommon_OutputFolder, folder_rules) {
    const std::string dir = cv::tempfile("_out");
    const OutputFolder out("--out", dir, false);
    EXPECT_TRUE(fs::is_directory(dir));
    out.writeText("a.txt", "hello\n");
    EXPECT_EQ(readAll(out.path("a.txt")), "hello\n");
    EXPECT_FALSE(fs::exists(rv::cli::partialPathFor(out.path("a.txt"))));
    EXPECT_THROW(OutputFolder("--out", dir, false), rv::cli::BadInput);  // not empty
    EXPECT_NO_THROW(OutputFolder("--out", dir, true));
    EXPECT_EQ(readAll(out.path("a.txt")), "hello\n");  // --force does not wipe the folder
    EXPECT_THROW(OutputFolder("--out", dir + "/sub", false, {dir}), rv::cli::BadInput);  // inside an input
    EXPECT_THROW(OutputFolder("--out", "", false), rv::cli::BadInput);
}

TEST(AppsCommon_OutputFolder, trajectory_round_trip_and_evaluation) {
    const OutputFolder out("--out", cv::tempfile("_out"), false);
    const cv::omnieval::Trajectory gt = line(0), est = line(0.01);
    out.writeTrajectory("trajectory.txt", est, "test header");
    const cv::omnieval::Trajectory back = cv::omnieval::readTrajectory(out.path("trajectory.txt"));
    ASSERT_EQ(back.size(), est.size());
    EXPECT_LT(cv::norm(back[7].position - est[7].position), 1e-9);
    EXPECT_EQ(readAll(out.path("trajectory.txt")).rfind("# test header", 0), 0u);

    const cv::omnieval::TrajectoryErrors e = writeEvaluation(out, gt, est, cv::omnieval::Alignment::SE3, "test");
    EXPECT_GT(e.ate_rmse_m, 0.003);
    EXPECT_LT(e.ate_rmse_m, 0.03);
    const std::string json = readAll(out.path("eval.json"));
    EXPECT_NE(json.find("\"label\": \"test\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"ate_rmse_m\""), std::string::npos) << json;
    const cv::Mat plot = cv::imread(out.path("trajectory.png"));
    EXPECT_FALSE(plot.empty());
    EXPECT_THROW(writeEvaluation(out, gt, cv::omnieval::Trajectory(est.begin(), est.begin() + 2),
                                 cv::omnieval::Alignment::SE3, "short"),
                 cv::Exception);
}

TEST(AppsCommon_CsvTable, columns_and_quoting) {
    CsvTable t({"a", "b"}, {"note"});
    t.addRow({1.5, std::numeric_limits<double>::quiet_NaN()}, {"x, \"y\""});
    EXPECT_EQ(t.text(), "a,b,note\n1.5,nan,\"x, \"\"y\"\"\"\n");
    EXPECT_THROW(t.addRow({1.0}, {"x"}), cv::Exception);
    EXPECT_THROW(t.addRow({1.0, 2.0}), cv::Exception);
    EXPECT_EQ(t.rows(), 1u);

    TimingCsv timing({"vo", "total"});
    timing.add(3, 0.1, {1.25, 2.5}, "dropped");
    EXPECT_EQ(timing.table().text(), "frame,t,vo_ms,total_ms,note\n3,0.1,1.25,2.5,dropped\n");
    EXPECT_THROW(timing.add(4, 0.2, {1.0}), cv::Exception);

    OdometryCsv odo;
    cv::omnieval::StampedPose p;
    p.t = 2;
    p.position = cv::Vec3d(1, 2, 3);
    odo.add(p, cv::Vec3d(0.5, 0, 0), cv::Vec3d(0.01, 0.01, 0.02), true, "tracking");
    const std::string text = odo.table().text();
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "t,px,py,pz,qx,qy,qz,qw,vx,vy,vz,sigma_px,sigma_py,sigma_pz,valid,state");
    EXPECT_NE(text.find("2,1,2,3,0,0,0,1,0.5,0,0,0.01,0.01,0.02,1,tracking"), std::string::npos) << text;
}

}  // namespace
}  // namespace opencv_test
