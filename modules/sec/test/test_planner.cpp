// Planner (3.2.6, Fig. 3.12), the four scenarios of 3.3.3, symbolic layer (Fig. 3.22) and monitoring
// (Fig. 3.11).
#include "test_precomp.hpp"
#include <map>

namespace opencv_test {
namespace {

using namespace cv::sec;

std::vector<std::string> stepsOf(const Scene& scene, const Ontology& o, const Plan& plan) {
    std::vector<std::string> out;
    Scene current = scene;
    for (const PlanStep& s : plan.steps) {
        out.push_back(formatStep(s, current, o));
        current = simulateAction(current, o.actions()[s.action], s.roles);
    }
    return out;
}

std::vector<std::string> bestPlan(const std::string& file, const std::string& goal, int maxLength = 5) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene(file);
    PlannerOptions opt;
    opt.maxLength = maxLength;
    PlanResult r = planSec(s, o, parseGoal(goal, s, o), opt);
    return r.found() ? stepsOf(s, o, r.plans.front()) : std::vector<std::string>();
}

TEST(Sec_Planner, scenario1_push_needs_no_preparation) {
    EXPECT_EQ(std::vector<std::string>{"push_together red_apple yellow_pedestal"},
              bestPlan("scenario1_push.yml", "push_together red_apple yellow_pedestal"));
}

TEST(Sec_Planner, scenario2_empties_the_board_red_apple_first) {
    EXPECT_EQ((std::vector<std::string>{"pick_and_place red_apple table", "pick_and_place green_apple table",
                                        "pick_and_place cutting_board plate"}),
              bestPlan("scenario2_pick_and_place.yml", "pick_and_place cutting_board plate"));
}

TEST(Sec_Planner, scenario3_removes_the_apple_then_pours) {
    EXPECT_EQ((std::vector<std::string>{"pick_and_place red_apple table", "pour bottle bowl"}),
              bestPlan("scenario3_pour.yml", "pour bottle bowl"));
    // The sauce appears in the bowl after pouring.
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario3_pour.yml");
    PlanResult r = planSec(s, o, parseGoal("pour bottle bowl", s, o));
    Scene end = predictScenes(s, o, r.plans.front()).back();
    EXPECT_EQ(REL_TOUCHING, end.sem.at(end.find("sauce"), end.find("bowl")));
}

TEST(Sec_Planner, scenario4_cut_is_immediate_on_the_sec_level) {
    EXPECT_EQ(std::vector<std::string>{"cut cucumber knife"}, bestPlan("scenario4_cut.yml", "cut cucumber knife"));
}

TEST(Sec_Planner, scenario4_symbolic_layer_uses_the_cutting_board) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario4_cut.yml");
    SymbolicRules rules = SymbolicRules::load(cvtest::findDataFile("sec/rules.yml"));
    std::vector<Goal> goals;
    std::string why;
    ASSERT_TRUE(rules.expand(s, o, parseGoal("cut cucumber knife", s, o), goals, why)) << why;
    ASSERT_EQ(2u, goals.size());
    EXPECT_EQ("pick_and_place cucumber cutting_board", formatGoal(goals[0], s, o));
    PlanResult r = planSequence(s, o, goals);
    ASSERT_TRUE(r.found());
    EXPECT_EQ((std::vector<std::string>{"pick_and_place green_apple table", "pick_and_place cucumber cutting_board",
                                        "cut cucumber knife"}),
              stepsOf(s, o, r.plans.front()));
}

TEST(Sec_Planner, symbolic_is_rule_refuses) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario4_cut.yml");
    SymbolicRules rules = SymbolicRules::load(cvtest::findDataFile("sec/rules.yml"));
    std::vector<Goal> goals;
    std::string why;
    EXPECT_FALSE(rules.expand(s, o, parseGoal("cut cucumber holder", s, o), goals, why));
    EXPECT_NE(std::string::npos, why.find("tool")) << why;
    std::string msg =
        cvErrorMessage([] { SymbolicRules::parse("rules:\n  - { action: cut, role: hand, is: tool }\n", "r.yml"); });
    EXPECT_NE(std::string::npos, msg.find("r.yml"));
    EXPECT_NE(std::string::npos, msg.find("'hand'"));
    msg = cvErrorMessage([] { SymbolicRules::parse("rules:\n  - { action: cut, role: main }\n", "r.yml"); });
    EXPECT_NE(std::string::npos, msg.find("entry 0"));
}

