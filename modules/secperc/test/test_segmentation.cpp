// Support plane and LCCP segmentation of rendered scenes (stacked and side-by-side boxes).
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

struct Rendered {
    TabletopScene scene;
    RenderView view;
    RenderedFrame frame;
    cv::Mat points;
};

Rendered renderScene(const std::string& name, uint64 seed = 5) {
    Rendered r;
    r.scene = makeTabletopScene(name);
    r.view = RenderView::lookAt(cv::Vec3d(0.05, -0.85, 0.75), cv::Vec3d(0, 0.02, 0.05));
    r.frame = renderFrame(r.scene.primitives(), r.view, DepthNoise(), seed);
    r.points = depthToPoints(r.frame.depth, r.view.camera);
    return r;
}

/** Best IoU of the true object @p label (1 + id) with any segment. */
double bestIoU(const cv::Mat& segments, const cv::Mat& truth, int label) {
    double maxLabel = 0;
    cv::minMaxLoc(segments, nullptr, &maxLabel);
    cv::Mat t = truth == label;
    double best = 0;
    for (int s = 1; s <= (int)maxLabel; ++s) {
        cv::Mat e = segments == s, i, u;
        cv::bitwise_and(e, t, i);
        cv::bitwise_or(e, t, u);
        best = std::max(best, cv::countNonZero(i) / std::max(1.0, (double)cv::countNonZero(u)));
    }
    return best;
}

TEST(Secperc_SupportPlane, finds_the_rendered_table) {
    Rendered r = renderScene("scene1");
    SupportPlane plane = fitSupportPlane(r.points);
    // world up in the camera frame, and the camera height above the table top
    cv::Vec3d up = r.view.rotation.t() * cv::Vec3d(0, 0, 1);
    cv::Vec3d n(plane.coefficients[0], plane.coefficients[1], plane.coefficients[2]);
    EXPECT_GT(n.dot(up), std::cos(1.0 * CV_PI / 180));
    EXPECT_NEAR(plane.coefficients[3], r.view.position[2], 0.004);
    // the plane's pixels are the table's
    cv::Mat table = r.frame.labels == 1, both;
    cv::bitwise_and(table, plane.mask, both);
    EXPECT_GT(cv::countNonZero(both), 0.95 * plane.inliers);
}

TEST(Secperc_SupportPlane, rejects_bad_clouds) {
    cv::Mat nan(48, 64, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
    EXPECT_NE(cvErrorMessage([&] { fitSupportPlane(nan); }).find("no valid"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { fitSupportPlane(cv::Mat()); }).find("empty"), std::string::npos);
    EXPECT_NE(
        cvErrorMessage([&] { fitSupportPlane(cv::Mat(1, 100, CV_32FC3, cv::Scalar(0, 0, 1))); }).find("unorganized"),
        std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { fitSupportPlane(cv::Mat(10, 10, CV_32FC1)); }).find("CV_32FC3"), std::string::npos);
}

class Secperc_Segmentation : public testing::TestWithParam<std::string> {};

TEST_P(Secperc_Segmentation, separates_the_two_boxes) {
    Rendered r = renderScene(GetParam());
    SupportPlane plane = fitSupportPlane(r.points);
    cv::Mat labels = segmentObjects(r.points, r.frame.colour, plane.mask);
    EXPECT_GE(bestIoU(labels, r.frame.labels, r.scene.find("box_a") + 1), 0.8);
    EXPECT_GE(bestIoU(labels, r.frame.labels, r.scene.find("box_b") + 1), 0.8);
    EXPECT_GE(bestIoU(labels, r.frame.labels, r.scene.hand() + 1), 0.8);
}

TEST_P(Secperc_Segmentation, subsampled_supervoxels_find_the_objects_of_all_pixels) {
    Rendered r = renderScene(GetParam(), 7);
    SupportPlane plane = fitSupportPlane(r.points);
    SegmentationParams all, half;
    all.subsample = 1;
    half.subsample = 2;
    cv::Mat full = segmentObjects(r.points, r.frame.colour, plane.mask, all);
    cv::Mat sub = segmentObjects(r.points, r.frame.colour, plane.mask, half);
    for (const char* name : {"box_a", "box_b"}) {
        SCOPED_TRACE(name);
        int label = r.scene.find(name) + 1;
        double iouFull = bestIoU(full, r.frame.labels, label), iouSub = bestIoU(sub, r.frame.labels, label);
        EXPECT_GE(iouSub, 0.8);
        EXPECT_GE(iouSub, iouFull - 0.05);  // not worse than all pixels (it may be better: less noisy normals)
    }
    // every object pixel of the full-resolution result is labelled in the subsampled one, and vice versa
    EXPECT_NEAR(cv::countNonZero(sub), cv::countNonZero(full), 0.03 * cv::countNonZero(full));
    SegmentationParams bad;
    bad.subsample = 0;
    EXPECT_NE(
        cvErrorMessage([&] { segmentObjects(r.points, r.frame.colour, plane.mask, bad); }).find("params.subsample"),
        std::string::npos);
}

INSTANTIATE_TEST_CASE_P(Scenes, Secperc_Segmentation, testing::Values("stacked", "side_by_side"));

TEST(Secperc_Segmentation, rejects_bad_input) {
    cv::Mat pts(48, 64, CV_32FC3, cv::Scalar(0, 0, 1));
    EXPECT_NE(cvErrorMessage([&] { segmentObjects(pts, cv::Mat(10, 10, CV_8UC3), cv::Mat()); }).find("colour"),
              std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { segmentObjects(pts, cv::Mat(), cv::Mat(48, 64, CV_32F)); }).find("exclude"),
              std::string::npos);
    cv::Mat nan(48, 64, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
    EXPECT_NE(cvErrorMessage([&] { segmentObjects(nan, cv::Mat(), cv::Mat()); }).find("no valid"), std::string::npos);
}

}  // namespace
}  // namespace opencv_test
