// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed of rendering a small frame of the indoor scene through the exact mirror.
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

typedef perf::TestBaseWithParam<int> Omnisim_ImageSide;

PERF_TEST_P(Omnisim_ImageSide, render_indoor_frame, testing::Values(160)) {
    HyperbolicMirrorParams p = HyperbolicMirrorParams::standard();
    const int side = GetParam();
    p.focal *= side / 480.0;
    p.selfRadius *= side / 480.0;
    p.center = Point2d((side - 1) / 2.0, (side - 1) / 2.0);
    p.size = Size(side, side);
    const OmniRenderer renderer{HyperbolicCamera(p)};
    const SyntheticScene scene = SyntheticScene::create(SceneType::INDOOR, 0);
    const FlightState st = Flight(SceneType::INDOOR).state(10.0);
    Mat image(p.size, CV_8UC1);  // declared outputs must be allocated (OpenCV's perf framework refuses empty ones)
    declare.out(image);
    TEST_CYCLE() renderer.render(scene, StampedPose::fromRotation(10.0, st.position, st.R), image);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