TEST(Sec_Monitor, replans_after_the_cut_was_not_observed) {
    // 3.3.3 scenario 4: the cut piece is not seen; the plan is recomputed as "cut the cucumber with the knife".
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario4_cut.yml");
    SymbolicRules rules = SymbolicRules::load(cvtest::findDataFile("sec/rules.yml"));
    std::vector<Goal> goals;
    std::string why;
    ASSERT_TRUE(rules.expand(s, o, parseGoal("cut cucumber knife", s, o), goals, why));
    ExecutionMonitor monitor(o, goals);
    ASSERT_TRUE(monitor.start(s));
    ASSERT_EQ(3u, monitor.plan().steps.size());
    for (int k = 0; k < 2; ++k) {  // the two pick and place steps go as predicted
        Scene expected =
            simulateAction(monitor.scene(), o.actions()[monitor.nextStep().action], monitor.nextStep().roles);
        EXPECT_EQ(ExecutionMonitor::STEP_OK, monitor.observe(expected.sem));
    }
    SemanticEventMatrix unchanged = monitor.scene().sem;  // the cut is not observed
    EXPECT_EQ(ExecutionMonitor::REPLANNED, monitor.observe(unchanged));
    ASSERT_EQ(1u, monitor.plan().steps.size());
    EXPECT_EQ("cut cucumber knife", formatStep(monitor.plan().steps[0], monitor.scene(), o));
    Scene cut = simulateAction(monitor.scene(), o.actions()[monitor.nextStep().action], monitor.nextStep().roles);
    EXPECT_EQ(ExecutionMonitor::DONE, monitor.observe(cut.sem));
    EXPECT_THROW(monitor.observe(SemanticEventMatrix(2)), cv::Exception);
}

TEST(Sec_Monitor, fails_clearly_when_no_plan_exists) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    PlannerOptions opt;
    opt.maxLength = 3;
    ExecutionMonitor monitor(o, {parseGoal("pick_and_place cutting_board plate", s, o)}, opt);
    ASSERT_TRUE(monitor.start(s));
    // Unexpected: the plate has vanished from view (all relations A); the goal cannot be reached any more.
    SemanticEventMatrix seen = s.sem;
    for (int j = 0; j < 4; ++j) seen.set(4, j, REL_ABSENT);
    ASSERT_EQ(ExecutionMonitor::FAILED, monitor.observe(seen));
    EXPECT_FALSE(monitor.failure().empty());
    EXPECT_THROW(monitor.nextStep(), cv::Exception);
}

TEST(Sec_Planner, max_length_cuts_branches) {
    EXPECT_TRUE(bestPlan("scenario2_pick_and_place.yml", "pick_and_place cutting_board plate", 2).empty());
    EXPECT_EQ(3u, bestPlan("scenario2_pick_and_place.yml", "pick_and_place cutting_board plate", 3).size());
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    PlannerOptions opt;
    opt.maxLength = 0;
    EXPECT_THROW(planSec(s, o, parseGoal("pick_and_place cutting_board plate", s, o), opt), cv::Exception);
}

