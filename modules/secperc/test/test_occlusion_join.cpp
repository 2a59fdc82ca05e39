// Segments seen on both sides of an occluder in front of them, on rendered analytic scenes.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

Primitive box(const cv::Vec3d& centre, const cv::Vec3d& half) {
    Primitive p;
    p.shape = SHAPE_BOX;
    p.centre = centre;
    p.size = half;
    return p;
}

/** A vertical capsule (the gripper) of radius 2 cm, 10 cm long, standing on the table at (x, y). */
Primitive gripper(double x, double y) {
    Primitive p;
    p.shape = SHAPE_CAPSULE;
    p.size = cv::Vec3d(0.02, 0, 0.04);
    p.centre = cv::Vec3d(x, y, 0.07);
    return p;
}

/** Exact depth (no noise) of @p prims seen from 1 m in front of the origin; the labels are the renderer's (1 +
    primitive index), the occluder the pixels of primitive @p occluderIndex, which are no segment. */
struct Scene {
    cv::Mat labels, points, occluder;
    Scene(const std::vector<Primitive>& prims, int occluderIndex) {
        RenderView view = RenderView::lookAt(cv::Vec3d(0, -1.0, 0.3), cv::Vec3d(0, 0, 0.05));
        DepthNoise exact;
        exact.enabled = false;
        RenderedFrame r = renderFrame(prims, view, exact, 1);
        labels = r.labels.clone();
        points = depthToPoints(r.depth, view.camera);
        occluder = labels == 1 + occluderIndex;
        labels.setTo(0, occluder);
    }
    /** Relabels the pixels of @p label right of the occluder's mean column as @p newLabel (the cut piece). */
    void cutRightOfOccluder(int label, int newLabel) {
        double sum = 0;
        int n = 0;
        for (int v = 0; v < occluder.rows; ++v)
            for (int u = 0; u < occluder.cols; ++u)
                if (occluder.at<uchar>(v, u)) sum += u, ++n;
        ASSERT_GT(n, 100);
        const double mid = sum / n;
        for (int v = 0; v < labels.rows; ++v)
            for (int u = (int)mid; u < labels.cols; ++u)
                if (labels.at<int>(v, u) == label) labels.at<int>(v, u) = newLabel;
    }
};

TEST(Secperc_OcclusionJoin, one_box_cut_by_a_capsule_in_front_is_paired) {
    // a 16 cm wide box; the gripper 1 cm in front of its front face (y = -0.04) hides a 4 cm band of it
    Scene s({box(cv::Vec3d(0, 0, 0.05), cv::Vec3d(0.08, 0.04, 0.05)), gripper(0, -0.07)}, 1);
    s.cutRightOfOccluder(1, 3);
    std::vector<std::pair<int, int>> pairs = occludedNeighbours(s.labels, s.points, s.occluder);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0], std::make_pair(1, 3));
}

TEST(Secperc_OcclusionJoin, two_boxes_far_apart_in_depth_behind_a_capsule_are_not_paired) {
    // the left box ends at x = 0 at y = 0, the right one starts at x = 0 but 35 cm farther (and is taller, so
    // that image rows cross from one to the other): in the image they meet behind the gripper at x = 0
    Scene s({box(cv::Vec3d(-0.05, 0, 0.05), cv::Vec3d(0.05, 0.04, 0.05)),
             box(cv::Vec3d(0.08, 0.35, 0.1), cv::Vec3d(0.08, 0.04, 0.1)), gripper(0, -0.07)},
            2);
    // the rows really do cross from one box to the other through the gripper only: with an unlimited gap they
    // are paired, so the refusal below is the depth's
    OcclusionJoinParams unlimited;
    unlimited.maxGap = 10;
    ASSERT_EQ(occludedNeighbours(s.labels, s.points, s.occluder, unlimited).size(), 1u);
    EXPECT_TRUE(occludedNeighbours(s.labels, s.points, s.occluder).empty());
}

TEST(Secperc_OcclusionJoin, a_gap_not_covered_by_something_in_front_pairs_nothing) {
    Scene s({box(cv::Vec3d(0, 0, 0.05), cv::Vec3d(0.08, 0.04, 0.05)), gripper(0, -0.07)}, 1);
    s.cutRightOfOccluder(1, 3);
    // no occluder: the gripper's pixels as an unlabelled gap (the table seen between two objects)
    cv::Mat none = cv::Mat::zeros(s.occluder.size(), CV_8UC1);
    EXPECT_TRUE(occludedNeighbours(s.labels, s.points, none).empty());
    // an "occluder" at the surface's own depth is not in front of it: a band of the box itself
    Scene flat({box(cv::Vec3d(0, 0, 0.05), cv::Vec3d(0.08, 0.04, 0.05))}, 5);
    cv::Mat band = cv::Mat::zeros(flat.labels.size(), CV_8UC1);
    band.colRange(310, 330).setTo(255, flat.labels.colRange(310, 330) == 1);
    ASSERT_GT(cv::countNonZero(band), 100);
    flat.labels.setTo(0, band);
    flat.occluder = band;
    flat.cutRightOfOccluder(1, 3);
    EXPECT_TRUE(occludedNeighbours(flat.labels, flat.points, flat.occluder).empty());
    // (the same cut with the real gripper in front is paired: one_box_cut_by_a_capsule_in_front_is_paired)
}

TEST(Secperc_OcclusionJoin, rejects_bad_input) {
    cv::Mat labels(4, 4, CV_32S, cv::Scalar(0)), points(4, 4, CV_32FC3, cv::Scalar::all(1)),
        occluder(4, 4, CV_8UC1, cv::Scalar(0));
    EXPECT_NO_THROW(occludedNeighbours(labels, points, occluder));
    EXPECT_THROW(occludedNeighbours(cv::Mat(4, 4, CV_16U), points, occluder), cv::Exception);
    EXPECT_THROW(occludedNeighbours(labels, cv::Mat(4, 4, CV_64FC3), occluder), cv::Exception);
    EXPECT_THROW(occludedNeighbours(labels, points, cv::Mat(4, 4, CV_32S)), cv::Exception);
    EXPECT_THROW(occludedNeighbours(labels, cv::Mat(4, 5, CV_32FC3), occluder), cv::Exception);
    EXPECT_THROW(occludedNeighbours(labels, points, cv::Mat(5, 4, CV_8UC1)), cv::Exception);
    try {
        occludedNeighbours(labels, points, cv::Mat(5, 4, CV_8UC1));
    } catch (const cv::Exception& e) {
        EXPECT_NE(std::string(e.what()).find("occluder"), std::string::npos) << e.what();
    }
    OcclusionJoinParams p;
    p.minCrossings = 0;
    EXPECT_THROW(occludedNeighbours(labels, points, occluder, p), cv::Exception);
    p = OcclusionJoinParams();
    p.maxGap = 0;
    EXPECT_THROW(occludedNeighbours(labels, points, occluder, p), cv::Exception);
    p = OcclusionJoinParams();
    p.frontMargin = -1;
    EXPECT_THROW(occludedNeighbours(labels, points, occluder, p), cv::Exception);
    p = OcclusionJoinParams();
    p.maxFringe = -1;
    EXPECT_THROW(occludedNeighbours(labels, points, occluder, p), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
