// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Per-segment evaluation (issue #17): a trajectory of two segments with different similarities is exact per
// segment and wrong as a whole; the segment file round trip and its bad files.
#include "test_precomp.hpp"
#include <fstream>

namespace opencv_test {
namespace {

Trajectory wavyFlight(int n) {
    Trajectory t;
    for (int i = 0; i < n; ++i) {
        const double s = i * 0.1;
        t.push_back(StampedPose::fromRotation(s, Vec3d(3 * std::cos(0.3 * s), 2 * std::sin(0.5 * s), 1 + 0.2 * s),
                                              Matx33d::eye()));
    }
    return t;
}

TEST(Omnieval_SegmentEval, each_segment_is_aligned_on_its_own) {
    const Trajectory gt = wavyFlight(100);
    Trajectory est;
    std::vector<SegmentLabel> labels;
    for (size_t i = 0; i < gt.size(); ++i) {
        if (i >= 40 && i < 45) continue;  // lost: no poses
        const int segment = i < 40 ? 0 : 1;
        // Segment 0 at scale 2 shifted, segment 1 at scale 0.5 rotated 90 degrees about z.
        const Vec3d p = gt[i].position;
        const Vec3d q = segment == 0 ? 2.0 * p + Vec3d(1, 2, 3) : 0.5 * Vec3d(-p[1], p[0], p[2]);
        est.push_back(StampedPose::fromRotation(gt[i].t, q, Matx33d::eye()));
        labels.push_back(SegmentLabel{gt[i].t, segment});
    }
    const std::vector<SegmentErrors> segs = evaluateSegments(gt, est, labels, Alignment::SIM3);
    ASSERT_EQ(2u, segs.size());
    EXPECT_EQ(0, segs[0].segment);
    EXPECT_EQ(40, segs[0].poses);
    EXPECT_EQ(55, segs[1].poses);
    EXPECT_NEAR(4.5, segs[1].start, 1e-12);
    EXPECT_NEAR(9.9, segs[1].end, 1e-12);
    for (const SegmentErrors& s : segs) {
        ASSERT_TRUE(s.evaluated);
        EXPECT_LT(s.errors.ate_rmse_m, 1e-9) << s.segment;
    }
    EXPECT_NEAR(0.5, segs[0].errors.transform.scale, 1e-9);
    EXPECT_NEAR(2.0, segs[1].errors.transform.scale, 1e-9);
    EXPECT_GT(evaluateTrajectory(gt, est, Alignment::SIM3).ate_rmse_m, 0.1);  // as one trajectory: wrong
}

TEST(Omnieval_SegmentEval, short_segments_are_counted_not_evaluated) {
    const Trajectory gt = wavyFlight(20);
    std::vector<SegmentLabel> labels;
    for (size_t i = 0; i < gt.size(); ++i) labels.push_back(SegmentLabel{gt[i].t, i < 18 ? 3 : 4});
    const std::vector<SegmentErrors> segs = evaluateSegments(gt, gt, labels);
    ASSERT_EQ(2u, segs.size());
    EXPECT_TRUE(segs[0].evaluated);
    EXPECT_FALSE(segs[1].evaluated);
    EXPECT_EQ(2, segs[1].poses);
}

TEST(Omnieval_SegmentEval, label_file_round_trip_and_bad_input) {
    const std::vector<SegmentLabel> labels{{0.05, -1}, {0.1, 0}, {0.2, 0}, {1.0 / 3.0, 2}};
    const std::string path = cv::tempfile("_segments.txt");
    writeSegmentLabels(path, labels);
    const std::vector<SegmentLabel> back = readSegmentLabels(path);
    ASSERT_EQ(labels.size(), back.size());
    for (size_t i = 0; i < labels.size(); ++i) {
        EXPECT_EQ(labels[i].t, back[i].t);
        EXPECT_EQ(labels[i].segment, back[i].segment);
    }
    auto badFile = [&](const char* text, const char* expected) {
        std::ofstream(path) << text;
        EXPECT_TRUE(throwsCvErrorNaming([&] { readSegmentLabels(path); }, expected)) << text;
    };
    badFile("0.1 0\n0.1 1\n", "does not increase");
    badFile("0.1 -2\n", "not an integer");
    badFile("0.1 1.5\n", "not an integer");
    badFile("0.1\n", "expected 2 columns");
    badFile("0.1 x\n", "not a finite number");
    std::remove(path.c_str());
    const Trajectory gt = wavyFlight(10);
    EXPECT_TRUE(throwsCvErrorNaming([&] { evaluateSegments(gt, gt, {}); }, "labels"));
    std::vector<SegmentLabel> shifted;
    for (const StampedPose& p : gt) shifted.push_back(SegmentLabel{p.t + 0.01, 0});
    EXPECT_TRUE(throwsCvErrorNaming([&] { evaluateSegments(gt, gt, shifted); }, "label 0"));
}

}  // namespace
}  // namespace opencv_test