// Plain reference: the thesis tree enumerated recursively with the public API only.
void referenceTree(const Scene& scene, const Ontology& o, const Goal& goal, int maxLength,
                   std::vector<SemanticEventMatrix>& branch, std::vector<int>& lengths, int& maxChildren) {
    const ActionDefinition& g = o.actions()[goal.action];
    if (evaluateAffordance(scene, g, goal.roles).status == AFFORD_ALLOWED) {
        lengths.push_back((int)branch.size());  // branch holds the root too: preparation steps + goal
        return;
    }
    if ((int)branch.size() + 1 > maxLength) return;
    std::map<std::vector<uint8_t>, Scene> kids;
    std::vector<int> levelsBefore = objectLevels(scene);
    for (const ActionDefinition& a : o.actions()) {
        if (!a.changesStructure || a.needsHighLevel) continue;
        for (int m = 0; m < scene.size(); ++m)
            for (int p = a.needsPrimary ? 0 : -1; p < (a.needsPrimary ? scene.size() : 0); ++p)
                for (int s = a.needsSecondary ? 0 : -1; s < (a.needsSecondary ? scene.size() : 0); ++s) {
                    RoleBinding r{m, p, s};
                    if (evaluateAffordance(scene, a, r).status != AFFORD_ALLOWED) continue;
                    Scene next = simulateAction(scene, a, r);
                    std::vector<int> lv = objectLevels(next);
                    bool hanging = false;
                    for (int i = 0; i < scene.size(); ++i) hanging = hanging || (levelsBefore[i] >= 0 && lv[i] < 0);
                    if (next.sem != scene.sem && !hanging) kids.emplace(next.sem.data(), next);
                }
    }
    maxChildren = std::max(maxChildren, (int)kids.size());
    for (auto& kid : kids) {
        bool loop = false;
        for (const SemanticEventMatrix& b : branch) loop = loop || b == kid.second.sem;
        if (loop) continue;
        branch.push_back(kid.second.sem);
        referenceTree(kid.second, o, goal, maxLength, branch, lengths, maxChildren);
        branch.pop_back();
    }
}

TEST(Sec_Planner, list_all_equals_the_plain_tree_and_is_ranked) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    Goal goal = parseGoal("pick_and_place cutting_board plate", s, o);
    for (int maxLength : {3, 4}) {
        PlannerOptions opt;
        opt.maxLength = maxLength;
        opt.listAll = true;
        PlanResult all = planSec(s, o, goal, opt);
        std::vector<SemanticEventMatrix> branch{s.sem};
        std::vector<int> lengths;
        int maxChildren = 0;
        referenceTree(s, o, goal, maxLength, branch, lengths, maxChildren);
        ASSERT_EQ(lengths.size(), all.plans.size()) << "maxLength " << maxLength;
        EXPECT_GT(maxChildren, 1);
        std::vector<int> ours;
        for (const Plan& p : all.plans) ours.push_back((int)p.steps.size());
        std::sort(lengths.begin(), lengths.end());
        EXPECT_EQ(lengths, ours);  // ranked by number of actions first
        for (size_t i = 1; i < all.plans.size(); ++i)
            if (all.plans[i].steps.size() == all.plans[i - 1].steps.size()) {  // braces: -Wdangling-else
                EXPECT_LE(all.plans[i - 1].relationChanges, all.plans[i].relationChanges);
            }
        // No plan visits a SEM twice (loop cutting) and every plan is at most maxLength long.
        for (const Plan& p : all.plans) {
            EXPECT_LE((int)p.steps.size(), maxLength);
            std::vector<Scene> seen = predictScenes(s, o, p);
            seen.insert(seen.begin(), s);
            for (size_t a = 0; a + 1 < seen.size(); ++a)  // the goal action itself may leave the SEM as is
                for (size_t b = a + 1; b + 1 < seen.size(); ++b) EXPECT_NE(seen[a].sem, seen[b].sem);
        }
        // The best-first search returns the head of this ranking.
        opt.listAll = false;
        PlanResult best = planSec(s, o, goal, opt);
        ASSERT_TRUE(best.found());
        EXPECT_EQ(stepsOf(s, o, all.plans.front()), stepsOf(s, o, best.plans.front()));
        EXPECT_LT(best.expandedNodes, all.expandedNodes);
    }
}

