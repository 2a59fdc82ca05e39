// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// SequenceSource: IMU samples and frames in time order; an IMU that ends early or has gaps is reported.
#include "test_precomp.hpp"
#include "opencv2/omnidata/multifov_intrinsics.hpp"
#include <filesystem>

namespace opencv_test {
namespace {

/** A 6-frame sequence at 10 Hz with tiny images and an IMU at 100 Hz up to imuEnd (s), with a gap if asked. */
std::string makeSequence(double imuEnd, bool gap, bool withImu = true) {
    const std::string dir = cv::tempfile("_seq");
    std::filesystem::create_directories(dir);
    cv::omnidata::SequenceWriter w(dir);
    for (int i = 0; i < 6; ++i) {
        cv::omnieval::StampedPose p;
        p.t = 0.1 * i;
        w.addFrame(i + 1, p.t, p, cv::Mat(8, 10, CV_8U, cv::Scalar(20 * i)));
    }
    w.finish();
    cv::omnicam::PolynomialCamera cam({-100.0, 0.0, 0.002}, {}, cv::Point2d(5, 4), cv::Vec3d(1, 0, 0), cv::Size(10, 8));
    cam.fitInversePolynomial(6);
    cv::omnidata::writeMultiFovIntrinsics(w.path("info/intrinsics.txt"), cam);
    if (!withImu) return dir;
    std::vector<cv::omnidata::ImuSample> imu;
    for (int k = 0; 0.01 * k <= imuEnd + 1e-9; ++k) {
        if (gap && k > 4 && k < 21) continue;  // 0.04 -> 0.21 s
        cv::omnidata::ImuSample s;
        s.t = 0.01 * k;
        s.acc = cv::Vec3d(0, 0, 9.81);
        imu.push_back(s);
    }
    std::filesystem::create_directories(w.path("imu0"));
    cv::omnidata::writeImuCsv(w.path("imu0/data.csv"), imu);
    return dir;
}

TEST(AppsCommon_SequenceSource, yields_time_ordered_events) {
    SequenceSource src(makeSequence(0.5, false), true);
    EXPECT_TRUE(src.warnings().empty());
    EXPECT_EQ(src.framesAfterImu(), 0u);
    SourceEvent e;
    double last = -1;
    size_t frames = 0, imu = 0, imuBeforeFrame2 = 0;
    while (src.next(e)) {
        EXPECT_GE(e.t, last);
        last = e.t;
        if (e.kind == SourceEvent::FRAME) {
            EXPECT_EQ(e.frameIndex, frames);
            if (frames == 2) imuBeforeFrame2 = imu;
            ++frames;
        } else {
            ++imu;
        }
    }
    EXPECT_EQ(frames, 6u);
    EXPECT_EQ(imu, 51u);
    EXPECT_EQ(imuBeforeFrame2, 21u);  // samples at 0.00 ... 0.20 s, the one at the frame's time included
    EXPECT_FALSE(src.image(3).empty());
    src.rewind();
    ASSERT_TRUE(src.next(e));
    EXPECT_EQ(e.kind, SourceEvent::IMU);
}

TEST(AppsCommon_SequenceSource, reports_imu_ending_early_and_gaps) {
    SequenceSource src(makeSequence(0.25, true), true);
    EXPECT_EQ(src.framesAfterImu(), 2u);  // frames at 0.4 and 0.5 s; 0.3 s is within the 0.1 s gap tolerance
    EXPECT_NEAR(src.imuEnd(), 0.35, 1e-9);
    ASSERT_EQ(src.warnings().size(), 2u);
    EXPECT_NE(src.warnings()[0].find("ends early"), std::string::npos) << src.warnings()[0];
    EXPECT_NE(src.warnings()[1].find("gaps"), std::string::npos) << src.warnings()[1];
    SourceEvent e;
    size_t frames = 0;
    while (src.next(e)) frames += e.kind == SourceEvent::FRAME;
    EXPECT_EQ(frames, 6u);  // the frames after the IMU are still delivered
}

TEST(AppsCommon_SequenceSource, bad_sequences) {
    EXPECT_THROW(SequenceSource("/nonexistent/sequence", false), cv::Exception);
    const std::string noImu = makeSequence(0, false, false);
    EXPECT_NE(cvErrorMessage([&] { SequenceSource(noImu, true); }).find("no imu0/data.csv"), std::string::npos);
    EXPECT_NO_THROW(SequenceSource(noImu, false));
    const std::string emptyFolder = cv::tempfile("_empty");
    std::filesystem::create_directories(emptyFolder);
    EXPECT_THROW(SequenceSource(emptyFolder, false), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
