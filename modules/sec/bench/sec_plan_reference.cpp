// Writes the planner's answers on generated scenes as a C++ table (modules/sec/test/plan_reference.inc).
// Run once with the planner as it was before the indexed planner of issue #14 (commit 1921e62) so that the
// test test_plan_reference.cpp checks the new planner returns exactly the same plans, node counts included.
// Run: sec_plan_reference [ontology.yml] > plan_reference.inc
#include <opencv2/sec.hpp>

#include <cstdio>
#include <string>
#include <vector>

using namespace cv::sec;

namespace {

// Steps named in the scene each one is applied to (pieces get their names on the way).
std::string planText(const Scene& scene, const Ontology& ontology, const Plan& plan) {
    std::string text;
    for (const std::string& step : formatPlan(scene, ontology, plan)) text += (text.empty() ? "" : "; ") + step;
    return text;
}

struct Case {
    int objects, piled;
    unsigned seed;
    std::string goal;
    int maxLength;
    bool listAll;
    size_t maxNodes;
    std::string sceneText;  // a random scene (formatScene()), or "" for makeClutteredScene(objects, piled, seed)
};

// Random small scenes: T relations drawn at random (so towers, sides, several supports, objects touching
// nothing), sometimes an absent object (pour's hidden load).
Scene randomScene(cv::RNG& rng) {
    const int n = rng.uniform(3, 10);
    Scene s;
    for (int i = 0; i < n; ++i) s.objects.push_back(Object());
    for (int i = 0; i < n; ++i) {
        s.objects[i].id = i;
        s.objects[i].name = "o" + std::to_string(i);
    }
    s.supports = {0};
    if (n > 5 && rng.uniform(0, 3) == 0) s.supports.push_back(1);
    s.sem = SemanticEventMatrix(n);
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (rng.uniform(0, 10) < 3) s.sem.set(i, j, REL_TOUCHING);
    if (rng.uniform(0, 3) == 0)
        for (int j = 0; j < n - 1; ++j) s.sem.set(n - 1, j, REL_ABSENT);
    return s;
}

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : std::string(1, c);
    return out;
}

void emit(const Case& c, const Ontology& ontology) {
    Scene scene =
        c.sceneText.empty() ? makeClutteredScene(c.objects, c.piled, c.seed) : parseScene(c.sceneText, "random");
    Goal goal;
    try {
        goal = parseGoal(c.goal, scene, ontology);
    } catch (const cv::Exception&) {
        return;  // a random goal naming an object the scene lacks
    }
    PlannerOptions options;
    options.maxLength = c.maxLength;
    options.listAll = c.listAll;
    options.maxNodes = c.maxNodes;
    PlanResult r = planSec(scene, ontology, goal, options);
    std::string plans;
    for (size_t k = 0; k < r.plans.size() && k < 3; ++k)
        plans += (k ? " | " : "") + planText(scene, ontology, r.plans[k]) + " (" +
                 std::to_string(r.plans[k].relationChanges) + ")";
    std::printf("{%d, %d, %uu, \"%s\", %d, %s, %zu, \"%s\", %zu, %zu, %zu, %s, \"%s\"},\n", c.objects, c.piled, c.seed,
                c.goal.c_str(), c.maxLength, c.listAll ? "true" : "false", c.maxNodes, plans.c_str(), r.plans.size(),
                r.expandedNodes, r.storedNodes, r.budgetExhausted ? "true" : "false", escaped(c.sceneText).c_str());
    std::fflush(stdout);
}

std::vector<Case> cases(const Ontology& ontology) {
    std::vector<Case> out;
    for (int objects : {10, 20, 30, 50, 75, 100})
        for (unsigned seed : {1u, 2u, 3u})
            out.push_back({objects, 4, seed, "pick_and_place board plate", 5, false, 200000, ""});
    for (int piled : {0, 1, 2, 3, 5, 6})
        out.push_back({40, piled, 7u, "pick_and_place board plate", 8, false, 200000, ""});
    // Random goals of the structure-changing actions on small scenes (every effect kind, found or not).
    const char* actions[] = {"pick_and_place", "put_on_top",   "push_on_top", "take_down", "push_down", "push_apart",
                             "push_together",  "push_from_to", "cut",         "chop",      "pour"};
    cv::RNG rng(14);
    for (int k = 0; k < 60; ++k) {
        int objects = 8 + 4 * (k % 3);
        unsigned seed = 10u + (unsigned)k;
        Scene s = makeClutteredScene(objects, 2, seed);
        std::string action = actions[rng.uniform(0, (int)(sizeof(actions) / sizeof(actions[0])))];
        const ActionDefinition& def = ontology.actions()[ontology.find(action)];
        std::string goal = action + " " + s.name(rng.uniform(1, objects));
        if (def.needsPrimary && def.needsSecondary) goal += " " + s.name(rng.uniform(0, objects));
        if (def.needsSecondary) goal += " " + s.name(rng.uniform(0, objects));
        out.push_back({objects, 2, seed, goal, 3, false, 200000, ""});
    }
    // Random scenes, random goals of any action (most are not reachable), best-first and the full tree.
    cv::RNG sceneRng(1714);
    for (int k = 0; k < 60; ++k) {
        Scene s = randomScene(sceneRng);
        const ActionDefinition& def = ontology.actions()[sceneRng.uniform(0, (int)ontology.actions().size())];
        std::string goal = def.name + " " + s.name(sceneRng.uniform(0, s.size()));
        if (def.needsPrimary && def.needsSecondary) goal += " " + s.name(sceneRng.uniform(0, s.size()));
        if (def.needsSecondary) goal += " " + s.name(sceneRng.uniform(0, s.size()));
        out.push_back({s.size(), 0, 0u, goal, 4, false, 20000, formatScene(s)});
        out.push_back({s.size(), 0, 0u, goal, 3, true, 3000, formatScene(s)});
    }
    // The full tree on small scenes, and the node budget.
    for (int objects : {5, 6, 8}) out.push_back({objects, 1, 1u, "pick_and_place board plate", 4, true, 2000000, ""});
    out.push_back({12, 3, 1u, "pick_and_place board plate", 5, true, 50, ""});
    out.push_back({30, 4, 1u, "pick_and_place board plate", 5, false, 3000, ""});
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::string ontologyPath = argc > 1 ? argv[1] : std::string(SEC_DEFAULT_DATA_DIR) + "/ontology.yml";
    Ontology ontology = Ontology::load(ontologyPath);
    std::printf(
        "// Generated by sec_plan_reference (modules/sec/bench) with the planner of commit 1921e62.\n"
        "// objects, piled, seed, goal, maxLength, listAll, maxNodes, first plans (relation changes),\n"
        "// plans listed, expanded nodes, stored nodes, budget exhausted, random scene (or \"\")\n");
    for (const Case& c : cases(ontology)) emit(c, ontology);
    return 0;
}