TEST(Sec_Planner, list_all_equals_the_plain_tree_with_pieces_and_loads) {
    // Trees in which cut / chop add pieces and pour makes the hidden sauce appear (the planner's change
    // lists grow the scene there) against the plain recursive tree on whole scenes.
    Ontology o = loadTestOntology();
    const char* cases[][2] = {{"scenario3_pour.yml", "pick_and_place bottle bowl"},
                              {"scenario4_cut.yml", "pick_and_place cutting_board cucumber"}};
    for (const auto& c : cases) {
        Scene s = loadTestScene(c[0]);
        Goal goal = parseGoal(c[1], s, o);
        PlannerOptions opt;
        opt.maxLength = 3;
        opt.listAll = true;
        PlanResult all = planSec(s, o, goal, opt);
        std::vector<SemanticEventMatrix> branch{s.sem};
        std::vector<int> lengths;
        int maxChildren = 0;
        referenceTree(s, o, goal, opt.maxLength, branch, lengths, maxChildren);
        std::sort(lengths.begin(), lengths.end());
        std::vector<int> ours;
        for (const Plan& p : all.plans) ours.push_back((int)p.steps.size());
        EXPECT_EQ(lengths, ours) << c[0] << ": " << c[1];
        EXPECT_GT(maxChildren, 1) << c[0];
        EXPECT_GT(ours.size(), 1u) << c[0];
        bool grows = false;  // some plan of the tree passes through a scene with a piece or the sauce present
        for (const Plan& p : all.plans)
            for (const Scene& step : predictScenes(s, o, p))
                grows = grows || step.size() > s.size() || (s.isAbsent(s.size() - 1) && !step.isAbsent(s.size() - 1));
        EXPECT_TRUE(grows) << c[0];
    }
}

TEST(Sec_Planner, best_first_matches_enumeration_on_random_towers) {
    // Random small scenes of stacked objects: the best-first answer equals the best of the full tree.
    Ontology o = loadTestOntology();
    cv::RNG rng(3);
    for (int trial = 0; trial < 12; ++trial) {
        int n = 5 + trial % 2;
        std::string text = "objects: [table";
        for (int i = 1; i < n; ++i) text += ", o" + std::to_string(i);
        text += "]\nsupports: [table]\ntouching: [";
        for (int i = 1; i < n; ++i) {
            int below = rng.uniform(0, i);  // each object stands on the table or an earlier object
            text += std::string(i > 1 ? ", " : "") + "\"" +
                    (below ? "o" + std::to_string(below) : std::string("table")) + " o" + std::to_string(i) + "\"";
        }
        text += "]\n";
        Scene s = parseScene(text, "random");
        Goal goal = parseGoal("pick_and_place o1 o2", s, o);
        PlannerOptions opt;
        opt.maxLength = 4;
        opt.listAll = true;
        PlanResult all = planSec(s, o, goal, opt);
        opt.listAll = false;
        PlanResult best = planSec(s, o, goal, opt);
        ASSERT_EQ(all.found(), best.found()) << text;
        if (!all.found()) continue;
        EXPECT_EQ(stepsOf(s, o, all.plans.front()), stepsOf(s, o, best.plans.front())) << text;
        EXPECT_EQ(all.plans.front().relationChanges, best.plans.front().relationChanges);
    }
}

TEST(Sec_Planner, goal_parsing_rejects_bad_input) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { parseGoal("fly red_apple", s, o); }).find("'fly'"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { parseGoal("pick_and_place pear plate", s, o); }).find("'pear'"));
    EXPECT_NE(std::string::npos,
              cvErrorMessage([&] { parseGoal("pick_and_place red_apple", s, o); }).find("secondary"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { parseGoal("push red_apple plate", s, o); }).find("'plate'"));
    EXPECT_NE(std::string::npos, cvErrorMessage([&] { parseGoal("push", s, o); }).find("expected"));
}

TEST(Sec_Pddl, exports_domain_and_problem) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    std::string domain, problem;
    writePddl(s, o, parseGoal("pick_and_place cutting_board plate", s, o), domain, problem);
    EXPECT_NE(std::string::npos, domain.find("(define (domain sec)"));
    EXPECT_NE(std::string::npos, domain.find("(:action pick_and_place"));
    EXPECT_NE(std::string::npos, domain.find("(:action goal-pick_and_place"));
    EXPECT_EQ(std::string::npos, domain.find("(:action cut"));  // creates objects: not modelled
    EXPECT_NE(std::string::npos, problem.find("(on red_apple cutting_board)"));
    EXPECT_NE(std::string::npos, problem.find("(on cutting_board table)"));
    EXPECT_NE(std::string::npos, problem.find("(goal-secondary plate)"));
    // Balanced parentheses.
    for (const std::string* t : {&domain, &problem}) {
        int depth = 0;
        for (char c : *t) {
            depth += c == '(' ? 1 : c == ')' ? -1 : 0;
            ASSERT_GE(depth, 0);
        }
        EXPECT_EQ(0, depth);
    }
}

}  // namespace
}  // namespace opencv_test

