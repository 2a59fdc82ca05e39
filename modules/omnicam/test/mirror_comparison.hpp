// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// How far a calibrated polynomial model is from the exact mirror it calibrates (shared with omnisim's
// rendered-target calibration test).
#ifndef OPENCV_OMNICAM_TEST_MIRROR_COMPARISON_HPP
#define OPENCV_OMNICAM_TEST_MIRROR_COMPARISON_HPP

#include "opencv2/omnicam.hpp"
#include <algorithm>

namespace opencv_test {

/** Largest and mean reprojection difference between the calibrated model and the exact mirror. */
inline void compareWithMirror(const cv::omnicam::PolynomialCamera& cam, const cv::omnicam::HyperbolicCamera& mirror,
                              double& worst, double& mean) {
    worst = mean = 0;
    int n = 0;
    for (int y = 0; y < 480; y += 4)
        for (int x = 0; x < 480; x += 4) {
            const cv::Point2d px(x, y);
            if (!mirror.isValidPixel(px)) continue;
            cv::Vec3d b;
            mirror.unproject(px, b);
            cv::Point2d q;
            cam.project(b, q);
            worst = std::max(worst, cv::norm(q - px));
            mean += cv::norm(q - px);
            ++n;
        }
    mean /= n;
}

}  // namespace opencv_test

#endif
