// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The array form of the VO (what cv2.omnivio and the robovision package call): VoParams against OmniVoOptions,
// runVisualOdometry on the bundled indoor_tiny_10hz sequence against the facade fed frame by frame, bad input.
#include "test_precomp.hpp"
#include "opencv2/omnidata/sequence.hpp"

namespace opencv_test {
namespace {

/** The folder of a bundled sequence data/omnivo/<name> (found through its info/images.txt). */
std::string sequenceFolder(const std::string& name) {
    const std::string images = cvtest::findDataFile("omnivo/" + name + "/info/images.txt");
    return images.substr(0, images.size() - std::string("/info/images.txt").size());
}

// data/omnivo/indoor_tiny_10hz: omni_sim --scene indoor --frames 24 --size 200 --camera-rate 10 --seed 1
std::string tinySequence() { return sequenceFolder("indoor_tiny_10hz"); }

TEST(Omnivio_VoParams, defaults_are_the_options_defaults) {
    const OmniVoOptions ref, o = VoParams().toOptions();
    EXPECT_EQ(o.window.method, ref.window.method);
    EXPECT_EQ(o.method, ref.method);
    EXPECT_EQ(o.window.windowLength, ref.window.windowLength);
    EXPECT_EQ(o.window.minObservations, ref.window.minObservations);
    EXPECT_EQ(o.tracker.maxFeatures, ref.tracker.maxFeatures);
    EXPECT_EQ(o.keyframeParallaxDeg, ref.keyframeParallaxDeg);
    EXPECT_EQ(o.initParallaxDeg, ref.initParallaxDeg);
    EXPECT_EQ(o.refineKeyframeInterval, ref.refineKeyframeInterval);
    EXPECT_EQ(o.keepAnchors, ref.keepAnchors);
    EXPECT_EQ(o.minTracks, ref.minTracks);
    EXPECT_EQ(o.maxFrameGap, ref.maxFrameGap);
    EXPECT_EQ(o.useImu, ref.useImu);
    EXPECT_EQ(o.ekf.noise.gyroNoise, ref.ekf.noise.gyroNoise);
    EXPECT_EQ(o.ekf.noise.accBiasWalk, ref.ekf.noise.accBiasWalk);
    EXPECT_EQ(o.ekf.R_BC, ref.ekf.R_BC);
    EXPECT_EQ(o.ekf.t_BC, ref.ekf.t_BC);
}

TEST(Omnivio_VoParams, fields_reach_the_options) {
    VoParams p;
    p.method = "frame-to-frame";
    p.windowLength = 2;
    p.maxFeatures = 90;
    p.keepAnchors = false;
    p.useImu = true;
    p.imuNoise = "cheap";
    p.cameraToImuTranslation = Vec3d(0.1, 0, 0);
    const OmniVoOptions o = p.toOptions();
    EXPECT_EQ(o.method, VoMethod::FRAME_TO_FRAME);
    EXPECT_EQ(o.window.windowLength, 2);
    EXPECT_EQ(o.window.minObservations, 2);  // at most the window
    EXPECT_EQ(o.tracker.maxFeatures, 90);
    EXPECT_FALSE(o.keepAnchors);
    EXPECT_TRUE(o.useImu);
    EXPECT_EQ(o.ekf.noise.accNoise, ImuNoise::preset("cheap").accNoise);
    EXPECT_EQ(o.ekf.t_BC, Vec3d(0.1, 0, 0));
    p.method = "forward";
    EXPECT_EQ(p.toOptions().window.method, MotionMethod::FORWARD);
}

TEST(Omnivio_VoParams, rejects_bad_fields_naming_them) {
    VoParams p;
    p.method = "sideways";
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.toOptions(); }, "sideways", Error::StsBadArg));
    p = VoParams();
    p.windowLength = 1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.toOptions(); }, "windowLength"));
    p = VoParams();
    p.imuNoise = "perfect";
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.toOptions(); }, "perfect"));
    p = VoParams();
    p.minTracks = 2;
    EXPECT_TRUE(throwsCvErrorNaming([&] { p.toOptions(); }, "minTracks"));
}

