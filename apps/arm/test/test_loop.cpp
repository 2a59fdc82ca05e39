// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The closed loop on rendered frames: the thesis scenarios end with the thesis plans; faults are recovered by
// replanning; impossible goals stop with a reason.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

struct Fixture {
    cv::sec::Ontology ontology = cv::sec::Ontology::load(std::string(RV_SEC_DATA_DIR) + "/ontology.yml");
    cv::sec::SymbolicRules rules = cv::sec::SymbolicRules::load(std::string(RV_SEC_DATA_DIR) + "/rules.yml");

    SimulationResult run(int scenario, const FaultPlan& faults = FaultPlan(), bool reasoning = true, int view = 0)
    {
        LoopParams params;
        params.executor.reasoning = reasoning;
        SimulationOptions options;
        options.view = view;
        options.keyframes = false;
        return runSimulation(scenarioTask(scenario, RV_ARM_DATA_DIR), ontology, rules, params, faults, options);
    }
};

std::string describe(const SimulationResult& r)
{
    std::string s = r.reason + "\n";
    for (const std::string& e : r.events) s += "  " + e + "\n";
    return s;
}

/** The thesis' plan of a scenario: planned on the data/sec scene (3.3.3), independent of perception. */
std::vector<std::string> thesisPlan(const Fixture& f, int scenario)
{
    const char* files[] = {"scenario1_push.yml", "scenario2_pick_and_place.yml", "scenario3_pour.yml", "scenario4_cut.yml"};
    const cv::sec::Scene s = cv::sec::readScene(std::string(RV_SEC_DATA_DIR) + "/" + files[scenario - 1]);
    const ArmTask task = scenarioTask(scenario, RV_ARM_DATA_DIR);
    const cv::sec::Goal goal = cv::sec::parseGoal(task.goal, s, f.ontology);
    std::vector<cv::sec::Goal> goals{goal};
    std::string why;
    if (task.symbolic) EXPECT_TRUE(f.rules.expand(s, f.ontology, goal, goals, why)) << why;
    return cv::sec::formatPlan(s, f.ontology, cv::sec::planSequence(s, f.ontology, goals).plans.at(0));
}

TEST(Arm_Loop, scenarios_reach_the_goal_with_the_thesis_plans)
{
    Fixture f;
    for (int n = 1; n <= 4; ++n) {
        SCOPED_TRACE(n);
        const SimulationResult r = f.run(n);
        EXPECT_EQ(ArmLoop::DONE, r.state) << describe(r);
        EXPECT_TRUE(r.goalReached) << describe(r);
        EXPECT_EQ(0, r.collisions);
        ASSERT_FALSE(r.plans.empty());
        EXPECT_EQ(thesisPlan(f, n), cv::sec::formatPlan(r.plans[0].scene, f.ontology, r.plans[0].plan));
        EXPECT_EQ(1u, r.plans.size()) << describe(r);
    }
}

}  // namespace
}  // namespace opencv_test
