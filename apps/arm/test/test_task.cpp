// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// World files: the four scenario worlds give the thesis' scenes (data/sec, 3.3.3); bad files are rejected.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

const char* kSecScenes[] = {"scenario1_push.yml", "scenario2_pick_and_place.yml", "scenario3_pour.yml",
                            "scenario4_cut.yml"};

TEST(Arm_Task, scenario_worlds_have_the_thesis_scenes) {
    for (int n = 1; n <= 4; ++n) {
        SCOPED_TRACE(n);
        const ArmTask task = scenarioTask(n, RV_ARM_DATA_DIR);
        const cv::sec::Scene expected = cv::sec::readScene(std::string(RV_SEC_DATA_DIR) + "/" + kSecScenes[n - 1]);
        const cv::sec::Scene world = ArmWorld(task.scene, ArmWorldParams(), task.properties).trueSecScene();
        ASSERT_EQ(expected.size(), world.size());
        for (int i = 0; i < expected.size(); ++i) {
            EXPECT_EQ(expected.name(i), world.name(i));
            EXPECT_EQ(expected.objects[i].properties, world.objects[i].properties) << expected.name(i);
        }
        EXPECT_EQ(expected.sem.rows(), world.sem.rows());
        EXPECT_FALSE(task.goal.empty());
    }
    EXPECT_TRUE(scenarioTask(4, RV_ARM_DATA_DIR).symbolic);
}

TEST(Arm_Task, random_placements_keep_the_relations_and_move_the_objects) {
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    const cv::sec::Scene base = ArmWorld(task.scene).trueSecScene();
    int moved = 0;
    for (uint64 seed = 0; seed < 4; ++seed) {
        const ArmTask t = randomPlacement(task, seed);
        EXPECT_EQ(base.sem.rows(), ArmWorld(t.scene).trueSecScene().sem.rows()) << seed;
        moved += cv::norm(t.scene.objects[3].solid.centre - task.scene.objects[3].solid.centre) > 1e-3;
        // the apples move with the board they lie on
        EXPECT_LT(cv::norm((t.scene.objects[1].solid.centre - t.scene.objects[3].solid.centre) -
                           (task.scene.objects[1].solid.centre - task.scene.objects[3].solid.centre)),
                  1e-9);
    }
    EXPECT_GE(moved, 3);
    const ArmTask again = randomPlacement(task, 2);
    EXPECT_EQ(again.scene.objects[4].solid.centre, randomPlacement(task, 2).scene.objects[4].solid.centre);
}

std::string loadError(const std::string& objects) {
    const std::string file = writeTempFile(".yml", "%YAML:1.0\n---\nobjects:\n" + objects);
    return cvErrorMessage([&] { loadArmTask(file); });
}

TEST(Arm_Task, bad_world_files_are_rejected_naming_the_key) {
    const std::string ok = "  - { name: a, shape: box, size: [0.02, 0.02, 0.02], x: 0, y: 0, colour: [1, 2, 3] }\n";
    EXPECT_EQ("", loadError(ok));
    EXPECT_PRED2(contains, loadError("  - { name: a, shape: cone, size: [0.02, 0.02, 0.02], colour: [1, 2, 3] }\n"),
                 "objects[0].shape': 'cone' is not box");
    EXPECT_PRED2(contains,
                 loadError(ok + "  - { name: a, shape: box, size: [0.02, 0.02, 0.02], x: 0.2, colour: [1, 2, 3] }\n"),
                 "objects[1].name': 'a' is given twice");
    EXPECT_PRED2(contains,
                 loadError(ok + "  - { name: b, shape: box, size: [0.02, 0.02, 0.02], x: 0.01, colour: [1, 2, 3] }\n"),
                 "'b' overlaps 'a'");
    EXPECT_PRED2(contains,
                 loadError("  - { name: a, shape: box, size: [0.02, 0.02, 0.02], on: shelf, colour: [1, 2, 3] }\n"),
                 "objects[0].on': 'shelf' is not another object");
    EXPECT_PRED2(contains, loadError("  - { name: table, shape: box, size: [0.02, 0.02, 0.02], colour: [1, 2, 3] }\n"),
                 "reserved");
    EXPECT_PRED2(contains, loadError("  - { name: a, shape: box, size: [0.02, 0, 0.02], colour: [1, 2, 3] }\n"),
                 "objects[0].size");
    EXPECT_PRED2(contains,
                 loadError("  - { name: a, shape: box, size: [0.02, 0.02, 0.02], x: 3, colour: [1, 2, 3] }\n"),
                 "objects[0].x");
    EXPECT_PRED2(contains, loadError("  - { name: a, shape: box, size: [0.02, 0.02, 0.02], colour: [1, 2, 300] }\n"),
                 "objects[0].colour");
    EXPECT_PRED2(contains,
                 loadError("  - { name: a, shape: box, size: [0.02, 0.02, 0.02], on: b, colour: [1, 2, 3] }\n"
                           "  - { name: b, shape: box, size: [0.02, 0.02, 0.02], on: a, x: 0.2, colour: [1, 2, 3] }\n"),
                 "cycle");
    EXPECT_PRED2(
        contains,
        loadError(
            "  - { name: a, shape: box, size: [0.02, 0.02, 0.02], colour: [1, 2, 3], properties: [two words] }\n"),
        "objects[0].properties");
    EXPECT_PRED2(contains, cvErrorMessage([] { loadArmTask(writeTempFile(".yml", "%YAML:1.0\n---\nobjects: []\n")); }),
                 "'objects'");
    EXPECT_PRED2(contains, cvErrorMessage([] { loadArmTask("/nonexistent/world.yml"); }), "not found");
    EXPECT_PRED2(contains, cvErrorMessage([] { scenarioTask(5, RV_ARM_DATA_DIR); }), "scenario 5");
}

}  // namespace
}  // namespace opencv_test