TEST(Omnivio_SequenceOdometry, tiny_sequence_gives_finite_poses_close_to_the_truth) {
    const std::string folder = tinySequence();
    Mat trajectory;
    std::vector<VoFrameState> states;
    runVisualOdometry(folder, trajectory, states);
    ASSERT_EQ(states.size(), 24u);
    // omnivo_run on the same sequence (same defaults): 15 poses (it initialises on frame 10 and backfills), ATE
    // 0.0038 m over the 1.31 m path (0.29 %) after sim3 alignment (measured 17 Dec 2026). The bounds leave room
    // for another machine's floating point, not for an estimator half as accurate.
    ASSERT_EQ(trajectory.cols, 8);
    EXPECT_GE(trajectory.rows, 13);
    EXPECT_TRUE(checkRange(trajectory));
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(folder);
    const TrajectoryErrors e = evaluateTrajectory(seq.groundTruth(), trajectoryFromMat(trajectory), Alignment::SIM3);
    EXPECT_EQ(e.matched, trajectory.rows);
    EXPECT_LT(e.ate_rmse_m, 0.01 * e.path_length_m);
    std::cout << "indoor_tiny_10hz: " << trajectory.rows << " poses, ATE " << e.ate_rmse_m << " m over "
              << e.path_length_m << " m" << std::endl;

    // the same numbers as the facade fed frame by frame (the native form)
    OmniVisualOdometry vo(*seq.camera, OmniVoOptions(), seq.mask);
    Trajectory native;
    for (size_t i = 0; i < seq.frames.size(); ++i) {
        const VoFrameResult& r = vo.feedImage(seq.frames[i].t, seq.image(i));
        appendFramePoses(r, native);
        EXPECT_EQ(states[i].state, voStateName(r.state));
        EXPECT_EQ(states[i].poseValid, r.poseValid);
        EXPECT_EQ(states[i].tracks, r.tracks);
        EXPECT_EQ(states[i].backfill.rows, (int)r.backfill.size());
    }
    EXPECT_EQ(cvtest::norm(trajectoryToMat(native), trajectory, NORM_INF), 0);
    EXPECT_EQ(states.back().state, "tracking");
    EXPECT_EQ(states.back().pose.size(), Size(8, 1));
    EXPECT_EQ(states.front().pose.empty(), true);  // no pose before the initialisation
}

TEST(Omnivio_SequenceOdometry, facade_array_form_matches_the_native_form) {
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(tinySequence());
    const Ptr<OmniVisualOdometry> vo = OmniVisualOdometry::create(seq.camera, VoParams(), seq.mask);
    OmniVisualOdometry native(*seq.camera, OmniVoOptions(), seq.mask);
    for (size_t i = 0; i < seq.frames.size(); ++i) {
        const Mat image = seq.image(i);
        const VoFrameState s = vo->feedImageState(seq.frames[i].t, image);
        const VoFrameResult& r = native.feedImage(seq.frames[i].t, image);
        ASSERT_EQ(s.poseValid, r.poseValid);
        EXPECT_EQ(s.frame, (int)i);
        if (r.poseValid) EXPECT_EQ(cvtest::norm(s.pose, trajectoryToMat({r.pose}), NORM_INF), 0);
        EXPECT_EQ(s.events.size(), r.events.size());
    }
    EXPECT_EQ(vo->stateName(), "tracking");
    Mat cloud;
    vo->cloudPoints(cloud);
    EXPECT_EQ(cloud.rows, native.cloud().size());
    if (!cloud.empty()) EXPECT_EQ(cloud.cols, 3);
}

TEST(Omnivio_SequenceOdometry, rejects_bad_input_naming_it) {
    Mat trajectory;
    std::vector<VoFrameState> states;
    EXPECT_TRUE(throwsCvErrorNaming([&] { runVisualOdometry("no_such_sequence_folder", trajectory, states); },
                                    "no_such_sequence_folder"));
    const std::string noCalibration = sequenceFolder("vo_no_calibration");
    EXPECT_TRUE(throwsCvErrorNaming([&] { runVisualOdometry(noCalibration, trajectory, states); }, "no calibration"));
    const std::string noImu = sequenceFolder("vo_no_imu");
    VoParams imu;
    imu.useImu = true;
    EXPECT_TRUE(throwsCvErrorNaming([&] { runVisualOdometry(noImu, trajectory, states, imu); }, "imu0/data.csv"));
    VoParams bad;
    bad.method = "sideways";
    EXPECT_TRUE(throwsCvErrorNaming([&] { runVisualOdometry(tinySequence(), trajectory, states, bad); }, "sideways"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { OmniVisualOdometry::create(Ptr<CameraModel>()); }, "camera is empty",
                                    Error::StsNullPtr));
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(tinySequence());
    const Ptr<OmniVisualOdometry> vo = OmniVisualOdometry::create(seq.camera);
    EXPECT_TRUE(throwsCvErrorNaming([&] { vo->feedImageState(0.0, Mat::zeros(10, 10, CV_8U)); }, "feedImage"));
}

}  // namespace
}  // namespace opencv_test
