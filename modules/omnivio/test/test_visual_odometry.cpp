// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OmniVisualOdometry end to end on short rendered flights (small images), with and without the IMU; robustness to
// dark frames, a flip, dropped frames and IMU gaps; bounded memory; bad input; the point cloud and its PLY file.
#include "test_precomp.hpp"
#include "../src/fusion_restart_policy.hpp"
#include "rendered_flight.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <fstream>

namespace opencv_test {
namespace {
using namespace cv::omnivio::test_support;

const RenderedFlight& indoorFlight() {
    static const RenderedFlight f(SceneType::INDOOR, 240, 320);  // 8 s, 7.0 m
    return f;
}

const RenderedFlight& officeFlight() {
    static const RenderedFlight f(SceneType::OFFICE_EIGHT, 300, 480);  // 10 s
    return f;
}

TEST(Omnivio_VisualOdometry, indoor_vision_only_follows_the_flight) {
    const RenderedFlight& f = indoorFlight();
    for (MotionMethod method : {MotionMethod::INVERSE, MotionMethod::FORWARD}) {
        OmniVoOptions o = smallImageOptions();
        o.window.method = method;
        OmniVisualOdometry vo(f.camera, o, f.mask);
        std::vector<VoFrameResult> results;
        const Trajectory est = run(vo, f, &results);
        int tracking = 0;
        for (const VoFrameResult& r : results) tracking += r.state == VoState::TRACKING;
        EXPECT_GT(tracking, 200) << motionMethodName(method);
        ASSERT_GT(est.size(), 200u);
        const TrajectoryErrors e = evaluateTrajectory(f.truth, est, Alignment::SIM3);
        // Measured on these 320 x 320 images (17 Dec 2026): ATE 0.0143 m (0.20 % of the 7.01 m path) for both
        // methods, final displacement 0.024 m inverse / 0.032 m forward (0.35 / 0.46 %). The bounds are 1.5 times the
        // worse method, so a change that makes the estimator half as accurate fails here. The final displacement is
        // taken after aligning the first pose only, so it also carries the first pose's rotation error.
        EXPECT_LT(e.ate_rmse_m, 0.003 * e.path_length_m) << motionMethodName(method);
        EXPECT_LT(e.final_displacement_m, 0.007 * e.path_length_m) << motionMethodName(method);
        EXPECT_GT(vo.cloud().size(), 20) << motionMethodName(method);
        std::cout << motionMethodName(method) << ": ATE " << e.ate_rmse_m << " m, final displacement "
                  << e.final_displacement_m << " m over " << e.path_length_m << " m, " << tracking << " tracking frames"
                  << std::endl;
    }
}

TEST(Omnivio_VisualOdometry, frame_to_frame_baseline_runs) {
    const RenderedFlight& f = indoorFlight();
    OmniVoOptions o = smallImageOptions();
    o.method = VoMethod::FRAME_TO_FRAME;
    OmniVisualOdometry vo(f.camera, o, f.mask);
    const Trajectory est = run(vo, f);
    ASSERT_GT(est.size(), 200u);
    const TrajectoryErrors e = evaluateTrajectory(f.truth, est, Alignment::SIM3);
    // The baseline is weak on small images (measured: ATE 1.39 m, 19.8 % of the path); this checks that it runs and
    // stays in that range.
    EXPECT_LT(e.ate_rmse_m, 0.25 * e.path_length_m);
    std::cout << "frame-to-frame: ATE " << e.ate_rmse_m << " m over " << e.path_length_m << " m" << std::endl;
}

TEST(Omnivio_VisualOdometry, imu_fusion_gives_metric_scale) {
    const RenderedFlight& f = officeFlight();
    for (bool relative : {true, false}) {  // VO poses relative to cloned keyframes, or absolute in the segment
        OmniVoOptions o = smallImageOptions(true);
        o.relativeVisionUpdates = relative;
        OmniVisualOdometry vo(f.camera, o, f.mask);
        const Trajectory est = run(vo, f);
        ASSERT_GT(est.size(), 250u);
        const TrajectoryErrors se3 = evaluateTrajectory(f.truth, est, Alignment::SE3);
        const TrajectoryErrors sim3 = evaluateTrajectory(f.truth, est, Alignment::SIM3);
        // Metric within 10 % after 10 s on these images (no supersampling, 120 features; measured 9.3 %). The
        // relative updates start once the scale sigma is 5 % and keep the scale of the first seconds longer:
        // measured 12.6 % here (the 480 x 480 flights of the README: within 1 % either way). Final displacement
        // measured 11.1 % (relative) / 7.9 % (absolute) and ATE 3.6 % / 2.8 % of the 4.63 m path: the bounds below are
        // 1.2-1.4 times those.
        const double scaleLimit = relative ? 0.15 : 0.10;
        EXPECT_LT(std::abs(sim3.scale_error), scaleLimit) << relative;
        EXPECT_LT(se3.final_displacement_m, (relative ? 0.15 : 0.10) * se3.path_length_m) << relative;
        EXPECT_LT(se3.ate_rmse_m, 0.05 * se3.path_length_m) << relative;
        // The reported covariance is a real covariance.
        const Matx66d P = vo.poseCovariance();
        Mat eig;
        eigen(Mat(P), eig);
        EXPECT_GT(eig.at<double>(5), 0.0) << relative;
        std::cout << (relative ? "relative" : "absolute") << " VO updates: scale error " << sim3.scale_error
                  << ", final displacement " << se3.final_displacement_m << " m, ATE " << se3.ate_rmse_m << " m over "
                  << se3.path_length_m << " m" << std::endl;
    }
}

// The amortised window refinement would move keyframes the EKF has cloned: with the IMU it is not run, and the
// trajectory is the one without it, bit for bit.
TEST(Omnivio_VisualOdometry, window_refinement_is_not_run_with_the_imu) {
    const RenderedFlight& f = officeFlight();
    OmniVoOptions o = smallImageOptions(true);
    ASSERT_EQ(o.refineKeyframeInterval, 1);
    OmniVisualOdometry refining(f.camera, o, f.mask);
    o.refineKeyframeInterval = 0;
    OmniVisualOdometry plain(f.camera, o, f.mask);
    const Trajectory a = run(refining, f), b = run(plain, f);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].t, b[i].t);
        ASSERT_EQ(a[i].position, b[i].position) << i;
    }
}

