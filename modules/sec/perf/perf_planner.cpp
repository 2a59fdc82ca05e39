// Planner speed: the four scenarios of thesis 3.3.3 and generated scenes of 12 to 100 objects (issue #14: 50 and
// 100 objects with the 5-step unstacking plan).
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::sec;

typedef perf::TestBaseWithParam<tuple<std::string, std::string, bool>> Sec_Scenario;

PERF_TEST_P(Sec_Scenario, plan,
            testing::Values(make_tuple(std::string("scenario1_push.yml"),
                                       std::string("push_together red_apple yellow_pedestal"), false),
                            make_tuple(std::string("scenario2_pick_and_place.yml"),
                                       std::string("pick_and_place cutting_board plate"), false),
                            make_tuple(std::string("scenario3_pour.yml"), std::string("pour bottle bowl"), false),
                            make_tuple(std::string("scenario4_cut.yml"), std::string("cut cucumber knife"), false),
                            make_tuple(std::string("scenario4_cut.yml"), std::string("cut cucumber knife"), true))) {
    Ontology ontology = Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
    SymbolicRules rules = SymbolicRules::load(cvtest::findDataFile("sec/rules.yml"));
    Scene scene = readScene(cvtest::findDataFile("sec/" + get<0>(GetParam())));
    Goal goal = parseGoal(get<1>(GetParam()), scene, ontology);
    std::vector<Goal> goals{goal};
    std::string why;
    if (get<2>(GetParam())) {  // braces: gtest's macros end in an `else` (-Wdangling-else in OpenCV's flags)
        ASSERT_TRUE(rules.expand(scene, ontology, goal, goals, why));
    }
    PlanResult r;
    TEST_CYCLE() r = planSequence(scene, ontology, goals);
    ASSERT_TRUE(r.found());
    SANITY_CHECK_NOTHING();
}

typedef perf::TestBaseWithParam<tuple<int, int>> Sec_Cluttered;

PERF_TEST_P(Sec_Cluttered, plan,
            testing::Values(make_tuple(20, 4), make_tuple(20, 2), make_tuple(12, 4), make_tuple(50, 4),
                            make_tuple(100, 4))) {
    Ontology ontology = Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
    Scene scene = makeClutteredScene(get<0>(GetParam()), get<1>(GetParam()));
    Goal goal = parseGoal("pick_and_place board plate", scene, ontology);
    PlanResult r;
    TEST_CYCLE() r = planSec(scene, ontology, goal);
    ASSERT_TRUE(r.found());
    ASSERT_EQ((size_t)get<1>(GetParam()) + 1, r.plans.front().steps.size());
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
