// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The Multi-FoV sequence layout: writer and reader agree; files in the real layout (ids from 1, the plain
// intrinsics.txt, text depth maps) are read; omni_sim's older layout is read with a note; malformed folders give
// clear errors.
#include "test_precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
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

TEST(Omnidata_Sequence, writer_and_reader_agree) {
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
        EXPECT_LT(cv::norm(f.pose.position - poses[f.id].position), 1e-9);
        EXPECT_EQ(seq.image(k).at<uchar>(3, 3), 10 * f.id);
    }
    EXPECT_TRUE(fs::exists(w.path("data/depth/img0000_0.depth")));
    const Trajectory stamped = readTrajectory(w.path("stamped_groundtruth.txt"));
    ASSERT_EQ(stamped.size(), 4u);
    EXPECT_LT(cv::norm(stamped[3].position - poses[4].position), 1e-9);
    EXPECT_THROW(seq.image(10), cv::Exception);
    fs::remove_all(dir);
}

TEST(Omnidata_Sequence, bundled_rendered_sequence_matches_its_flight) {
    // data/omnivo/office_eight_tiny: omni_sim --scene office_eight --frames 12 --size 240 --seed 1
    const std::string images = cvtest::findDataFile("omnivo/office_eight_tiny/info/images.txt");
    const OmniSequence seq =
        OmniSequence::open(images.substr(0, images.size() - std::string("/info/images.txt").size()));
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
        EXPECT_LT(cv::norm(f.pose.position - (st.position + st.R * t_BC)), 1e-7);  // 12 digits in the file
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
    EXPECT_LT(cv::norm(cam.R_BS - R_BC, NORM_INF), 1e-12);
    EXPECT_LT(cv::norm(cam.t_BS - t_BC), 1e-12);
    EXPECT_EQ(Size(240, 240), cam.resolution);
}

void expectOpenFails(const std::string& dir, const std::string& file, const std::string& text,
                     const std::string& needle) {
    std::ofstream(fs::join(dir, file)) << text;
    EXPECT_TRUE(throwsCvErrorNaming([&] { OmniSequence::open(dir); }, needle)) << file << ": " << text;
}

TEST(Omnidata_Sequence, malformed_folders_give_clear_errors) {
    EXPECT_THROW(OmniSequence::open("/nonexistent/sequence"), cv::Exception);
    const std::string dir = freshFolder("_badseq");
    EXPECT_THROW(OmniSequence::open(dir), cv::Exception);  // no info/ files
    fs::createDirectories(fs::join(dir, "info"));
    const std::string gt = "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n";
    std::ofstream(fs::join(dir, "info/groundtruth.txt")) << gt;
    expectOpenFails(dir, "info/images.txt", "0 0.0\n", "images.txt:1");                             // 2 columns
    expectOpenFails(dir, "info/images.txt", "0 0.0 img/a.png\n1 abc img/b.png\n", "images.txt:2");  // not a number
    expectOpenFails(dir, "info/images.txt", "0 0.0 img/a.png\n0 0.1 img/b.png\n", "duplicate id");
    expectOpenFails(dir, "info/images.txt", "0 0.2 img/a.png\n1 0.1 img/b.png\n", "does not increase");
    expectOpenFails(dir, "info/images.txt", "-1 0.2 img/a.png\n", "id");
    std::ofstream(fs::join(dir, "info/images.txt")) << "0 0.0 img/img0000_0.png\n1 0.1 img/img0001_0.png\n";
    expectOpenFails(dir, "info/groundtruth.txt", "0 0 0 0 0 0 1\n", "groundtruth.txt:1");  // 7 columns
    expectOpenFails(dir, "info/groundtruth.txt", "0 0 0 0 0 0 0 0\n", "quaternion");
    std::ofstream(fs::join(dir, "info/groundtruth.txt")) << gt;
    expectOpenFails(dir, "info/intrinsics.txt", "3 1 2\n", "intrinsics.txt");
    std::remove(fs::join(dir, "info/intrinsics.txt").c_str());
    const OmniSequence ok = OmniSequence::open(dir);
    ASSERT_EQ(ok.frames.size(), 2u);
    EXPECT_THROW(ok.image(0), cv::Exception);  // listed image missing: clear error on access
    fs::remove_all(dir);
}

/** Writes text to dir/relative, creating the folder. */
void writeFile(const std::string& dir, const std::string& relative, const std::string& text) {
    const std::string path = fs::join(dir, relative);
    fs::createDirectories(path.substr(0, path.rfind('/')));
    std::ofstream(path) << text;
}