TEST(Omnivio_VisualOdometry, abandons_the_fusion_of_an_imu_the_filter_is_wrong_about) {
    // The good IMU with an accelerometer bias of 0.5 m/s^2 per axis that the EKF does not expect (5 sigma).
    RenderedFlight f = officeFlight();  // shallow copy of the images
    f.imu.clear();
    ImuNoise biased = ImuNoise::preset("good");
    biased.accBias0 = Vec3d(0.5, -0.5, 0.5);
    for (const ImuSample& s : synthesizeImu(Flight(SceneType::OFFICE_EIGHT), 200, biased, 3))
        if (s.t <= f.truth.back().t + 1e-9) f.imu.push_back(s);
    OmniVoOptions o = smallImageOptions(true);
    ASSERT_EQ(o.ekf.noise.accNoise, ImuNoise::preset("good").accNoise);
    OmniVisualOdometry vo(f.camera, o, f.mask);
    std::vector<VoFrameResult> results;
    const Trajectory est = run(vo, f, &results);
    int abandoned = -1;
    for (size_t i = 0; i < results.size(); ++i)
        if (results[i].hasEvent(VoEventType::FUSION_ABANDONED)) abandoned = (int)i;
    ASSERT_GE(abandoned, 0) << "the fusion kept restarting without giving up";
    EXPECT_FALSE(vo.isFusingImu());
    EXPECT_TRUE(vo.options().useImu);  // the options stay as given
    int trackingAfter = 0;
    for (size_t i = abandoned + 1; i < results.size(); ++i) trackingAfter += results[i].state == VoState::TRACKING;
    EXPECT_GT(trackingAfter, int(results.size() - abandoned) / 2);
    // Without the fallback the dead-reckoned restarts drift by kilometres (README); vision-only stays bounded.
    const TrajectoryErrors e = evaluateTrajectory(f.truth, est, Alignment::SIM3);
    EXPECT_LT(e.ate_rmse_m, 0.5 * e.path_length_m);
}

