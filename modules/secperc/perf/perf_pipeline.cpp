// Speed of the per-frame pipeline steps on a rendered 640x480 tabletop frame, and of geometric reasoning.
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

RgbdFrame renderedFrame(const std::string& scene) {
    TabletopScene s = makeTabletopScene(scene);
    RenderView view = RenderView::lookAt(cv::Vec3d(0.05, -0.85, 0.75), cv::Vec3d(0, 0.02, 0.05));
    RenderedFrame r = renderFrame(s.primitives(), view, DepthNoise(), 9);
    RgbdFrame f;
    f.points = depthToPoints(r.depth, view.camera);
    f.colour = r.colour;
    return f;
}

typedef perf::TestBaseWithParam<std::string> Secperc_Scene;

PERF_TEST_P(Secperc_Scene, support_plane, testing::Values("scene1", "scene2")) {
    RgbdFrame f = renderedFrame(GetParam());
    SupportPlane p;
    TEST_CYCLE() p = fitSupportPlane(f.points);
    ASSERT_GT(p.inliers, 0);
    SANITY_CHECK_NOTHING();
}

PERF_TEST_P(Secperc_Scene, segmentation, testing::Values("scene1", "scene2")) {
    RgbdFrame f = renderedFrame(GetParam());
    SupportPlane p = fitSupportPlane(f.points);
    cv::Mat labels;
    TEST_CYCLE() labels = segmentObjects(f.points, f.colour, p.mask);
    SANITY_CHECK_NOTHING();
}

PERF_TEST_P(Secperc_Scene, whole_frame, testing::Values("scene1", "scene2")) {
    RgbdFrame f = renderedFrame(GetParam());
    SecPerception perception;
    TEST_CYCLE() perception.process(f);
    SANITY_CHECK_NOTHING();
}

PERF_TEST_P(Secperc_Scene, reasoning_pair, testing::Values("two_boxes", "stacked")) {
    TabletopScene s = makeTabletopScene(GetParam());
    std::vector<cv::Vec3f> a, b;
    for (const cv::Vec3d& p : s.objects[1].solid.surfaceSamples(3000)) a.push_back(cv::Vec3f(p));
    for (const cv::Vec3d& p : s.objects[2].solid.surfaceSamples(3000)) b.push_back(cv::Vec3f(p));
    DirectionSet d;
    TEST_CYCLE() d = reasonDirections(a, b);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