TEST(Omnidata_Sequence, real_multi_fov_layout_is_read) {
    // A download as mdso's MultiFovReader reads it, written here by hand: no info/images.txt, ids from 1,
    // intrinsics "width height / a0..a4 / cx cy", a depth map as H lines of W numbers.
    const std::string dir = freshFolder("_mfov");
    writeFile(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0 0\n4.5 3.5\n");
    writeFile(dir, "info/groundtruth.txt",
              "1 0 0 0 0 0 0 1\n2 0.5 0 0 0 0 0 1\n3 1 0.25 0 0 0 0.7071067811865476 0.7071067811865476\n");
    fs::createDirectories(fs::join(dir, "data/img"));
    for (int id = 1; id <= 3; ++id)
        ASSERT_TRUE(imwrite(fs::join(dir, format("data/img/img%04d_0.png", id)), Mat(8, 10, CV_8U, Scalar(20 * id))));
    std::string depth;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 10; ++x) depth += format("%d.25%c", y + x, x == 9 ? '\n' : ' ');
    writeFile(dir, "data/depth/img0002_0.depth", depth);

    const OmniSequence seq = OmniSequence::open(dir);
    EXPECT_EQ(seq.layoutNote, "");
    ASSERT_EQ(seq.frames.size(), 3u);
    EXPECT_EQ(seq.frames[0].id, 1);
    EXPECT_EQ(seq.image(2).at<uchar>(4, 4), 60);
    EXPECT_LT(cv::norm(seq.frames[2].pose.position - Vec3d(1, 0.25, 0)), 1e-12);
    ASSERT_FALSE(seq.camera.empty());
    EXPECT_EQ(seq.calibrationFile, fs::join(dir, "info/intrinsics.txt"));
    EXPECT_EQ(seq.camera->imageSize(), Size(10, 8));
    EXPECT_EQ(seq.camera->center(), Point2d(4.5, 3.5));  // column, row
    const std::vector<double> pol = {-100, 0, 0.002, 0, 0};
    EXPECT_EQ(seq.camera->polynomial(), pol);
    // the inverse polynomial the file lacks is fitted: unproject then project returns the pixel
    Vec3d b;
    Point2d q;
    ASSERT_TRUE(seq.camera->unproject(Point2d(7.0, 2.0), b));
    ASSERT_TRUE(seq.camera->project(b, q));
    EXPECT_LT(cv::norm(q - Point2d(7.0, 2.0)), 0.04);
    EXPECT_TRUE(seq.frames[0].depth.empty());
    const Mat d = seq.depth(1);
    ASSERT_EQ(d.size(), Size(10, 8));
    EXPECT_EQ(d.type(), CV_32F);
    EXPECT_EQ(d.at<float>(7, 9), 16.25f);
    EXPECT_THROW(seq.depth(0), cv::Exception);  // no depth map for frame 1
    fs::remove_all(dir);
}

TEST(Omnidata_Sequence, writer_writes_the_real_layout) {
    const std::string dir = freshFolder("_mfov_writer");
    SequenceWriter w(dir);
    const Trajectory poses = Flight(SceneType::INDOOR).sample(30);
    Mat depth(8, 10, CV_32F);
    randu(depth, 0.5, 20.0);
    for (int id = 1; id <= 3; ++id)
        w.addFrame(id, poses[id - 1].t, poses[id - 1], Mat(8, 10, CV_8U, Scalar(id)), id == 1 ? depth : Mat());
    w.finish();
    PolynomialCamera cam({-100.0, 0.0, 0.002, -1e-6}, {}, Point2d(5, 4), Vec3d(1, 0, 0), Size(10, 8));
    cam.fitInversePolynomial(6);
    writeMultiFovIntrinsics(w.path("info/intrinsics.txt"), cam);
    EXPECT_TRUE(isMultiFovIntrinsics(w.path("info/intrinsics.txt")));
    EXPECT_TRUE(fs::exists(w.path("data/img/img0001_0.png")));

    const OmniSequence seq = OmniSequence::open(dir);
    EXPECT_EQ(seq.layoutNote, "");
    ASSERT_EQ(seq.frames.size(), 3u);
    EXPECT_EQ(seq.frames.front().id, 1);
    const std::vector<double> padded = {-100.0, 0.0, 0.002, -1e-6, 0.0};
    EXPECT_EQ(seq.camera->polynomial(), padded);  // 17 digits: the coefficients come back exactly
    EXPECT_EQ(seq.camera->center(), cam.center());
    const Mat back = seq.depth(0);
    EXPECT_LT(cvtest::norm(back, depth, NORM_INF), 1e-4);  // written with 6 significant digits
    // what the layout cannot hold is refused, naming the entry
    PolynomialCamera six({-100.0, 0.0, 0.002, 0, 0, 1e-12}, {}, Point2d(5, 4), Vec3d(1, 0, 0), Size(10, 8));
    PolynomialCamera skewed({-100.0, 0.0, 0.002}, {}, Point2d(5, 4), Vec3d(1, 0.01, 0), Size(10, 8));
    const std::string other = w.path("other.txt");
    EXPECT_TRUE(throwsCvErrorNaming([&] { writeMultiFovIntrinsics(other, six); }, "5 polynomial"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { writeMultiFovIntrinsics(other, skewed); }, "affine"));
    EXPECT_THROW(w.addFrame(-1, 0, poses[0]), cv::Exception);
    fs::remove_all(dir);
}

