// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ScenePerceiver: rendered scenario worlds are perceived as the true scene; bad input is rejected.
#include "test_precomp.hpp"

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

}  // namespace
}  // namespace opencv_test
