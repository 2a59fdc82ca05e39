// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ScenePerceiver: rendered scenario worlds are perceived as the true scene; bad input is rejected.
#include "test_precomp.hpp"

#include <limits>

namespace opencv_test {
namespace {

std::vector<ObjectModel> modelsOf(const ArmTask& t) {
    std::vector<ObjectModel> m;
    for (const cv::secperc::SceneObject& o : t.scene.objects)
        if (!o.hand) {
            auto p = t.properties.find(o.name);
            m.push_back({o.name, o.solid.colour, p == t.properties.end() ? std::vector<std::string>() : p->second});
        }
    return m;
}

std::vector<std::string> namesOf(const cv::sec::Scene& s) {
    std::vector<std::string> n;
    for (const cv::sec::Object& o : s.objects) n.push_back(o.name);
    return n;
}

TEST(Arm_Perceiver, rendered_scenario_worlds_are_perceived_as_the_true_scene) {
    for (int n = 1; n <= 4; ++n)
        for (int view : {0, 4}) {
            SCOPED_TRACE(cv::format("scenario %d view %d", n, view));
            const ArmTask task = scenarioTask(n, RV_ARM_DATA_DIR);
            const ArmWorld world(task.scene, ArmWorldParams(), task.properties);
            const cv::secperc::RenderView v = cv::secperc::frontView(view);
            const cv::secperc::RenderedFrame r =
                cv::secperc::renderFrame(task.scene.primitives(), v, cv::secperc::DepthNoise(), 7);
            const ScenePerceiver perceiver(modelsOf(task), armPerceptionParams());
            const cv::sec::Scene truth = world.trueSecScene();
            const Perception p = perceiver.perceive(frameOf(r, v.camera), v, namesOf(truth));
            EXPECT_EQ(truth.sem.rows(), p.scene.sem.rows());
            for (int i = 1; i < truth.size(); ++i)
                if (!truth.isAbsent(i)) {
                    const cv::Vec3d c = task.scene.objects[i].solid.centre;
                    EXPECT_LT(cv::norm(p.objects[i].centroid - c), 0.05) << truth.name(i);
                }
        }
}

/** The first frame of the bench's scenario 4 run with seed @p seed (placement, view seed mod 10, noise seed as
    runSimulation renders it), perceived with @p pixelColours, and the world's true scene in @p truth. */
Perception firstBenchFrame(uint64 seed, bool pixelColours, cv::sec::Scene& truth) {
    const ArmTask task = randomPlacement(scenarioTask(4, RV_ARM_DATA_DIR), seed);
    const ArmWorld world(task.scene, ArmWorldParams(), task.properties);
    const cv::secperc::RenderView v = cv::secperc::frontView((int)(seed % 10));
    const cv::secperc::RenderedFrame r =
        cv::secperc::renderFrame(world.scene().primitives(), v, cv::secperc::DepthNoise(), seed * 7919);
    truth = world.trueSecScene();
    const ScenePerceiver perceiver(modelsOf(task), armPerceptionParams(), LoopParams().chromaTolerance,
                                   LoopParams().minSegmentPixels, pixelColours);
    return perceiver.perceive(frameOf(r, v.camera), v, namesOf(truth));
}

TEST(Arm_Perceiver, a_segment_of_several_objects_goes_by_its_pixels_colours) {
    // scenario 4 seeds 614 and 635 (arm_bench runs): the segmentation merged the holder (614: its lower half) with
    // the knife's lower half in front of it; that segment's mean colour matched no model (0.077 and 0.209 from the
    // holder's), so the holder seemed to float (614) or to be absent (635), and no plan was found. Most of its
    // pixels have the holder's own colour: named by them, the frame is the true scene
    for (uint64 seed : {614, 635}) {
        SCOPED_TRACE(seed);
        cv::sec::Scene truth;
        const Perception whole = firstBenchFrame(seed, false, truth);
        EXPECT_NE(truth.sem.rows(), whole.scene.sem.rows());  // the case still happens without the rule
        const Perception split = firstBenchFrame(seed, true, truth);
        EXPECT_EQ(truth.sem.rows(), split.scene.sem.rows());
        const int holder = truth.find("holder"), knife = truth.find("knife");
        ASSERT_GT(holder, 0);
        ASSERT_GT(knife, 0);
        EXPECT_GT(split.objects[holder].pixels, whole.objects[holder].pixels);
        EXPECT_GE(split.objects[knife].pixels, whole.objects[knife].pixels);
        EXPECT_LT(split.unmatchedSegments, whole.unmatchedSegments);
    }
}

TEST(Arm_Perceiver, isolated_depth_dropouts_mark_a_degraded_frame) {
    // analytic: a 12 x 12 frame, every pixel valid; then 4 lone dropouts and one 3 x 3 hole (a region, not speckle)
    cv::secperc::RgbdFrame f;
    f.points = cv::Mat(12, 12, CV_32FC3, cv::Scalar(0.1, 0.2, 1.0));
    f.colour = cv::Mat(12, 12, CV_8UC3, cv::Scalar(100, 100, 100));
    EXPECT_EQ(0.0, dropoutSpeckle(f));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const cv::Point& p : {cv::Point(2, 2), cv::Point(5, 2), cv::Point(2, 8), cv::Point(9, 9)})
        f.points.at<cv::Vec3f>(p) = cv::Vec3f(nan, nan, nan);
    f.points(cv::Rect(6, 5, 3, 3)).setTo(cv::Scalar(nan, nan, nan));
    EXPECT_NEAR(4.0 / 100, dropoutSpeckle(f), 1e-12);  // 10 x 10 inner pixels, the hole does not count
    // rendered scenario 2: normal Kinect noise against the heavy noise of a NOISE fault
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    const cv::secperc::RenderView v = cv::secperc::frontView(3);
    const double normal = dropoutSpeckle(
        frameOf(cv::secperc::renderFrame(task.scene.primitives(), v, cv::secperc::DepthNoise(), 5), v.camera));
    const double heavy =
        dropoutSpeckle(frameOf(cv::secperc::renderFrame(task.scene.primitives(), v, heavyNoise(), 5), v.camera));
    const double threshold = LoopParams().degradedSpeckle;
    EXPECT_LT(normal, threshold / 4);
    EXPECT_GT(heavy, threshold * 2);
    cv::secperc::RgbdFrame bad;
    EXPECT_THROW(dropoutSpeckle(bad), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