TEST(Omnidata_Sequence, omni_sims_old_layout_is_read_with_a_note) {
    // data/omnivo/legacy_layout_tiny: omni_sim before issue #16 (ids from 0, OCamCalib info/intrinsics.txt),
    // --scene office_eight --frames 3 --size 96 --supersample 1 --seed 1
    const std::string images = cvtest::findDataFile("omnivo/legacy_layout_tiny/info/images.txt");
    const OmniSequence seq =
        OmniSequence::open(images.substr(0, images.size() - std::string("/info/images.txt").size()));
    EXPECT_NE(seq.layoutNote.find("frame ids start at 0"), std::string::npos) << seq.layoutNote;
    EXPECT_NE(seq.layoutNote.find("OCamCalib layout"), std::string::npos) << seq.layoutNote;
    ASSERT_EQ(seq.frames.size(), 3u);
    EXPECT_EQ(seq.frames[0].id, 0);
    ASSERT_FALSE(seq.camera.empty());
    EXPECT_EQ(seq.camera->imageSize(), Size(96, 96));
    EXPECT_EQ(seq.image(2).size(), Size(96, 96));
    // without calib_results.txt the old intrinsics.txt itself is read (OCamCalib parser)
    const std::string dir = freshFolder("_legacy");
    writeFile(dir, "info/groundtruth.txt", "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n");
    std::ifstream in(fs::join(seq.folder, "info/intrinsics.txt"));
    writeFile(dir, "info/intrinsics.txt",
              std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    const OmniSequence copy = OmniSequence::open(dir);
    ASSERT_FALSE(copy.camera.empty());
    EXPECT_EQ(copy.camera->polynomial(), seq.camera->polynomial());
    EXPECT_FALSE(copy.layoutNote.empty());
    fs::remove_all(dir);
}

TEST(Omnidata_Sequence, malformed_multi_fov_files_give_clear_errors) {
    const std::string dir = freshFolder("_badmfov");
    writeFile(dir, "info/groundtruth.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n");
    expectOpenFails(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0\n4.5 3.5\n",
                    "intrinsics.txt:2");  // 4 coefficients
    expectOpenFails(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0 0\n", "3 lines");
    expectOpenFails(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0 0\n4.5 x\n", "intrinsics.txt:3");  // not a number
    expectOpenFails(dir, "info/intrinsics.txt", "10.5 8\n-100 0 0.002 0 0\n4.5 3.5\n", "size");
    expectOpenFails(dir, "info/intrinsics.txt", "10 8\n0 0 0.002 0 0\n4.5 3.5\n", "a0");
    expectOpenFails(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0 0\n40 3.5\n", "outside");
    writeFile(dir, "info/intrinsics.txt", "10 8\n-100 0 0.002 0 0\n4.5 3.5\n");
    writeFile(dir, "data/depth/img0001_0.depth", "1 2 3\n4 5\n");
    const OmniSequence seq = OmniSequence::open(dir);
    EXPECT_TRUE(throwsCvErrorNaming([&] { seq.depth(0); }, "img0001_0.depth:2"));
    writeFile(dir, "data/depth/img0001_0.depth", "1 2 3\n4 5 6\n");
    EXPECT_TRUE(throwsCvErrorNaming([&] { seq.depth(0); }, "10 x 8"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace opencv_test