TEST(Omnivio_VisualOdometry, survives_dark_frames_flips_and_dropped_frames) {
    const RenderedFlight& f = indoorFlight();
    OmniVisualOdometry vo(f.camera, smallImageOptions(), f.mask);
    std::vector<VoFrameResult> results;
    auto edit = [](int i, const Mat& img) -> Mat {
        if (i == 100 || i == 101) return Mat::zeros(img.size(), img.type());  // dark
        if (i == 102) return Mat(img.size(), img.type(), Scalar(200));        // blank
        if (i >= 150 && i < 152) {                                            // fast flip: 180 degrees
            Mat r;
            flip(img, r, -1);
            return r;
        }
        return img;
    };
    const Trajectory est = run(vo, f, &results, edit, {60, 61, 62, 63});  // four dropped frames
    int dark = 0, lost = 0, recovered = 0;
    for (const VoFrameResult& r : results) {
        dark += r.hasEvent(VoEventType::DARK_FRAME_SKIPPED);
        lost += r.state == VoState::LOST;
        if (r.frame > 160 && r.state == VoState::TRACKING) ++recovered;
    }
    EXPECT_EQ(3, dark);
    EXPECT_GE(lost, 1);        // the flip loses the tracks
    EXPECT_GT(recovered, 50);  // and the odometry starts again
    EXPECT_GT(est.size(), 150u);
}

TEST(Omnivio_VisualOdometry, imu_gap_and_memory_bounds) {
    const RenderedFlight& f = officeFlight();
    OmniVoOptions o = smallImageOptions(true);
    o.maxCloudPoints = 10;
    OmniVisualOdometry vo(f.camera, o, f.mask);
    // An IMU gap of 0.3 s from t = 5 s.
    RenderedFlight copy = f;
    copy.imu.erase(
        std::remove_if(copy.imu.begin(), copy.imu.end(), [](const ImuSample& s) { return s.t > 5.0 && s.t < 5.3; }),
        copy.imu.end());
    std::vector<VoFrameResult> results;
    run(vo, copy, &results);
    int gaps = 0;
    for (const VoFrameResult& r : results) gaps += r.hasEvent(VoEventType::IMU_GAP);
    EXPECT_GE(gaps, 1);
    EXPECT_GE(vo.ekf().imuGaps(), 1);
    EXPECT_LE(vo.cloud().size(), 10);  // the ring keeps its capacity
    EXPECT_GT(vo.cloud().added(), 10);
}

