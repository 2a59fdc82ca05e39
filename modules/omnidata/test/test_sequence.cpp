// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The Multi-FoV sequence layout: writer and reader agree; malformed folders give clear errors.
#include "test_precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <cstdio>
#include <fstream>

namespace opencv_test {
namespace {

namespace fs = cv::utils::fs;

std::string freshFolder(const std::string& name) {
    const std::string dir = cv::tempfile(name.c_str());
    fs::createDirectories(dir);
    return dir;
}

TEST(Omnidata_Sequence, writerAndReaderAgree) {
    const std::string dir = freshFolder("_seq");
    SequenceWriter w(dir);
    const Trajectory poses = Flight(SceneType::INDOOR).sample(30);
    Mat depth(8, 10, CV_32F, Scalar(2.5f));
    for (int i = 0; i < 5; ++i) {
        if (i == 2) continue;  // a dropped frame
        Mat img(8, 10, CV_8U, Scalar(10 * i));
        w.addFrame(i, poses[i].t, poses[i], img, i == 0 ? depth : Mat());
    }
    w.finish();
    PolynomialCamera cam({-100.0, 0.0, 0.002}, {}, Point2d(5, 4), Vec3d(1, 0, 0), Size(10, 8));
    cam.fitInversePolynomial(6);
    cam.writeOCamCalib(w.path("info/intrinsics.txt"));

    const OmniSequence seq = OmniSequence::open(dir);
    ASSERT_EQ(seq.frames.size(), 4u);
    EXPECT_EQ(seq.frames[2].id, 3);
    ASSERT_FALSE(seq.camera.empty());
    EXPECT_EQ(seq.camera->imageSize(), Size(10, 8));
    for (size_t k = 0; k < seq.frames.size(); ++k) {
        const SequenceFrame& f = seq.frames[k];
        ASSERT_TRUE(f.hasPose);
        EXPECT_NEAR(f.t, poses[f.id].t, 1e-6);
        EXPECT_LT(norm(f.pose.position - poses[f.id].position), 1e-9);
        EXPECT_EQ(seq.image(k).at<uchar>(3, 3), 10 * f.id);
    }
    EXPECT_TRUE(fs::exists(w.path("data/depth/img0000_0.depth")));
    const Trajectory stamped = readTrajectory(w.path("stamped_groundtruth.txt"));
    ASSERT_EQ(stamped.size(), 4u);
    EXPECT_LT(norm(stamped[3].position - poses[4].position), 1e-9);
    EXPECT_THROW(seq.image(10), cv::Exception);
    fs::remove_all(dir);
}

TEST(Omnidata_Sequence, bundledRenderedSequenceMatchesItsFlight) {
    // data/omnivo/office_eight_tiny: omni_sim --scene office_eight --frames 12 --size 240 --seed 1
    const std::string images = cvtest::findDataFile("omnivo/office_eight_tiny/info/images.txt");
    const OmniSequence seq = OmniSequence::open(images.substr(0, images.size() - std::string("/info/images.txt").size()));
    ASSERT_EQ(seq.frames.size(), 12u);
    ASSERT_FALSE(seq.camera.empty());
    ASSERT_FALSE(seq.mask.empty());
    EXPECT_FALSE(seq.imuCsv.empty());
    EXPECT_EQ(seq.camera->imageSize(), Size(240, 240));
    const Flight flight(SceneType::OFFICE_EIGHT);
    Matx33d R_BC;
    Vec3d t_BC;
    Flight::cameraToBody(R_BC, t_BC);
    for (size_t i = 0; i < seq.frames.size(); ++i) {
        const SequenceFrame& f = seq.frames[i];
        EXPECT_NEAR(f.t, i / 30.0, 1e-6);
        const FlightState st = flight.state(f.t);
        EXPECT_LT(norm(f.pose.position - (st.position + st.R * t_BC)), 1e-7);  // 12 digits in the file
        const Mat img = seq.image(i);
        ASSERT_EQ(img.size(), Size(240, 240));
        Scalar mean, stddev;
        meanStdDev(img, mean, stddev, seq.mask);
        EXPECT_GT(stddev[0], 10.0);
    }
    const std::vector<ImuSample> imu = readImuCsv(seq.imuCsv);
    EXPECT_NEAR(imu.back().t, seq.frames.back().t, 1.0 / 200 + 1e-9);
    // The rig files: the "good" preset's densities at 200 Hz, and the camera where Flight puts it on the IMU.
    ASSERT_FALSE(seq.imuYaml.empty());
    ASSERT_FALSE(seq.cameraYaml.empty());
    const SensorYaml imuYaml = readSensorYaml(seq.imuYaml), cam = readSensorYaml(seq.cameraYaml);
    EXPECT_EQ(200.0, imuYaml.rateHz);
    EXPECT_DOUBLE_EQ(ImuNoise::preset("good").accNoise, imuYaml.noise.accNoise);
    EXPECT_LT(norm(cam.R_BS - R_BC, NORM_INF), 1e-12);
    EXPECT_LT(norm(cam.t_BS - t_BC), 1e-12);
    EXPECT_EQ(Size(240, 240), cam.resolution);
}

void expectOpenFails(const std::string& dir, const std::string& file, const std::string& text, const std::string& needle) {
    std::ofstream(fs::join(dir, file)) << text;
    try {
        OmniSequence::open(dir);
        ADD_FAILURE() << "accepted " << file << ": " << text;
    } catch (const cv::Exception& e) {
        EXPECT_NE(e.err.find(needle), std::string::npos) << e.err;
    }
}

TEST(Omnidata_Sequence, malformedFoldersGiveClearErrors) {
    EXPECT_THROW(OmniSequence::open("/nonexistent/sequence"), cv::Exception);
    const std::string dir = freshFolder("_badseq");
    EXPECT_THROW(OmniSequence::open(dir), cv::Exception);  // no info/ files
    fs::createDirectories(fs::join(dir, "info"));
    const std::string gt = "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n";
    std::ofstream(fs::join(dir, "info/groundtruth.txt")) << gt;
    expectOpenFails(dir, "info/images.txt", "0 0.0\n", "images.txt:1");                          // 2 columns
    expectOpenFails(dir, "info/images.txt", "0 0.0 img/a.png\n1 abc img/b.png\n", "images.txt:2");  // not a number
    expectOpenFails(dir, "info/images.txt", "0 0.0 img/a.png\n0 0.1 img/b.png\n", "duplicate id");
    expectOpenFails(dir, "info/images.txt", "0 0.2 img/a.png\n1 0.1 img/b.png\n", "does not increase");
    expectOpenFails(dir, "info/images.txt", "-1 0.2 img/a.png\n", "id");
    std::ofstream(fs::join(dir, "info/images.txt")) << "0 0.0 img/img0000_0.png\n1 0.1 img/img0001_0.png\n";
    expectOpenFails(dir, "info/groundtruth.txt", "0 0 0 0 0 0 1\n", "groundtruth.txt:1");          // 7 columns
    expectOpenFails(dir, "info/groundtruth.txt", "0 0 0 0 0 0 0 0\n", "quaternion");
    std::ofstream(fs::join(dir, "info/groundtruth.txt")) << gt;
    expectOpenFails(dir, "info/intrinsics.txt", "3 1 2\n", "intrinsics.txt");
    std::remove(fs::join(dir, "info/intrinsics.txt").c_str());
    const OmniSequence ok = OmniSequence::open(dir);
    ASSERT_EQ(ok.frames.size(), 2u);
    EXPECT_THROW(ok.image(0), cv::Exception);  // listed image missing: clear error on access
    fs::remove_all(dir);
}

}  // namespace
}  // namespace opencv_test
