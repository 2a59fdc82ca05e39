// SEC planner: tree search over simulated SEMs (thesis 3.2.6, Fig. 3.12).
#include "precomp.hpp"
#include "affordance_check.hpp"
#include "effect.hpp"
#include "search_state.hpp"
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

StepKey stepKey(const PlanStep& s, const Ontology& ontology) {
    return {s.roles.main, s.roles.secondary, s.roles.primary, ontology.actions()[s.action].priority, s.action};
}

// Ranking of 3.2.6: number of actions, then total relation changes, then the ids of the steps.
struct Cost {
    int actions = 0;
    int changes = 0;
    PathKey key;
    bool operator<(const Cost& o) const {
        if (actions != o.actions) return actions < o.actions;
        if (changes != o.changes) return changes < o.changes;
        return key < o.key;
    }
};

using detail::ChangeList;
using detail::RelationChange;
using detail::SearchBase;
using detail::SearchView;

// A tree node: the scene is stored as its changes against the root (sorted, few), not as a SEM.
struct Node {
    int parent = -1;
    PlanStep step;        // the action that led here (none for the root)
    Cost cost;            // preparation actions so far
    Cost bound;           // lower bound on any solution below this node
    int size = 0;         // objects (pieces add some)
    ChangeList fromRoot;  // relations that differ from the root's (from = the root's value)
    uint64_t hash = 0;    // of (size, fromRoot)
};

// A child of the expanded node: its changes against that node, and what its scene gives (Fig. 3.12 c:
// is it a solution; else the lower bound below it), evaluated once when the child is made.
struct Child {
    PlanStep step;
    ChangeList changes;
    int size = 0;
    bool isGoal = false;
    PlanStep goalStep;    // the goal action with its primary bound, if isGoal
    int goalChanges = 0;  // relation changes of the goal action, if isGoal
    int h = 0, hc = 0;    // lowerBound() of the child, if not isGoal
};

struct Solution {
    Cost cost;
    int node;
    PlanStep goalStep;
};

uint64_t mix(uint64_t h, uint64_t v) { return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)); }

uint64_t stateHash(int size, const ChangeList& fromRoot) {
    uint64_t h = mix(0, (uint64_t)size);
    for (const RelationChange& c : fromRoot) h = mix(h, ((uint64_t)c.i << 34) ^ ((uint64_t)c.j << 2) ^ c.to);
    return h;
}

// The root-relative changes after applying @p step (changes against the parent) to @p parent.
ChangeList composeChanges(const ChangeList& parent, const ChangeList& step) {
    ChangeList out;
    out.reserve(parent.size() + step.size());
    size_t a = 0, b = 0;
    while (a < parent.size() || b < step.size()) {
        if (b == step.size() || (a < parent.size() && parent[a] < step[b])) {
            out.push_back(parent[a++]);
        } else if (a == parent.size() || step[b] < parent[a]) {
            out.push_back(step[b++]);  // untouched so far: its value before is the root's
        } else {
            RelationChange c = parent[a++];
            c.to = step[b++].to;
            if (c.to != c.from) out.push_back(c);
        }
    }
    return out;
}

class Search {
public:
    Search(const Scene& scene, const Ontology& ontology, const Goal& goal, const PlannerOptions& options)
        : ontology_(ontology), goal_(goal), options_(options), supports_(scene.supports) {
        for (size_t a = 0; a < ontology.actions().size(); ++a) {
            const ActionDefinition& def = ontology.actions()[a];
            if (def.changesStructure && !def.needsHighLevel)
                expandable_.push_back((int)a);  // 3.2.6: only structure-changing actions expand the tree
        }
        effectClass_.assign(ontology.actions().size(), -1);
        std::vector<std::array<int, 4>> effects;  // the distinct ActionEffects of the expandable actions
        for (int a : expandable_) {
            const ActionEffect& e = ontology.actions()[a].effect;
            std::array<int, 4> k{(int)e.detach, e.attachSecondary, e.createPiece, e.loadToSecondary};
            auto it = std::find(effects.begin(), effects.end(), k);
            effectClass_[a] = (int)(it - effects.begin());
            if (it == effects.end()) effects.push_back(k);
        }
        numEffectClasses_ = (int)effects.size();
        root_.load(supports_, scene.sem);
        towerBound_ = towerBoundIsValid();
        minLeaveChanges_ = minLeaveChanges();
        goalMinChanges_ = goalMinChanges();
    }

