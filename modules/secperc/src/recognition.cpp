// Action recognition: every candidate action and role binding simulated from the first keyframe.
#include "scene_view.hpp"
#include <opencv2/sec/simulator.hpp>

namespace cv {
namespace secperc {

namespace {

/** Keyframe @p k of the chain as a cv::sec scene without the hand; ids above the hand shift down by one. */
sec::Scene sceneAt(const sec::SemanticEventChain& chain, int k, const std::vector<std::string>& names,
                   const std::vector<int>& supports, int hand) {
    return detail::sceneWithout(chain.sem(k), names, supports, hand);
}

int withoutHand(int id, int hand) { return id < 0 ? -1 : id > hand ? id - 1 : id; }
int withHand(int id, int hand) { return id < 0 ? -1 : id >= hand ? id + 1 : id; }

double agreement(const sec::SemanticEventMatrix& a, const sec::SemanticEventMatrix& b) {
    int pairs = 0, same = 0;
    for (int i = 0; i < a.size(); ++i)
        for (int j = i + 1; j < a.size(); ++j) {
            ++pairs;
            same += a.at(i, j) == b.at(i, j);
        }
    return pairs ? double(same) / pairs : 1.0;
}

/** True if main touches only the hand in some keyframe (it is lifted). */
bool lifted(const sec::SemanticEventChain& chain, int main, int hand) {
    for (int k = 0; k < chain.length(); ++k) {
        const sec::SemanticEventMatrix& m = chain.sem(k);
        bool others = false;
        for (int j = 0; j < m.size(); ++j) others |= j != main && j != hand && m.at(main, j) == sec::REL_TOUCHING;
        if (!others && m.at(main, hand) == sec::REL_TOUCHING) return true;
    }
    return false;
}

/** Table 3.2 role rules (in hand-free ids of the first scene). */
bool rolesFit(const sec::ActionDefinition& a, const sec::Scene& first, const sec::RoleBinding& r) {
    auto touches = [&](int x, int y) { return x >= 0 && y >= 0 && first.sem.at(x, y) == sec::REL_TOUCHING; };
    bool onSupport = false;
    for (int s : first.supports) onSupport |= touches(r.main, s);
    if (a.needsPrimary && !touches(r.main, r.primary)) return false;
    if (a.name == "pick_and_place") return touches(r.main, r.secondary);
    if (a.name == "put_on_top") return !first.isSupport(r.secondary) && !touches(r.main, r.secondary);
    if (a.name == "take_down") return !onSupport && !touches(r.main, r.secondary);
    if (a.needsSecondary) return !touches(r.main, r.secondary);
    return true;
}

}  // namespace

std::vector<Recognition> recogniseAction(const sec::SemanticEventChain& chain, const std::vector<std::string>& names,
                                         const std::vector<int>& supports, int hand, const sec::Ontology& ontology,
                                         const std::vector<std::string>& candidates) {
    if (chain.length() == 0) CV_Error(cv::Error::StsBadArg, "recogniseAction: chain is empty");
    const int n = chain.sem(0).size();
    if ((int)names.size() != n)
        CV_Error(cv::Error::StsBadArg, "recogniseAction: names has " + std::to_string(names.size()) +
                                           " entries, the chain " + std::to_string(n) + " objects");
    if (hand < 0 || hand >= n)
        CV_Error(cv::Error::StsBadArg, "recogniseAction: hand id " + std::to_string(hand) + " out of range");
    for (int s : supports)
        if (s < 0 || s >= n || s == hand)
            CV_Error(cv::Error::StsBadArg, "recogniseAction: support id " + std::to_string(s) + " out of range");
    sec::Scene first = sceneAt(chain, 0, names, supports, hand);
    sec::Scene last = sceneAt(chain, chain.length() - 1, names, supports, hand);
    first.validate("recogniseAction: first keyframe");

    std::vector<Recognition> out;
    for (const std::string& name : candidates) {
        const sec::ActionDefinition& a = ontology.get(name);
        for (int main = 0; main < n; ++main) {
            bool touched = false;
            for (int k = 0; k < chain.length(); ++k)
                touched |= main != hand && chain.sem(k).at(main, hand) == sec::REL_TOUCHING;
            if (!touched || std::find(supports.begin(), supports.end(), main) != supports.end()) continue;
            bool withSupport = a.category == "with_main_support";
            if (a.category != "load_container" && lifted(chain, main, hand) == withSupport) continue;
            int m = withoutHand(main, hand);
            for (int p = a.needsPrimary ? 0 : -1; p < (a.needsPrimary ? first.size() : 0); ++p)
                for (int s = a.needsSecondary ? 0 : -1; s < (a.needsSecondary ? first.size() : 0); ++s) {
                    if (p == m || s == m) continue;
                    sec::RoleBinding r;
                    r.main = m;
                    r.primary = p;
                    r.secondary = s;
                    if (!rolesFit(a, first, r)) continue;
                    Recognition rec;
                    rec.action = name;
                    rec.similarity = agreement(sec::simulateAction(first, a, r).sem, last.sem);
                    rec.afforded = sec::evaluateAffordance(first, a, r).status == sec::AFFORD_ALLOWED;
                    rec.roles.main = main;
                    rec.roles.primary = withHand(p, hand);
                    rec.roles.secondary = withHand(s, hand);
                    out.push_back(rec);
                }
        }
    }
    std::stable_sort(out.begin(), out.end(), [&](const Recognition& x, const Recognition& y) {
        if (x.similarity != y.similarity) return x.similarity > y.similarity;
        int px = ontology.get(x.action).priority, py = ontology.get(y.action).priority;
        if (px != py) return px < py;
        return x.afforded && !y.afforded;
    });
    return out;
}

}  // namespace secperc
}  // namespace cv