TEST(Omnivio_VisualOdometry, rejects_bad_input) {
    const HyperbolicCamera camera(HyperbolicMirrorParams::standardForSize(320));
    auto bad = [&](void (*edit)(OmniVoOptions&)) {
        OmniVoOptions o = smallImageOptions();
        edit(o);
        EXPECT_THROW(OmniVisualOdometry(camera, o), cv::Exception);
    };
    bad([](OmniVoOptions& o) { o.keyframeParallaxDeg = 0; });
    bad([](OmniVoOptions& o) { o.initParallaxDeg = -1; });
    bad([](OmniVoOptions& o) { o.keyframeFeatureRatio = 1.5; });
    bad([](OmniVoOptions& o) { o.triangulationParallaxDeg = std::nan(""); });
    bad([](OmniVoOptions& o) { o.initMinInliers = 5; });
    bad([](OmniVoOptions& o) { o.ransacIterations = 0; });
    bad([](OmniVoOptions& o) { o.ransacThresholdPx = 0; });
    bad([](OmniVoOptions& o) { o.minTracks = 2; });
    bad([](OmniVoOptions& o) { o.maxFrameGap = 0; });
    bad([](OmniVoOptions& o) { o.darkFrameLevel = 300; });
    bad([](OmniVoOptions& o) { o.maxCloudPoints = 0; });
    bad([](OmniVoOptions& o) { o.maxGatedUpdates = 0; });
    bad([](OmniVoOptions& o) { o.maxFusionRestarts = -1; });
    bad([](OmniVoOptions& o) { o.fusionRestartWindow = 0; });
    bad([](OmniVoOptions& o) { o.cloudParallaxDeg = 0; });
    bad([](OmniVoOptions& o) { o.visionCovarianceScale = 0; });
    bad([](OmniVoOptions& o) { o.relativeUpdateScaleSigma = 0; });
    bad([](OmniVoOptions& o) { o.imuMaxGyro = 0; });
    bad([](OmniVoOptions& o) { o.imuMaxAcc = std::nan(""); });
    bad([](OmniVoOptions& o) { o.imuGyroRange = -1; });
    bad([](OmniVoOptions& o) { o.imuAccRange = -1; });
    bad([](OmniVoOptions& o) { o.method = (VoMethod)9; });
    bad([](OmniVoOptions& o) { o.window.windowLength = 1; });
    bad([](OmniVoOptions& o) { o.tracker.maxFeatures = 0; });
    bad([](OmniVoOptions& o) {
        o.useImu = true;
        o.ekf.gravity = -1;
    });
    EXPECT_THROW(OmniVisualOdometry(camera, smallImageOptions(), Mat::zeros(100, 100, CV_8U)), cv::Exception);

    OmniVisualOdometry vo(camera, smallImageOptions(true));
    const Mat img = indoorFlight().images[0];
    EXPECT_THROW(vo.feedImage(0.0, Mat()), cv::Exception);
    EXPECT_THROW(vo.feedImage(0.0, Mat::zeros(100, 100, CV_8U)), cv::Exception);
    EXPECT_THROW(vo.feedImage(0.0, Mat::zeros(img.size(), CV_32F)), cv::Exception);
    EXPECT_THROW(vo.feedImage(std::nan(""), img), cv::Exception);
    EXPECT_NO_THROW(vo.feedImage(1.0, img));
    // A time that does not increase is the sensor's fault, not the caller's: rejected per frame (issue #17).
    EXPECT_EQ(VoTrackingStatus::REJECTED, vo.feedImage(1.0, img).status);
    EXPECT_TRUE(vo.feedImage(0.5, img).hasEvent(VoEventType::FRAME_REJECTED));
    EXPECT_NO_THROW(vo.feedImu(1.0, Vec3d(), Vec3d(0, 0, 9.81)));
    EXPECT_NO_THROW(vo.feedImu(1.0, Vec3d(), Vec3d(0, 0, 9.81)));  // dropped and reported with the next frame
    EXPECT_THROW(vo.feedImu(2.0, Vec3d(std::nan(""), 0, 0), Vec3d(0, 0, 9.81)), cv::Exception);
}

TEST(Omnivio_VisualOdometry, reports_an_imu_that_is_not_at_rest) {
    const RenderedFlight& f = indoorFlight();
    OmniVisualOdometry vo(f.camera, smallImageOptions(true), f.mask);
    for (int i = 0; i < 40; ++i) vo.feedImu(0.005 * i, Vec3d(), Vec3d(0, 0, 15.0));  // 50 % off gravity
    const VoFrameResult& r = vo.feedImage(0.2, f.images[0]);
    EXPECT_TRUE(r.hasEvent(VoEventType::IMU_NOT_AT_REST)) << r.eventText();
    EXPECT_NE(std::string::npos, r.eventText().find("imu not at rest")) << r.eventText();
    EXPECT_FALSE(r.poseValid);
    EXPECT_FALSE(vo.ekf().isInitialized());
}

