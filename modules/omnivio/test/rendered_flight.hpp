// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Short rendered flights for the end-to-end tests of OmniVisualOdometry (clean and degraded data), the options
// for their small images and the loop that feeds a flight to the odometry. Also used by
// bench/omnivo_degraded_bench.cpp (no test framework here).
#ifndef OPENCV_OMNIVIO_TEST_RENDERED_FLIGHT_HPP
#define OPENCV_OMNIVIO_TEST_RENDERED_FLIGHT_HPP

#include "opencv2/omnisim.hpp"
#include "opencv2/omnivio.hpp"
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace cv {
namespace omnivio {
namespace test_support {
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;

/** The random seeds of a rendered flight: the scene's layout and textures, the image noise of frame i
    (imageBase + i), the IMU noise. */
struct RenderSeeds {
    uint64 scene = 0;
    uint64 imageBase = 1;
    uint64 imu = 3;
};

/** A short rendered flight: frames at 30 Hz, the camera pose of each, and the 200 Hz IMU. */
struct RenderedFlight {
    HyperbolicCamera camera;
    Mat mask;
    std::vector<Mat> images;
    Trajectory truth;
    std::vector<ImuSample> imu;

    /** frames at 30 Hz from t = 0; flight: the scene's (e.g. with Flight::addYawTurn), else its default. */
    RenderedFlight(SceneType sceneType, int frames, int size, const std::string& imuPreset = "good",
                   const Flight* flightOverride = nullptr, const RenderSeeds& seeds = RenderSeeds())
        : camera(HyperbolicMirrorParams::standardForSize(size)) {
        RenderOptions ro;
        ro.supersample = 1;
        const OmniRenderer renderer(camera, ro);
        mask = renderer.mask();
        const SyntheticScene scene = SyntheticScene::create(sceneType, seeds.scene);
        const Flight flight = flightOverride ? *flightOverride : Flight(sceneType);
        Matx33d R_BC;
        Vec3d t_BC;
        Flight::cameraToBody(R_BC, t_BC);
        images.resize(frames);
        truth.resize(frames);
        parallel_for_(cv::Range(0, frames), [&](const cv::Range& r) {
            for (int i = r.start; i < r.end; ++i) {
                const FlightState st = flight.state(i / 30.0);
                truth[i] = StampedPose::fromRotation(st.t, st.position + st.R * t_BC, st.R * R_BC);
                renderer.render(scene, truth[i], images[i], nullptr, seeds.imageBase + (uint64)i);
            }
        });
        for (const ImuSample& s : synthesizeImu(flight, 200, ImuNoise::preset(imuPreset), seeds.imu))
            if (s.t <= truth.back().t + 1e-9) imu.push_back(s);
    }
};

/** True if the pose's time, position and orientation are all finite (the degraded-data goal: no NaN or Inf). */
inline bool finitePose(const StampedPose& p) {
    return std::isfinite(p.t) && std::isfinite(cv::norm(p.position)) &&
           std::isfinite(p.orientation.w + p.orientation.x + p.orientation.y + p.orientation.z);
}

inline OmniVoOptions smallImageOptions(bool imu = false) {
    OmniVoOptions o;
    o.tracker.maxFeatures = 120;
    o.tracker.minDistance = 8;
    o.tracker.lkWindow = Size(15, 15);
    o.tracker.borderMargin = 5;
    o.useImu = imu;
    Flight::cameraToBody(o.ekf.R_BC, o.ekf.t_BC);
    return o;
}

/** Runs the VO over the flight (optionally modifying frames) and collects the estimated trajectory. */
inline Trajectory run(OmniVisualOdometry& vo, const RenderedFlight& f, std::vector<VoFrameResult>* results = nullptr,
                      const std::function<Mat(int, const Mat&)>& edit = nullptr, const std::vector<int>& skip = {}) {
    Trajectory est;
    size_t k = 0;
    for (int i = 0; i < (int)f.images.size(); ++i) {
        for (; k < f.imu.size() && f.imu[k].t <= f.truth[i].t; ++k) vo.feedImu(f.imu[k].t, f.imu[k].gyro, f.imu[k].acc);
        if (std::find(skip.begin(), skip.end(), i) != skip.end()) continue;
        const VoFrameResult& r = vo.feedImage(f.truth[i].t, edit ? edit(i, f.images[i]) : f.images[i]);
        for (const StampedPose& p : r.backfill)
            if (est.empty() || p.t > est.back().t) est.push_back(p);
        if (r.poseValid && (est.empty() || r.pose.t > est.back().t)) est.push_back(r.pose);
        if (results) results->push_back(r);
    }
    return est;
}

}  // namespace test_support
}  // namespace omnivio
}  // namespace cv

#endif
