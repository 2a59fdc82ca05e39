// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Rendered views of a board through the exact mirror, with corners detected in the images, calibrate it as
// OCamCalib would.
#include "test_precomp.hpp"
#include "../../omnicam/test/mirror_comparison.hpp"

namespace opencv_test {
namespace {

TEST(Omnisim_CalibrationTarget, rendered_target_views_calibrate_the_mirror) {
    const HyperbolicCamera mirror;
    TargetCalibrationOptions o;
    const PolynomialCalibration c = calibrateFromRenderedTarget(mirror, o);
    EXPECT_GE(c.views, 10);
    ASSERT_EQ(c.viewRmsPx.size(), (size_t)c.views);
    EXPECT_LT(c.rmsPx, 0.3);
    double worst, mean;
    compareWithMirror(*c.camera, mirror, worst, mean);
    // Corner detection on the distorted image is biased by ~0.1 px; the radial function amplifies it
    // (measured: 15 of 16 boards found, rms 0.097 px, mean 0.67 px and max 1.27 px against the exact mirror).
    EXPECT_LT(mean, 1.0);
    EXPECT_LT(worst, 2.5);
    std::cout << "rendered-view calibration: " << c.views << " views, rms " << c.rmsPx << " px, vs exact mirror mean "
              << mean << " px, max " << worst << " px, centre " << c.camera->center() << std::endl;
    o.views = 1;
    EXPECT_THROW(calibrateFromRenderedTarget(mirror, o), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
