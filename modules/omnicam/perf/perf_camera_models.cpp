// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Speed of project/unproject of the omni models (10^4 points per cycle); rendering is in omnisim.
#include "perf_precomp.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

typedef perf::TestBaseWithParam<std::string> Omnicam_CameraName;

Ptr<CameraModel> makeCamera(const std::string& name) {
    const HyperbolicCamera mirror;
    if (name == "hyperbolic") return mirror.clone();
    if (name == "unified") return makePtr<UnifiedCamera>(1.1, 300.0, 300.0, 239.5, 239.5, Size(480, 480));
    const double rim = mirror.rimImageRadius();
    return makePtr<PolynomialCamera>(
        PolynomialCamera::fitToModel(mirror, mirror.params().center, Vec2d(mirror.params().selfRadius + 1, rim - 1)));
}

PERF_TEST_P(Omnicam_CameraName, unproject_project, testing::Values("hyperbolic", "polynomial", "unified")) {
    const Ptr<CameraModel> cam = makeCamera(GetParam());
    std::vector<Point2d> pixels;
    RNG rng(1);
    while (pixels.size() < 10000) {
        const Vec2d xy = rv::uniformVec(rng, Vec2d(0, 0), Vec2d(479, 479));
        const Point2d p(xy[0], xy[1]);
        if (cam->isValidPixel(p)) pixels.push_back(p);
    }
    double checksum = 0;
    TEST_CYCLE() {
        for (const Point2d& p : pixels) {
            Vec3d b;
            Point2d q;
            cam->unproject(p, b);
            cam->project(b, q);
            checksum += q.x;
        }
    }
    EXPECT_GT(checksum, 0);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