namespace opencv_test {
namespace {

using namespace cv::sec;

TEST(Sec_Planner, budget_and_size_limits) {
    Ontology o = loadTestOntology();
    Scene s = makeClutteredScene(12, 3);
    Goal goal = parseGoal("pick_and_place board plate", s, o);
    PlannerOptions opt;
    opt.listAll = true;
    opt.maxNodes = 50;
    PlanResult r = planSec(s, o, goal, opt);
    EXPECT_TRUE(r.budgetExhausted);
    EXPECT_LE(r.storedNodes, 50u + 400u);  // the last expansion may add its children
    opt.listAll = false;
    opt.maxNodes = 200000;
    r = planSec(s, o, goal, opt);
    ASSERT_TRUE(r.found());
    EXPECT_FALSE(r.budgetExhausted);
    EXPECT_EQ(4u, r.plans.front().steps.size());  // three piled objects, then the board
    EXPECT_EQ(3u, r.expandedNodes);
    // The memory budget counts the stored tree: a tiny one stops after the first expansion.
    opt.maxMemoryBytes = 1;
    r = planSec(s, o, goal, opt);
    EXPECT_TRUE(r.budgetExhausted);
    EXPECT_FALSE(r.found());
    EXPECT_EQ(0u, r.expandedNodes);
    Scene big = makeClutteredScene(kMaxPlannerObjects + 1, 1);
    std::string msg = cvErrorMessage([&] { planSec(big, o, parseGoal("pick_and_place board plate", big, o)); });
    EXPECT_NE(std::string::npos, msg.find("at most")) << msg;
    EXPECT_THROW(makeClutteredScene(3, 1), cv::Exception);
}

TEST(Sec_Planner, plan_length_and_memory_budget_are_range_checked_naming_the_limit) {
    Ontology o = loadTestOntology();
    Scene s = loadTestScene("scenario2_pick_and_place.yml");
    const Goal goal = parseGoal("pick_and_place cutting_board plate", s, o);
    PlannerOptions opt;
    opt.maxLength = kMaxPlanLength;  // the limit itself is accepted and finds the 3-step plan
    PlanResult r = planSec(s, o, goal, opt);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(3u, r.plans.front().steps.size());
    opt.maxLength = kMaxPlanLength + 1;
    std::string msg = cvErrorMessage([&] { planSec(s, o, goal, opt); });
    EXPECT_NE(std::string::npos, msg.find("kMaxPlanLength=64")) << msg;
    EXPECT_NE(std::string::npos, msg.find("got 65")) << msg;
    opt.maxLength = 5;
    opt.maxMemoryBytes = 0;
    msg = cvErrorMessage([&] { planSec(s, o, goal, opt); });
    EXPECT_NE(std::string::npos, msg.find("maxMemoryBytes")) << msg;
    // The defaults are the documented budget.
    const PlannerOptions defaults;
    EXPECT_EQ(200000u, defaults.maxNodes);
    EXPECT_EQ(size_t(256) << 20, defaults.maxMemoryBytes);
    EXPECT_EQ(5, defaults.maxLength);
}

TEST(Sec_Planner, plans_beyond_the_old_100_object_limit) {
    // 150 objects (the planner refused more than 100 before issue #14): four objects in two towers on the
    // board, so the plan lifts each top object, then its base, then the board (lower ids first, 3.3.3).
    Ontology o = loadTestOntology();
    Scene s = makeClutteredScene(150, 4, 5);
    PlanResult r = planSec(s, o, parseGoal("pick_and_place board plate", s, o));
    ASSERT_TRUE(r.found());
    EXPECT_FALSE(r.budgetExhausted);
    EXPECT_EQ(4u, r.expandedNodes);
    std::vector<std::string> expected{"pick_and_place pile_1 table", "pick_and_place pile_0 table",
                                      "pick_and_place pile_3 table", "pick_and_place pile_2 table",
                                      "pick_and_place board plate"};
    EXPECT_EQ(expected, stepsOf(s, o, r.plans.front()));
    EXPECT_EQ(10, r.plans.front().relationChanges);  // each step: one T ends, one begins
}

}  // namespace
}  // namespace opencv_test