TEST(Omnivio_PointCloud, ring_buffer_and_ply_round_trip) {
    PointCloudBuffer cloud(3);
    for (int i = 0; i < 5; ++i) cloud.add(Point3f((float)i, 2.f * i, -1.f));
    cloud.add(Point3f(std::nanf(""), 0, 0));
    EXPECT_EQ(3, cloud.size());
    EXPECT_EQ(5, cloud.added());
    EXPECT_EQ(1, cloud.rejected());
    const std::vector<Point3f> pts = cloud.points();
    ASSERT_EQ(3u, pts.size());
    EXPECT_EQ(Point3f(2, 4, -1), pts[0]);  // oldest kept first
    EXPECT_EQ(Point3f(4, 8, -1), pts[2]);
    const std::string path = cv::tempfile(".ply");
    cloud.writePly(path);
    const std::vector<Point3f> back = readPly(path);
    ASSERT_EQ(pts.size(), back.size());
    for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(pts[i], back[i]);
    std::remove(path.c_str());

    const std::string ascii = cv::tempfile(".ply");
    std::ofstream(ascii)
        << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nend_header\n1 2 3 255\n4 5 6 0\n";
    const std::vector<Point3f> a = readPly(ascii);
    ASSERT_EQ(2u, a.size());
    EXPECT_EQ(Point3f(4, 5, 6), a[1]);
    std::ofstream(ascii) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
                            "float z\nend_header\n1 2 3\n";
    EXPECT_THROW(readPly(ascii), cv::Exception);  // fewer vertices than declared
    std::ofstream(ascii) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty float y\nproperty "
                            "float z\nend_header\n1 2 3\n";
    EXPECT_THROW(readPly(ascii), cv::Exception);
    std::ofstream(ascii) << "not a ply\n";
    EXPECT_THROW(readPly(ascii), cv::Exception);
    std::remove(ascii.c_str());
    EXPECT_THROW(readPly("/nonexistent/cloud.ply"), cv::Exception);
    EXPECT_THROW(PointCloudBuffer(0), cv::Exception);
    EXPECT_THROW(cloud.writePly("/nonexistent/dir/cloud.ply"), cv::Exception);
}

TEST(Omnivio_PointCloud, ply_vertex_count_is_checked_against_the_file_before_allocating) {
    const std::string path = cv::tempfile(".ply");
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    // fuzz/regressions/omnivio_ply/: 10^15 vertices on a 100-byte file allocated 12 PB (std::bad_alloc)
    std::ofstream(path) << "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000000\n"
                        << xyz << "end_header\n";
    std::string msg = cvErrorMessage([&] { readPly(path); });
    EXPECT_NE(std::string::npos, msg.find("too short for the declared vertex count")) << msg;
    std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 4\n" << xyz << "end_header\n1 2 3\n";
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { readPly(path); }).find("too short")) << msg;
    // the last ascii vertex may lack its newline (5 bytes)
    std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 2\n" << xyz << "end_header\n1 2 3\n4 5 6";
    EXPECT_EQ(Point3f(4, 5, 6), readPly(path).at(1));
    // a face element's properties after the vertices are not vertex columns (they were counted as such)
    std::ofstream(path, std::ios::binary)
        << "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
        << xyz << "element face 0\nproperty list uchar int vertex_indices\nend_header\n"
        << std::string("\0\0\x80\x3f\0\0\0\x40\0\0\x40\x40", 12);  // 1 2 3 as little-endian floats
    const std::vector<Point3f> one = readPly(path);
    ASSERT_EQ(1u, one.size());
    EXPECT_EQ(Point3f(1, 2, 3), one[0]);
    for (const char* bad : {"element vertex -1\n", "element vertex 2 3\n", "element vertex two\n"}) {
        std::ofstream(path) << "ply\nformat ascii 1.0\n" << bad << xyz << "end_header\n1 2 3\n1 2 3\n";
        EXPECT_NE(std::string::npos, cvErrorMessage([&] { readPly(path); }).find("a count >= 0")) << bad;
    }
    std::remove(path.c_str());
}

TEST(Omnivio_Limits, sizes_past_their_limit_are_refused_naming_it) {
    EXPECT_TRUE(
        throwsCvErrorNaming([] { PointCloudBuffer b(kMaxCloudPoints + 1); }, "kMaxCloudPoints", cv::Error::StsBadArg));
    OmniVoOptions vo;
    vo.maxCloudPoints = kMaxCloudPoints + 1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { vo.validate(); }, "maxCloudPoints", cv::Error::StsBadArg));
    vo = OmniVoOptions();
    vo.window.windowLength = kMaxWindow + 1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { vo.validate(); }, "windowLength", cv::Error::StsBadArg));
    const std::vector<std::pair<std::string, std::function<void(FeatureTrackerOptions&)>>> cases{
        {"kMaxFeatures", [](FeatureTrackerOptions& o) { o.maxFeatures = kMaxFeatures + 1; }},
        {"kMaxGridCells", [](FeatureTrackerOptions& o) { o.gridCols = kMaxGridCells + 1; }},
        {"kMaxGridCells", [](FeatureTrackerOptions& o) { o.gridRows = kMaxGridCells + 1; }},
        {"kMaxLkWindow", [](FeatureTrackerOptions& o) { o.lkWindow.width = kMaxLkWindow + 2; }},
        {"kMaxLkWindow", [](FeatureTrackerOptions& o) { o.lkWindow.height = kMaxLkWindow + 2; }},
    };
    for (const auto& c : cases) {
        FeatureTrackerOptions o;
        c.second(o);
        EXPECT_TRUE(throwsCvErrorNaming([&] { o.validate(); }, c.first, cv::Error::StsBadArg)) << c.first;
    }
    FeatureTrackerOptions atLimits;
    atLimits.maxFeatures = kMaxFeatures;
    atLimits.gridCols = atLimits.gridRows = kMaxGridCells;
    atLimits.lkWindow = Size(kMaxLkWindow, kMaxLkWindow);
    EXPECT_NO_THROW(atLimits.validate());
}

