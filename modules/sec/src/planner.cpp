// SEC planner: tree search over simulated SEMs (thesis 3.2.6, Fig. 3.12).
#include "precomp.hpp"
#include <array>
#include <chrono>
#include <queue>
#include <unordered_map>

namespace cv {
namespace sec {

namespace {

// Tie-break of one step: lower object ids first (3.3.3: "the red apple is removed first as it has a lower
// object identifier"), then the action's priority and index.
typedef std::array<int, 5> StepKey;
typedef std::vector<StepKey> PathKey;

StepKey stepKey(const PlanStep& s, const Ontology& ontology)
{
    return {s.roles.main, s.roles.secondary, s.roles.primary, ontology.actions()[s.action].priority, s.action};
}

// Ranking of 3.2.6: number of actions, then total relation changes, then the ids of the steps.
struct Cost {
    int actions = 0;
    int changes = 0;
    PathKey key;
    bool operator<(const Cost& o) const
    {
        if (actions != o.actions)
            return actions < o.actions;
        if (changes != o.changes)
            return changes < o.changes;
        return key < o.key;
    }
};

struct Node {
    SemanticEventMatrix sem;
    int parent = -1;
    PlanStep step;       // the action that led here (none for the root)
    Cost cost;           // preparation actions so far
    Cost bound;          // lower bound on any solution below this node
};

struct Child {
    PlanStep step;
    SemanticEventMatrix sem;
    int changes;
    std::vector<int> levels;  // objectLevels() of the child, computed once for the hanging check
};

struct Solution {
    Cost cost;
    int node;
    PlanStep goalStep;
};

std::string semKey(const SemanticEventMatrix& sem)
{
    return std::string(sem.data().begin(), sem.data().end());
}

class Search {
public:
    Search(const Scene& scene, const Ontology& ontology, const Goal& goal, const PlannerOptions& options)
        : ontology_(ontology), goal_(goal), options_(options), work_(scene)
    {
        for (size_t a = 0; a < ontology.actions().size(); ++a) {
            const ActionDefinition& def = ontology.actions()[a];
            if (def.changesStructure && !def.needsHighLevel)
                expandable_.push_back((int)a);  // 3.2.6: only structure-changing actions expand the tree
        }
        towerBound_ = towerBoundIsValid();
        minLeaveChanges_ = minLeaveChanges();
        goalMinChanges_ = goalMinChanges();
    }

