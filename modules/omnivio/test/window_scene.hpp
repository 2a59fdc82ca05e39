// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Synthetic windows for the WindowEstimator tests and perf test: random points around a camera path and their
// noisy observations through a camera model, as WindowFeatures anchored in the first frame.
#ifndef OPENCV_OMNIVIO_TEST_WINDOW_SCENE_HPP
#define OPENCV_OMNIVIO_TEST_WINDOW_SCENE_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include "opencv2/omnivio/window_estimator.hpp"
#include <cmath>
#include <vector>

namespace opencv_test {
namespace omnivo_scene {

/** Points 2-12 m from frames[0] (azimuth uniform, elevation -0.5..0.3 rad), each seen in every frame through
    `camera` with Gaussian pixel noise (the anchor observation noise-free unless noisyAnchor); points that leave
    the valid image in some frame are drawn again. Features get the exact inverse depth; `points` (if given)
    receives the 3-D points. */
inline std::vector<cv::omnivio::WindowFeature> observedPoints(const cv::omnicam::CameraModel& camera,
                                                              const std::vector<cv::omnivio::WindowFrame>& frames,
                                                              int nPoints, double pixelNoise, cv::RNG& rng,
                                                              bool noisyAnchor = true,
                                                              std::vector<cv::Vec3d>* points = nullptr) {
    std::vector<cv::omnivio::WindowFeature> features;
    const int nFrames = (int)frames.size();
    while ((int)features.size() < nPoints) {
        const double az = rng.uniform(0.0, 2 * CV_PI), el = rng.uniform(-0.5, 0.3), d = rng.uniform(2.0, 12.0);
        const cv::Vec3d X =
            frames[0].c + d * cv::Vec3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        cv::omnivio::WindowFeature f;
        f.id = (int64)features.size();
        bool ok = true;
        for (int i = 0; i < nFrames && ok; ++i) {
            cv::Point2d uv;
            ok = camera.project(frames[i].R.t() * (X - frames[i].c), uv) && camera.isValidPixel(uv);
            const double noise = (i > 0 || noisyAnchor) ? pixelNoise : 0.0;
            uv.x += rng.gaussian(noise);
            uv.y += rng.gaussian(noise);
            cv::Vec3d b;
            ok = ok && camera.unproject(uv, b);
            f.obs[i].frame = i;
            f.obs[i].pixel = cv::Point2f((float)uv.x, (float)uv.y);
            f.obs[i].bearing = b;
        }
        if (!ok) continue;
        f.count = nFrames;
        f.inverseDepth = 1.0 / cv::norm(X - frames[0].c);
        if (points) points->push_back(X);
        features.push_back(f);
    }
    return features;
}

}  // namespace omnivio_scene
}  // namespace opencv_test

#endif