TEST(Omnivio_VisualOdometry, fusion_restart_policy_counts_bursts) {
    cv::omnivio::detail::FusionRestartPolicy p(3, 10.0);
    EXPECT_FALSE(p.noteRestart(0.0));
    EXPECT_FALSE(p.noteRestart(4.0));
    EXPECT_TRUE(p.noteRestart(9.5));  // the third within 10 s of the first
    EXPECT_EQ(3, p.restarts());
    EXPECT_DOUBLE_EQ(9.5, p.burstSeconds(9.5));
    cv::omnivio::detail::FusionRestartPolicy q(3, 10.0);
    EXPECT_FALSE(q.noteRestart(0.0));
    EXPECT_FALSE(q.noteRestart(6.0));
    EXPECT_FALSE(q.noteRestart(10.5));  // more than 10 s after the burst's first: a new burst
    EXPECT_EQ(1, q.restarts());
    EXPECT_FALSE(q.noteRestart(12.0));
    EXPECT_TRUE(q.noteRestart(20.0));
    cv::omnivio::detail::FusionRestartPolicy never(0, 10.0);
    for (int i = 0; i < 10; ++i) EXPECT_FALSE(never.noteRestart(0.1 * i));  // 0: never give up
}

TEST(Omnivio_VisualOdometry, event_type_names_are_the_documented_ones) {
    using cv::omnivio::VoEventType;
    const std::vector<std::pair<VoEventType, std::string>> expected = {
        {VoEventType::DARK_FRAME_SKIPPED, "dark-frame-skipped"},
        {VoEventType::FRAME_GAP, "frame-gap"},
        {VoEventType::WAITING_FOR_IMU, "waiting-for-imu"},
        {VoEventType::IMU_NOT_AT_REST, "imu-not-at-rest"},
        {VoEventType::INITIALIZED, "initialized"},
        {VoEventType::LOST, "lost"},
        {VoEventType::IMU_GAP, "imu-gap"},
        {VoEventType::SCALE_RESTART, "scale-restart"},
        {VoEventType::VO_UPDATE_GATED, "vo-update-gated"},
        {VoEventType::FUSION_INCONSISTENT, "fusion-inconsistent"},
        {VoEventType::FUSION_ABANDONED, "fusion-abandoned"},
        {VoEventType::FRAME_REJECTED, "frame-rejected"},
        {VoEventType::IMU_SAMPLE_REJECTED, "imu-sample-rejected"},
        {VoEventType::IMU_SATURATED, "imu-saturated"},
        {VoEventType::RELOCALIZED, "relocalized"},
        {VoEventType::VI_ALIGNED, "vi-aligned"}};
    for (const auto& e : expected) EXPECT_EQ(e.second, cv::omnivio::voEventTypeName(e.first)) << e.second;
    // every enumerator is listed (the last one is VI_ALIGNED), and a value outside the enumeration is named so
    EXPECT_EQ((size_t)VoEventType::VI_ALIGNED + 1, expected.size());
    EXPECT_EQ("unknown", cv::omnivio::voEventTypeName((VoEventType)((int)VoEventType::VI_ALIGNED + 1)));
}

}  // namespace
}  // namespace opencv_test
