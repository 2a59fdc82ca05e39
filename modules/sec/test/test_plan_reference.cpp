// The planner against stored answers of the planner before issue #14 (plan_reference.inc, written by
// modules/sec/bench/sec_plan_reference.cpp with commit 1921e62): on generated scenes of 10 to 100 objects
// and several seeds, random goals of every structure-changing action, random small scenes (several
// supports, an absent object) with random goals of any action in both modes, the full tree and the node
// budget: the same plans, the same number of plans, and the same expanded and stored node counts.
#include "test_precomp.hpp"
#include <cstdlib>

namespace opencv_test {
namespace {

using namespace cv::sec;

struct ReferenceCase {
    int objects, piled;
    unsigned seed;
    const char* goal;
    int maxLength;
    bool listAll;
    size_t maxNodes;
    const char* plans;  // up to three, "step; step (relation changes) | ..."
    size_t numPlans, expanded, stored;
    bool budgetExhausted;
    const char* sceneText;  // a random scene as formatScene() writes it, or "": makeClutteredScene()
};

const ReferenceCase kReference[] = {
#include "plan_reference.inc"
};

// "a; b (6) | c (2)" -> {{"a", "b"}, 6}, {{"c"}, 2}
std::vector<std::pair<std::vector<std::string>, int>> parsePlans(const std::string& text) {
    std::vector<std::pair<std::vector<std::string>, int>> plans;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = std::min(text.find(" | ", start), text.size());
        std::string plan = text.substr(start, end - start);
        size_t open = plan.rfind(" (");
        std::vector<std::string> steps;
        for (size_t from = 0, to; from < open; from = to + 2) {
            to = std::min(plan.find("; ", from), open);
            steps.push_back(plan.substr(from, to - from));
        }
        plans.push_back({steps, std::atoi(plan.c_str() + open + 2)});
        start = end + 3;
    }
    return plans;
}

void checkCase(const ReferenceCase& c, const Ontology& ontology) {
    Scene scene = *c.sceneText ? parseScene(c.sceneText, "random") : makeClutteredScene(c.objects, c.piled, c.seed);
    PlannerOptions options;
    options.maxLength = c.maxLength;
    options.listAll = c.listAll;
    options.maxNodes = c.maxNodes;
    PlanResult r = planSec(scene, ontology, parseGoal(c.goal, scene, ontology), options);
    std::vector<std::pair<std::vector<std::string>, int>> plans;
    for (size_t k = 0; k < r.plans.size() && k < 3; ++k)
        plans.push_back({formatPlan(scene, ontology, r.plans[k]), r.plans[k].relationChanges});
    EXPECT_EQ(parsePlans(c.plans), plans);
    EXPECT_EQ(c.numPlans, r.plans.size());
    EXPECT_EQ(c.expanded, r.expandedNodes);
    EXPECT_EQ(c.stored, r.storedNodes);
    EXPECT_EQ(c.budgetExhausted, r.budgetExhausted);
}

TEST(Sec_PlanReference, same_answers_as_the_planner_before_issue_14) {
    Ontology ontology = loadTestOntology();
    ASSERT_GE(sizeof(kReference) / sizeof(kReference[0]), 200u);
    for (const ReferenceCase& c : kReference) {
        SCOPED_TRACE(cv::format("%d objects, %d piled, seed %u, goal '%s', max length %d%s%s", c.objects, c.piled,
                                c.seed, c.goal, c.maxLength, c.listAll ? ", all" : "",
                                *c.sceneText ? ", random scene" : ""));
        checkCase(c, ontology);
    }
}

}  // namespace
}  // namespace opencv_test