    PlanResult run()
    {
        auto t0 = std::chrono::steady_clock::now();
        PlanResult result;
        Node root;
        root.sem = work_.sem;
        nodes_.push_back(root);
        if (options_.listAll)
            enumerate(result);
        else
            bestFirst(result);
        result.expandedNodes = expanded_;
        result.storedNodes = nodes_.size();
        result.budgetExhausted = budgetExhausted_;
        std::sort(solutions_.begin(), solutions_.end(),
                  [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
        for (const Solution& s : solutions_)
            result.plans.push_back(toPlan(s));
        result.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return result;
    }

private:
    // The planner's scene: base objects plus placeholders for pieces created on a branch.
    void load(const SemanticEventMatrix& sem, const std::vector<int>* levels = nullptr)
    {
        work_.sem = sem;
        while (work_.size() < sem.size()) {
            Object o;
            o.id = work_.size();
            o.name = "piece" + std::to_string(o.id);
            work_.objects.push_back(o);
        }
        work_.objects.resize(sem.size());
        levels_ = levels ? *levels : objectLevels(work_);
    }

    // The lower bound (see planSec()) holds only if no expandable action can lift a main with something
    // on top, and joining a secondary without lifting main keeps main on its support (levels of objects
    // that do not move never decrease).
    bool towerBoundIsValid() const
    {
        for (int a : expandable_) {
            const ActionDefinition& def = ontology_.actions()[a];
            if (def.preMain & structureBit(STRUCT_TOWER))
                return false;
            if (def.effect.attachSecondary && def.effect.detach != ActionEffect::DETACH_ALL && !def.sameSupport)
                return false;
            // (detach-primary actions never separate main from what it lies on: evaluateAffordance() asks the
            // primary to be beside main, so only a detach-all action with main X takes X off a pile.)
        }
        return true;
    }

    // Objects piled on @p object (higher and touching, transitively).
    void collectAbove(int object, std::vector<char>& mark) const
    {
        for (int j = 0; j < work_.size(); ++j)
            if (j != object && !mark[j] && levels_[j] > levels_[object] && work_.sem.at(object, j) == REL_TOUCHING) {
                mark[j] = 1;
                collectAbove(j, mark);
            }
    }

    // Fewest relation changes of an action that lifts an object off a pile: detach all (>= 1, it touches what
    // it lies on) plus the attach to the secondary, if the action attaches.
    int minLeaveChanges() const
    {
        int best = 1 << 20;
        for (int a : expandable_) {
            const ActionEffect& e = ontology_.actions()[a].effect;
            if (e.detach == ActionEffect::DETACH_ALL)
                best = std::min(best, 1 + (e.attachSecondary ? 1 : 0));
        }
        return best == (1 << 20) ? 1 : best;
    }

    // Fewest relation changes of the goal action itself.
    int goalMinChanges() const
    {
        const ActionEffect& e = ontology_.actions()[goal_.action].effect;
        return (e.detach != ActionEffect::DETACH_NONE ? 1 : 0) + (e.attachSecondary ? 1 : 0);
    }

    int lowerBound(int& changes) const
    {
        changes = 1;
        if (!towerBound_)
            return 1;
        const ActionDefinition& g = ontology_.actions()[goal_.action];
        std::vector<char> mark(work_.size(), 0);
        int m = goal_.roles.main, s = goal_.roles.secondary;
        if (!(g.preMain & structureBit(STRUCT_TOWER)) && m >= 0 && m < work_.size() && levels_[m] > 0)
            collectAbove(m, mark);
        if (g.needsSecondary && g.secondaryRelevant && !(g.preSecondary & structureBit(STRUCT_TOWER)) && s >= 0 &&
            s < work_.size() && levels_[s] > 0)
            collectAbove(s, mark);
        int count = 0;
        for (char c : mark)
            count += c;
        changes = std::max(1, count * minLeaveChanges_);
        return std::max(1, count);
    }

    // Fig. 3.12 c): do the goal action's preconditions hold in the loaded scene? Binds a missing primary.
    bool goalHolds(PlanStep& step, int& changes) const
    {
        step.action = goal_.action;
        step.roles = goal_.roles;
        const ActionDefinition& def = ontology_.actions()[goal_.action];
        std::vector<int> primaries{goal_.roles.primary};
        if (def.needsPrimary && goal_.roles.primary < 0) {
            primaries.clear();
            for (int j = 0; j < work_.size(); ++j)
                if (j != goal_.roles.main && work_.sem.at(goal_.roles.main, j) == REL_TOUCHING)
                    primaries.push_back(j);
        }
        for (int p : primaries) {
            step.roles.primary = p;
            if (evaluateAffordance(work_, def, step.roles, levels_).status == AFFORD_ALLOWED) {
                changes = relationChanges(work_.sem, detail::applyEffect(work_.sem, levels_, def.effect, step.roles));
                return true;
            }
        }
        return false;
    }

    // Fig. 3.12 d): every allowed binding of every structure-changing action, simulated; children giving the
    // same SEM are merged (the lowest step key is kept).
    std::vector<Child> children() const
    {
        std::unordered_map<std::string, size_t> seen;
        std::vector<Child> out;
        const int n = work_.size();
        std::vector<StructureSet> around(n, 0);
        for (int i = 0; i < n; ++i)
            for (const Subgraph& g : decomposeAround(work_, i, levels_))
                around[i] |= structureBit(g.type);
        for (int a : expandable_) {
            const ActionDefinition& def = ontology_.actions()[a];
            for (int m = 0; m < n; ++m) {
                if (levels_[m] <= 0 || (around[m] & ~def.preMain) != 0)
                    continue;
                std::vector<int> primaries{-1}, secondaries{-1};
                if (def.needsPrimary) {
                    primaries.clear();
                    for (int j = 0; j < n; ++j)
                        if (j != m && work_.sem.at(m, j) == REL_TOUCHING)
                            primaries.push_back(j);
                }
                if (def.needsSecondary) {
                    secondaries.clear();
                    for (int j = 0; j < n; ++j)
                        if (j != m && levels_[j] >= 0 && work_.sem.at(m, j) != REL_TOUCHING &&
                            (!def.secondaryRelevant || work_.isSupport(j) || (around[j] & ~def.preSecondary) == 0))
                            secondaries.push_back(j);
                }
                for (int p : primaries)
                    for (int s : secondaries)
                        addChild(a, m, p, s, seen, out);
            }
        }
        return out;
    }

    void addChild(int a, int m, int p, int s, std::unordered_map<std::string, size_t>& seen, std::vector<Child>& out) const
    {
        const ActionDefinition& def = ontology_.actions()[a];
        PlanStep step;
        step.action = a;
        step.roles.main = m;
        step.roles.primary = p;
        step.roles.secondary = s;
        if (evaluateAffordance(work_, def, step.roles, levels_).status != AFFORD_ALLOWED)
            return;
        SemanticEventMatrix next = detail::applyEffect(work_.sem, levels_, def.effect, step.roles);
        if (next == work_.sem)
            return;  // no relation changes: the SEM would repeat (a loop of length one)
        std::vector<int> after;
        if (leavesHanging(next, after))
            return;  // an object would float: not a scene the SEC level describes (3.2.4)
        std::string key = semKey(next);
        auto it = seen.find(key);
        if (it != seen.end()) {
            if (stepKey(step, ontology_) < stepKey(out[it->second].step, ontology_))
                out[it->second].step = step;
            return;
        }
        seen[key] = out.size();
        out.push_back(Child{step, next, relationChanges(work_.sem, next), after});
    }

    bool leavesHanging(const SemanticEventMatrix& next, std::vector<int>& after) const
    {
        Scene probe;
        probe.supports = work_.supports;
        probe.sem = next;
        probe.objects.resize(next.size());
        after = objectLevels(probe);
        for (int i = 0; i < work_.size(); ++i)
            if (levels_[i] >= 0 && after[i] < 0)
                return true;
        return false;
    }

    Cost extend(const Cost& c, const PlanStep& step, int changes) const
    {
        Cost e = c;
        e.actions += 1;
        e.changes += changes;
        e.key.push_back(stepKey(step, ontology_));
        return e;
    }

    bool onBranch(int node, const SemanticEventMatrix& sem) const
    {
        for (int i = node; i >= 0; i = nodes_[i].parent)
            if (nodes_[i].sem == sem)
                return true;
        return false;
    }

    bool mayExpand(const Node& node) const
    {
        // A plan is the preparation steps plus the goal action; branches longer than maxLength are cut (e).
        return node.cost.actions + 1 < options_.maxLength;
    }

    bool spendBudget()
    {
        size_t semBytes = (size_t)work_.size() * work_.size();
        if (nodes_.size() >= options_.maxNodes || nodes_.size() * semBytes >= options_.maxMemoryBytes) {
            budgetExhausted_ = true;
            return false;
        }
        ++expanded_;
        return true;
    }

    void recordIfGoal(int node, bool& isGoal)
    {
        PlanStep step;
        int changes = 0;
        isGoal = goalHolds(step, changes);
        if (isGoal)
            solutions_.push_back(Solution{extend(nodes_[node].cost, step, changes), node, step});
    }

    // listAll: the thesis tree, depth first; loops (a SEM repeated on the branch) and long branches are cut.
    void enumerate(PlanResult&)
    {
        std::vector<int> stack{0};
        while (!stack.empty() && !budgetExhausted_) {
            int i = stack.back();
            stack.pop_back();
            load(nodes_[i].sem);
            bool isGoal = false;
            recordIfGoal(i, isGoal);
            if (isGoal || !mayExpand(nodes_[i]) || !spendBudget())
                continue;
            std::vector<Child> kids = children();
            for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
                if (onBranch(i, it->sem))
                    continue;
                Node child;
                child.sem = it->sem;
                child.parent = i;
                child.step = it->step;
                child.cost = extend(nodes_[i].cost, it->step, it->changes);
                nodes_.push_back(child);
                stack.push_back((int)nodes_.size() - 1);
            }
        }
    }

    // Best plan: the same tree, best-first on the lower bound; a SEM reached again by a worse-ranked
    // branch is not expanded again (its subtree is the same, so it cannot rank better).
    void bestFirst(PlanResult&)
    {
        auto worse = [this](int a, int b) { return nodes_[b].bound < nodes_[a].bound; };
        std::priority_queue<int, std::vector<int>, decltype(worse)> open(worse);
        std::unordered_map<std::string, int> bestAt;
        load(nodes_[0].sem);
        bool isGoal = false;
        recordIfGoal(0, isGoal);
        if (isGoal)
            return;
        setBound(0);
        bestAt[semKey(nodes_[0].sem)] = 0;
        open.push(0);
        while (!open.empty()) {
            int i = open.top();
            open.pop();
            if (!solutions_.empty() && !(nodes_[i].bound < solutions_.front().cost))
                break;  // nothing left can rank better
            if (bestAt[semKey(nodes_[i].sem)] != i || !mayExpand(nodes_[i]))
                continue;
            if (!spendBudget())
                break;
            load(nodes_[i].sem);
            for (const Child& kid : children()) {
                Cost cost = extend(nodes_[i].cost, kid.step, kid.changes);
                std::string key = semKey(kid.sem);
                auto it = bestAt.find(key);
                if (it != bestAt.end() && !(cost < nodes_[it->second].cost))
                    continue;  // loop or transposition
                Node child;
                child.sem = kid.sem;
                child.parent = i;
                child.step = kid.step;
                child.cost = cost;
                nodes_.push_back(child);
                int c = (int)nodes_.size() - 1;
                bestAt[key] = c;
                load(child.sem, &kid.levels);
                recordIfGoal(c, isGoal);
                if (isGoal) {
                    keepBestSolution();
                    continue;
                }
                setBound(c);
                open.push(c);
            }
        }
    }

    void keepBestSolution()
    {
        auto best = std::min_element(solutions_.begin(), solutions_.end(),
                                     [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
        Solution keep = *best;
        solutions_.assign(1, keep);
    }

    // Needs the node loaded: bound = (actions + h + goal, changes + hc + goal's minimum, key). Every
    // remaining preparation action changes at least one relation; each piled object is lifted by its own
    // action costing at least minLeaveChanges.
    void setBound(int i)
    {
        int hc = 1;
        int h = lowerBound(hc);
        Node& n = nodes_[i];
        n.bound = n.cost;
        n.bound.actions += h + 1;
        n.bound.changes += hc + goalMinChanges_;
    }

    Plan toPlan(const Solution& s) const
    {
        Plan plan;
        for (int i = s.node; i > 0; i = nodes_[i].parent)
            plan.steps.push_back(nodes_[i].step);
        std::reverse(plan.steps.begin(), plan.steps.end());
        plan.steps.push_back(s.goalStep);
        plan.relationChanges = s.cost.changes;
        return plan;
    }

    const Ontology& ontology_;
    Goal goal_;
    PlannerOptions options_;
    Scene work_;
    std::vector<int> levels_;
    std::vector<int> expandable_;
    bool towerBound_ = false;
    int minLeaveChanges_ = 1;
    int goalMinChanges_ = 0;
    std::vector<Node> nodes_;
    std::vector<Solution> solutions_;
    size_t expanded_ = 0;
    bool budgetExhausted_ = false;
};

void checkGoal(const Scene& scene, const Ontology& ontology, const Goal& goal)
{
    if (goal.action < 0 || goal.action >= (int)ontology.actions().size())
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: goal action index %d out of range", goal.action));
    const RoleBinding& r = goal.roles;
    for (int id : {r.main, r.primary, r.secondary})
        if (id < -1 || id >= scene.size())
            CV_Error(cv::Error::StsBadArg, cv::format("planSec: goal object id %d out of range [0, %d)", id, scene.size()));
    if (r.main < 0)
        CV_Error(cv::Error::StsBadArg, "planSec: the goal has no main object");
    const ActionDefinition& def = ontology.actions()[goal.action];
    if (def.needsSecondary && r.secondary < 0)
        CV_Error(cv::Error::StsBadArg, "planSec: goal action '" + def.name + "' needs a secondary object");
}

}  // namespace

PlanResult planSec(const Scene& scene, const Ontology& ontology, const Goal& goal, const PlannerOptions& options)
{
    checkGoal(scene, ontology, goal);
    if (options.maxLength < 1)
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: maxLength must be >= 1, got %d", options.maxLength));
    if (options.maxNodes < 1)
        CV_Error(cv::Error::StsBadArg, "planSec: maxNodes must be >= 1");
    if (scene.size() > kMaxPlannerObjects)
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: the scene has %d objects, the planner handles at most %d",
                                                  scene.size(), kMaxPlannerObjects));
    Search search(scene, ontology, goal, options);
    return search.run();
}

std::vector<Scene> predictScenes(const Scene& scene, const Ontology& ontology, const Plan& plan)
{
    std::vector<Scene> out;
    Scene current = scene;
    for (const PlanStep& s : plan.steps) {
        if (s.action < 0 || s.action >= (int)ontology.actions().size())
            CV_Error(cv::Error::StsBadArg, cv::format("predictScenes: action index %d out of range", s.action));
        current = simulateAction(current, ontology.actions()[s.action], s.roles);
        out.push_back(current);
    }
    return out;
}

std::string formatStep(const PlanStep& step, const Scene& scene, const Ontology& ontology)
{
    std::string text = ontology.actions().at(step.action).name + " " + scene.name(step.roles.main);
    if (step.roles.primary >= 0 && ontology.actions()[step.action].needsPrimary)
        text += " " + scene.name(step.roles.primary);
    if (step.roles.secondary >= 0)
        text += " " + scene.name(step.roles.secondary);
    return text;
}

Goal parseGoal(const std::string& text, const Scene& scene, const Ontology& ontology)
{
    std::vector<std::string> words = detail::splitWords(text);
    const std::string where = "goal '" + text + "'";
    if (words.size() < 2)
        CV_Error(cv::Error::StsBadArg, where + ": expected \"<action> <main> [<secondary>]\"");
    Goal goal;
    goal.action = ontology.find(words[0]);
    if (goal.action < 0)
        CV_Error(cv::Error::StsBadArg, where + ": unknown action '" + words[0] + "'");
    const ActionDefinition& def = ontology.actions()[goal.action];
    goal.roles.main = scene.require(words[1], where);
    // Role order after main: primary (if the action has one and a secondary too, or if given), secondary.
    size_t next = 2;
    if (def.needsPrimary && (def.needsSecondary ? words.size() > 3 : words.size() > 2))
        goal.roles.primary = scene.require(words[next++], where);
    if (def.needsSecondary) {
        if (next >= words.size())
            CV_Error(cv::Error::StsBadArg, where + ": action '" + def.name + "' needs a secondary object");
        goal.roles.secondary = scene.require(words[next++], where);
    }
    if (next < words.size())
        CV_Error(cv::Error::StsBadArg, where + ": unexpected word '" + words[next] + "'");
    return goal;
}

std::string formatGoal(const Goal& goal, const Scene& scene, const Ontology& ontology)
{
    PlanStep step;
    step.action = goal.action;
    step.roles = goal.roles;
    return formatStep(step, scene, ontology);
}

}  // namespace sec
}  // namespace cv