    PlanResult run() {
        auto t0 = std::chrono::steady_clock::now();
        PlanResult result;
        Node root;
        root.size = root_.sem.size();
        root.hash = stateHash(root.size, root.fromRoot);
        addNode(root);
        if (options_.listAll)
            enumerate();
        else
            bestFirst();
        result.expandedNodes = expanded_;
        result.storedNodes = nodes_.size();
        result.budgetExhausted = budgetExhausted_;
        std::sort(solutions_.begin(), solutions_.end(),
                  [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
        for (const Solution& s : solutions_) result.plans.push_back(toPlan(s));
        result.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return result;
    }

private:
    // Materialises node @p i as the base of the views of its children.
    void load(int i) {
        const Node& node = nodes_[i];
        SemanticEventMatrix sem = root_.sem;
        while (sem.size() < node.size) sem.addObject(REL_ABSENT);
        for (const RelationChange& c : node.fromRoot) sem.set(c.i, c.j, (Relation)c.to);
        work_.load(supports_, sem);
    }

    SearchView baseView() const { return SearchView(work_, nullptr, work_.sem.size(), &work_.levels); }

    // The lower bound (see planSec()) holds only if no expandable action can lift a main with something
    // on top, and joining a secondary without lifting main keeps main on its support (levels of objects
    // that do not move never decrease).
    bool towerBoundIsValid() const {
        for (int a : expandable_) {
            const ActionDefinition& def = ontology_.actions()[a];
            if (def.preMain & structureBit(STRUCT_TOWER)) return false;
            if (def.effect.attachSecondary && def.effect.detach != ActionEffect::DETACH_ALL && !def.sameSupport)
                return false;
            // (detach-primary actions never separate main from what it lies on: evaluateAffordance() asks the
            // primary to be beside main, so only a detach-all action with main X takes X off a pile.)
        }
        return true;
    }

    // Objects piled on @p object (higher and touching, transitively).
    static void collectAbove(const SearchView& v, int object, std::vector<char>& mark) {
        v.forEachTouching(object, [&](int j) {
            if (!mark[j] && v.level(j) > v.level(object)) {
                mark[j] = 1;
                collectAbove(v, j, mark);
            }
        });
    }

    // Fewest relation changes of an action that lifts an object off a pile: detach all (>= 1, it touches what
    // it lies on) plus the attach to the secondary, if the action attaches.
    int minLeaveChanges() const {
        int best = 1 << 20;
        for (int a : expandable_) {
            const ActionEffect& e = ontology_.actions()[a].effect;
            if (e.detach == ActionEffect::DETACH_ALL) best = std::min(best, 1 + (e.attachSecondary ? 1 : 0));
        }
        return best == (1 << 20) ? 1 : best;
    }

    // Fewest relation changes of the goal action itself.
    int goalMinChanges() const {
        const ActionEffect& e = ontology_.actions()[goal_.action].effect;
        return (e.detach != ActionEffect::DETACH_NONE ? 1 : 0) + (e.attachSecondary ? 1 : 0);
    }

    int lowerBound(const SearchView& v, int& changes) const {
        changes = 1;
        if (!towerBound_) return 1;
        const ActionDefinition& g = ontology_.actions()[goal_.action];
        std::vector<char> mark(v.size(), 0);
        int m = goal_.roles.main, s = goal_.roles.secondary;
        if (!(g.preMain & structureBit(STRUCT_TOWER)) && m >= 0 && m < v.size() && v.level(m) > 0)
            collectAbove(v, m, mark);
        if (g.needsSecondary && g.secondaryRelevant && !(g.preSecondary & structureBit(STRUCT_TOWER)) && s >= 0 &&
            s < v.size() && v.level(s) > 0)
            collectAbove(v, s, mark);
        int count = 0;
        for (char c : mark) count += c;
        changes = std::max(1, count * minLeaveChanges_);
        return std::max(1, count);
    }

    // The changes of applying @p def with @p roles in view @p v (levels @p levels).
    ChangeList effectChanges(const SearchView& v, const std::vector<int>& levels, const ActionDefinition& def,
                             const RoleBinding& roles, int& size) const {
        recorder_.reset(v);
        detail::applyEffectTo(recorder_, levels, def.effect, roles);
        return recorder_.take(size);
    }

    // Fig. 3.12 c): do the goal action's preconditions hold in view @p v? Binds a missing primary.
    bool goalHolds(const SearchView& v, const std::vector<int>& levels, PlanStep& step, int& changes) const {
        step.action = goal_.action;
        step.roles = goal_.roles;
        const ActionDefinition& def = ontology_.actions()[goal_.action];
        std::vector<int> primaries{goal_.roles.primary};
        if (def.needsPrimary && goal_.roles.primary < 0) {
            primaries.clear();
            v.forEachTouching(goal_.roles.main, [&](int j) { primaries.push_back(j); });
            std::sort(primaries.begin(), primaries.end());
        }
        for (int p : primaries) {
            step.roles.primary = p;
            if (detail::checkAffordance(v, def, step.roles) == detail::CHECK_OK) {
                int size = 0;
                changes = (int)effectChanges(v, levels, def, step.roles, size).size();
                return true;
            }
        }
        return false;
    }

    // Fig. 3.12 d): every allowed binding of every structure-changing action, simulated; children giving the
    // same SEM are merged (the lowest step key is kept).
    std::vector<Child> children() const {
        const SearchView v = baseView();
        const int n = v.size();
        EffectMemo effects(numEffectClasses_, n);
        SceneMemo scenes;
        std::vector<Child> out;
        const std::vector<StructureSet>& around = work_.structures;
        std::vector<int> primaries, secondaries;
        for (int a : expandable_) {
            const ActionDefinition& def = ontology_.actions()[a];
            for (int m = 0; m < n; ++m) {
                if (v.level(m) <= 0 || (around[m] & ~def.preMain) != 0) continue;
                primaries.assign(1, -1);
                secondaries.assign(1, -1);
                if (def.needsPrimary) {
                    primaries.clear();
                    v.forEachTouching(m, [&](int j) { primaries.push_back(j); });
                    std::sort(primaries.begin(), primaries.end());
                }
                if (def.needsSecondary) {
                    secondaries.clear();
                    for (int j = 0; j < n; ++j)
                        if (j != m && v.level(j) >= 0 && !v.touching(m, j) &&
                            (!def.secondaryRelevant || v.isSupport(j) || (around[j] & ~def.preSecondary) == 0))
                            secondaries.push_back(j);
                }
                for (int p : primaries)
                    for (int s : secondaries) addChild(v, a, m, p, s, effects, scenes, out);
            }
        }
        return out;
    }

    static constexpr size_t kHanging = (size_t)-1;   // an object would float
    static constexpr size_t kNoChange = (size_t)-2;  // the SEM would repeat
    static constexpr size_t kUnset = (size_t)-3;     // not computed yet

    // The scenes (change lists) reached in one expansion, found by hash and compared exactly: the index
    // of their child, or kHanging (whose lists are kept here; a child's are in the child).
    class SceneMemo {
    public:
        size_t find(int size, const ChangeList& changes, const std::vector<Child>& out) const {
            auto range = index_.equal_range(stateHash(size, changes));
            for (auto it = range.first; it != range.second; ++it) {
                const Entry& e = entries_[it->second];
                const bool same = e.result == kHanging ? e.size == size && e.changes == changes
                                                       : out[e.result].size == size && out[e.result].changes == changes;
                if (same) return e.result;
            }
            return kUnset;
        }
        void add(int size, const ChangeList& changes, size_t result) {
            index_.emplace(stateHash(size, changes), entries_.size());
            entries_.push_back(Entry{size, result == kHanging ? changes : ChangeList(), result});
        }

    private:
        struct Entry {
            int size;
            ChangeList changes;  // hanging entries only
            size_t result;
        };
        std::unordered_multimap<uint64_t, size_t> index_;
        std::vector<Entry> entries_;
    };

    // The changes of an effect depend on main and only on the roles the effect uses (detach primary: the
    // primary; attach and pour: the secondary), so the bindings of actions with the same effect share them.
    // The results of one expansion: dense over (effect class, main, the one role used), hashed when the
    // effect uses both roles.
    class EffectMemo {
    public:
        EffectMemo(int classes, int n) : n_(n), dense_((size_t)classes * n * (n + 1), kUnset) {}
        size_t& slot(int effectClass, const ActionEffect& e, const RoleBinding& r) {
            const bool usesPrimary = e.detach == ActionEffect::DETACH_PRIMARY;
            const bool usesSecondary = e.attachSecondary || e.loadToSecondary;
            if (usesPrimary && usesSecondary)
                return both_
                    .emplace(((uint64_t)effectClass << 42) | ((uint64_t)r.main << 21) |
                                 (uint64_t)(r.primary * (n_ + 1) + r.secondary + 1),
                             kUnset)
                    .first->second;
            const int role = usesPrimary ? r.primary : usesSecondary ? r.secondary : -1;
            return dense_[((size_t)effectClass * n_ + r.main) * (n_ + 1) + role + 1];
        }

    private:
        int n_;
        std::vector<size_t> dense_;
        std::unordered_map<uint64_t, size_t> both_;
    };

    // The child of one binding, or what it merges with: children giving the same SEM are merged, the lowest
    // step key is kept.
    void addChild(const SearchView& v, int a, int m, int p, int s, EffectMemo& effects, SceneMemo& scenes,
                  std::vector<Child>& out) const {
        const ActionDefinition& def = ontology_.actions()[a];
        PlanStep step;
        step.action = a;
        step.roles.main = m;
        step.roles.primary = p;
        step.roles.secondary = s;
        if (detail::checkAffordance(v, def, step.roles) != detail::CHECK_OK) return;
        size_t& known = effects.slot(effectClass_[a], def.effect, step.roles);
        if (known == kUnset)
            known = newChild(v, step, scenes, out);
        else
            mergeInto(known, step, out);
    }

    void mergeInto(size_t k, const PlanStep& step, std::vector<Child>& out) const {
        if (k != kHanging && k != kNoChange && stepKey(step, ontology_) < stepKey(out[k].step, ontology_))
            out[k].step = step;
    }

    size_t newChild(const SearchView& v, const PlanStep& step, SceneMemo& scenes, std::vector<Child>& out) const {
        int size = 0;
        ChangeList changes = effectChanges(v, work_.levels, ontology_.actions()[step.action], step.roles, size);
        if (changes.empty() && size == v.size()) return kNoChange;  // no relation changes: a loop of length one
        const size_t known = scenes.find(size, changes, out);
        if (known != kUnset) {
            mergeInto(known, step, out);
            return known;
        }
        const std::vector<int> after = SearchView::levelsAfter(work_, changes, size);
        for (int i = 0; i < v.size(); ++i)
            if (v.level(i) >= 0 && after[i] < 0) {
                scenes.add(size, changes, kHanging);  // not a scene the SEC level describes (3.2.4)
                return kHanging;
            }
        scenes.add(size, changes, out.size());
        Child kid;
        kid.step = step;
        kid.size = size;
        kid.changes = std::move(changes);
        const SearchView child(work_, &kid.changes, size, &after);
        kid.isGoal = goalHolds(child, after, kid.goalStep, kid.goalChanges);
        if (!kid.isGoal) kid.h = lowerBound(child, kid.hc);
        out.push_back(std::move(kid));
        return out.size() - 1;
    }

    Cost extend(const Cost& c, const PlanStep& step, int changes) const {
        Cost e = c;
        e.actions += 1;
        e.changes += changes;
        e.key.push_back(stepKey(step, ontology_));
        return e;
    }

    static bool sameScene(const Node& a, const Node& b) {
        return a.hash == b.hash && a.size == b.size && a.fromRoot == b.fromRoot;
    }

    bool onBranch(int node, const Node& probe) const {
        for (int i = node; i >= 0; i = nodes_[i].parent)
            if (sameScene(nodes_[i], probe)) return true;
        return false;
    }

    bool mayExpand(const Node& node) const {
        // A plan is the preparation steps plus the goal action; branches longer than maxLength are cut (e).
        return node.cost.actions + 1 < options_.maxLength;
    }

    bool spendBudget() {
        if (nodes_.size() >= options_.maxNodes || storedBytes_ >= options_.maxMemoryBytes) {
            budgetExhausted_ = true;
            return false;
        }
        ++expanded_;
        return true;
    }

    int addNode(Node node) {
        storedBytes_ += sizeof(Node) + node.fromRoot.capacity() * sizeof(RelationChange) +
                        node.cost.key.capacity() * sizeof(StepKey);
        nodes_.push_back(std::move(node));
        return (int)nodes_.size() - 1;
    }

    // The node a child becomes (its changes composed with the parent's).
    Node childNode(int parent, const Child& kid) const {
        Node child;
        child.parent = parent;
        child.step = kid.step;
        child.size = kid.size;
        child.fromRoot = composeChanges(nodes_[parent].fromRoot, kid.changes);
        child.hash = stateHash(child.size, child.fromRoot);
        child.cost = extend(nodes_[parent].cost, kid.step, (int)kid.changes.size());
        return child;
    }

    void recordIfGoal(int node, const SearchView& v, const std::vector<int>& levels, bool& isGoal) {
        PlanStep step;
        int changes = 0;
        isGoal = goalHolds(v, levels, step, changes);
        if (isGoal) solutions_.push_back(Solution{extend(nodes_[node].cost, step, changes), node, step});
    }

    // listAll: the thesis tree, depth first; loops (a SEM repeated on the branch) and long branches are cut.
    void enumerate() {
        std::vector<int> stack{0};
        while (!stack.empty() && !budgetExhausted_) {
            int i = stack.back();
            stack.pop_back();
            load(i);
            bool isGoal = false;
            recordIfGoal(i, baseView(), work_.levels, isGoal);
            if (isGoal || !mayExpand(nodes_[i]) || !spendBudget()) continue;
            std::vector<Child> kids = children();
            for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
                Node child = childNode(i, *it);
                if (!onBranch(i, child)) stack.push_back(addNode(std::move(child)));
            }
        }
    }

    // Transposition table: the best-ranked node reaching the scene of @p probe, or nullptr.
    int* bestAt(const Node& probe) {
        auto range = bestAt_.equal_range(probe.hash);
        for (auto it = range.first; it != range.second; ++it)
            if (sameScene(nodes_[it->second], probe)) return &it->second;
        return nullptr;
    }

    // Best plan: the same tree, best-first on the lower bound; a SEM reached again by a worse-ranked
    // branch is not expanded again (its subtree is the same, so it cannot rank better).
    void bestFirst() {
        auto worse = [this](int a, int b) { return nodes_[b].bound < nodes_[a].bound; };
        std::priority_queue<int, std::vector<int>, decltype(worse)> open(worse);
        load(0);
        bool isGoal = false;
        recordIfGoal(0, baseView(), work_.levels, isGoal);
        if (isGoal) return;
        int hc = 1;
        int h = lowerBound(baseView(), hc);
        setBound(0, h, hc);
        bestAt_.emplace(nodes_[0].hash, 0);
        open.push(0);
        while (!open.empty()) {
            int i = open.top();
            open.pop();
            if (!solutions_.empty() && !(nodes_[i].bound < solutions_.front().cost))
                break;  // nothing left can rank better
            if (*bestAt(nodes_[i]) != i || !mayExpand(nodes_[i])) continue;
            if (!spendBudget()) break;
            load(i);
            for (const Child& kid : children()) {
                Node child = childNode(i, kid);
                int* known = bestAt(child);
                if (known && !(child.cost < nodes_[*known].cost)) continue;  // loop or transposition
                int c = addNode(std::move(child));
                if (known)
                    *known = c;
                else
                    bestAt_.emplace(nodes_[c].hash, c);
                if (kid.isGoal) {
                    solutions_.push_back(
                        Solution{extend(nodes_[c].cost, kid.goalStep, kid.goalChanges), c, kid.goalStep});
                    keepBestSolution();
                    continue;
                }
                setBound(c, kid.h, kid.hc);
                open.push(c);
            }
        }
    }

    void keepBestSolution() {
        auto best = std::min_element(solutions_.begin(), solutions_.end(),
                                     [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
        Solution keep = *best;
        solutions_.assign(1, keep);
    }

    // bound = (actions + h + goal, changes + hc + goal's minimum, key) with h, hc the lowerBound() of the
    // node's scene. Every remaining preparation action changes at least one relation; each piled object is
    // lifted by its own action costing at least minLeaveChanges.
    void setBound(int i, int h, int hc) {
        Node& n = nodes_[i];
        n.bound = n.cost;
        n.bound.actions += h + 1;
        n.bound.changes += hc + goalMinChanges_;
    }

    Plan toPlan(const Solution& s) const {
        Plan plan;
        for (int i = s.node; i > 0; i = nodes_[i].parent) plan.steps.push_back(nodes_[i].step);
        std::reverse(plan.steps.begin(), plan.steps.end());
        plan.steps.push_back(s.goalStep);
        plan.relationChanges = s.cost.changes;
        return plan;
    }

    const Ontology& ontology_;
    Goal goal_;
    PlannerOptions options_;
    std::vector<int> supports_;
    SearchBase root_;                          // the start scene
    SearchBase work_;                          // the node being expanded
    mutable detail::ChangeRecorder recorder_;  // scratch of effectChanges(), kept to reuse its buffers
    std::vector<int> expandable_;
    std::vector<int> effectClass_;  // per action: index of its ActionEffect among the expandable actions'
    int numEffectClasses_ = 0;
    bool towerBound_ = false;
    int minLeaveChanges_ = 1;
    int goalMinChanges_ = 0;
    std::vector<Node> nodes_;
    std::unordered_multimap<uint64_t, int> bestAt_;
    size_t storedBytes_ = 0;
    std::vector<Solution> solutions_;
    size_t expanded_ = 0;
    bool budgetExhausted_ = false;
};

void checkGoal(const Scene& scene, const Ontology& ontology, const Goal& goal) {
    if (goal.action < 0 || goal.action >= (int)ontology.actions().size())
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: goal action index %d out of range", goal.action));
    const RoleBinding& r = goal.roles;
    for (int id : {r.main, r.primary, r.secondary})
        if (id < -1 || id >= scene.size())
            CV_Error(cv::Error::StsBadArg,
                     cv::format("planSec: goal object id %d out of range [0, %d)", id, scene.size()));
    if (r.main < 0) CV_Error(cv::Error::StsBadArg, "planSec: the goal has no main object");
    const ActionDefinition& def = ontology.actions()[goal.action];
    if (def.needsSecondary && r.secondary < 0)
        CV_Error(cv::Error::StsBadArg, "planSec: goal action '" + def.name + "' needs a secondary object");
}

}  // namespace

PlanResult planSec(const Scene& scene, const Ontology& ontology, const Goal& goal, const PlannerOptions& options) {
    checkGoal(scene, ontology, goal);
    if (options.maxLength < 1 || options.maxLength > kMaxPlanLength)
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: maxLength must be in [1, kMaxPlanLength=%d], got %d",
                                                  kMaxPlanLength, options.maxLength));
    if (options.maxNodes < 1) CV_Error(cv::Error::StsBadArg, "planSec: maxNodes must be >= 1");
    if (options.maxMemoryBytes < 1) CV_Error(cv::Error::StsBadArg, "planSec: maxMemoryBytes must be >= 1");
    if (scene.size() > kMaxPlannerObjects)
        CV_Error(cv::Error::StsBadArg, cv::format("planSec: the scene has %d objects, the planner handles at most %d",
                                                  scene.size(), kMaxPlannerObjects));
    Search search(scene, ontology, goal, options);
    return search.run();
}

std::vector<Scene> predictScenes(const Scene& scene, const Ontology& ontology, const Plan& plan) {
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

std::vector<std::string> formatPlan(const Scene& scene, const Ontology& ontology, const Plan& plan) {
    std::vector<std::string> out;
    Scene current = scene;
    for (const PlanStep& s : plan.steps) {
        if (s.action < 0 || s.action >= (int)ontology.actions().size())
            CV_Error(cv::Error::StsBadArg, cv::format("formatPlan: action index %d out of range", s.action));
        out.push_back(formatStep(s, current, ontology));
        current = simulateAction(current, ontology.actions()[s.action], s.roles);
    }
    return out;
}

std::string formatStep(const PlanStep& step, const Scene& scene, const Ontology& ontology) {
    std::string text = ontology.actions().at(step.action).name + " " + scene.name(step.roles.main);
    if (step.roles.primary >= 0 && ontology.actions()[step.action].needsPrimary)
        text += " " + scene.name(step.roles.primary);
    if (step.roles.secondary >= 0) text += " " + scene.name(step.roles.secondary);
    return text;
}

Goal parseGoal(const std::string& text, const Scene& scene, const Ontology& ontology) {
    std::vector<std::string> words = detail::splitWords(text);
    const std::string where = "goal '" + text + "'";
    if (words.size() < 2) CV_Error(cv::Error::StsBadArg, where + ": expected \"<action> <main> [<secondary>]\"");
    Goal goal;
    goal.action = ontology.find(words[0]);
    if (goal.action < 0) CV_Error(cv::Error::StsBadArg, where + ": unknown action '" + words[0] + "'");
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
    if (next < words.size()) CV_Error(cv::Error::StsBadArg, where + ": unexpected word '" + words[next] + "'");
    return goal;
}

std::string formatGoal(const Goal& goal, const Scene& scene, const Ontology& ontology) {
    PlanStep step;
    step.action = goal.action;
    step.roles = goal.roles;
    return formatStep(step, scene, ontology);
}

}  // namespace sec
}  // namespace cv
