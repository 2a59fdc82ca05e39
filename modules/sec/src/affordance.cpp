// Affordance: SEC-level preconditions of an action for chosen objects (thesis 3.2.5, Table 3.3).
#include "precomp.hpp"
#include "affordance_check.hpp"

namespace cv {
namespace sec {

const char* affordanceName(AffordanceStatus s) {
    switch (s) {
        case AFFORD_ALLOWED:
            return "allowed";
        case AFFORD_UNDECIDABLE:
            return "undecidable";
        default:
            return "denied";
    }
}

namespace {

Affordance result(AffordanceStatus s, const std::string& reason) {
    Affordance a;
    a.status = s;
    a.reason = reason;
    return a;
}

void checkId(const Scene& scene, int id, const char* role) {
    if (id < -1 || id >= scene.size())
        CV_Error(cv::Error::StsBadArg,
                 cv::format("evaluateAffordance: %s id %d out of range [0, %d)", role, id, scene.size()));
}

// The touch-graph view of a Scene for detail::checkAffordance().
struct SceneView {
    const Scene& scene;
    const std::vector<int>& levels;
    int level(int i) const { return levels[i]; }
    bool isSupport(int i) const { return scene.isSupport(i); }
    bool isAbsent(int i) const { return scene.isAbsent(i); }
    bool touching(int i, int j) const { return scene.sem.at(i, j) == REL_TOUCHING; }
    StructureSet structures(int i) const { return detail::structureSetOf(*this, i); }
    template <class F>
    void forEachTouching(int i, F f) const {
        for (int j = 0; j < scene.size(); ++j)
            if (j != i && scene.sem.at(i, j) == REL_TOUCHING) f(j);
    }
};

// The first subgraph around the object whose Fig. 3.9 structure is not allowed (Table 3.3).
std::string structureReason(const Scene& scene, int object, StructureSet allowed, const std::vector<int>& levels,
                            const char* role) {
    for (const Subgraph& g : decomposeAround(scene, object, levels)) {
        if (allowed & structureBit(g.type)) continue;
        std::string reason = std::string(role) + " '" + scene.name(object) + "': " + structureName(g.type) +
                             " subgraph (Fig. 3.9" + char('a' + (int)g.type) + ")";
        if (g.primary >= 0) reason += " with '" + scene.name(g.primary) + "'";
        return reason + " is not allowed (Table 3.3)";
    }
    return std::string(role) + " '" + scene.name(object) + "': structure not allowed (Table 3.3)";
}

std::string reasonOf(detail::AffordanceCheck c, const Scene& scene, const ActionDefinition& action,
                     const RoleBinding& roles, const std::vector<int>& levels) {
    using namespace detail;
    const std::string m = "'" + scene.name(roles.main) + "'";
    auto name = [&scene](int id) { return "'" + scene.name(id) + "'"; };
    switch (c) {
        case CHECK_OK:
            return "all SEC-level preconditions hold";
        case CHECK_HIGH_LEVEL:
            return "needs high-level object knowledge (Table 3.8 'n')";
        case CHECK_MAIN_IS_SUPPORT:
            return "main " + m + " is a support";
        case CHECK_MAIN_ABSENT:
            return "main " + m + " is absent";
        case CHECK_MAIN_UNSUPPORTED:
            return "main " + m + " has no support below it";
        case CHECK_NO_PRIMARY:
            return "needs a primary object";
        case CHECK_PRIMARY_NOT_TOUCHING:
            return "primary " + name(roles.primary) + " does not touch main " + m + " (3.2.1)";
        case CHECK_PRIMARY_SUPPORTS_MAIN:
            return "primary " + name(roles.primary) + " is the support of main " + m +
                   "; main keeps its support (Table 3.2)";
        case CHECK_NO_SECONDARY:
            return "needs a secondary object";
        case CHECK_SECONDARY_IS_MAIN:
            return "secondary and main are the same object";
        case CHECK_SECONDARY_ABSENT:
            return "secondary " + name(roles.secondary) + " is absent";
        case CHECK_SECONDARY_UNSUPPORTED:
            return "secondary " + name(roles.secondary) + " has no support below it";
        case CHECK_SECONDARY_TOUCHES:
            return "secondary " + name(roles.secondary) + " already touches main " + m + " (3.2.1)";
        case CHECK_NOT_SAME_SUPPORT:
            return "secondary " + name(roles.secondary) + " does not stand on the support of main " + m +
                   " (action with main support, Table 3.2)";
        case CHECK_MAIN_STRUCTURE:
            return structureReason(scene, roles.main, action.preMain, levels, "main");
        default:
            return structureReason(scene, roles.secondary, action.preSecondary, levels, "secondary");
    }
}

AffordanceStatus statusOf(detail::AffordanceCheck c) {
    using namespace detail;
    if (c == CHECK_OK) return AFFORD_ALLOWED;
    if (c == CHECK_HIGH_LEVEL || c == CHECK_NO_PRIMARY || c == CHECK_NO_SECONDARY) return AFFORD_UNDECIDABLE;
    return AFFORD_DENIED;
}

}  // namespace

Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles,
                              const std::vector<int>& levels) {
    checkId(scene, roles.main, "main");
    checkId(scene, roles.primary, "primary");
    checkId(scene, roles.secondary, "secondary");
    if (roles.main < 0) CV_Error(cv::Error::StsBadArg, "evaluateAffordance: no main object given");
    if ((int)levels.size() != scene.size())
        CV_Error(cv::Error::StsBadArg, cv::format("evaluateAffordance: %d levels for a scene of %d objects",
                                                  (int)levels.size(), scene.size()));
    detail::AffordanceCheck c = detail::checkAffordance(SceneView{scene, levels}, action, roles);
    return result(statusOf(c), reasonOf(c, scene, action, roles, levels));
}

Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles) {
    return evaluateAffordance(scene, action, roles, objectLevels(scene));
}

std::vector<Affordance> affordAll(const Scene& scene, const Ontology& ontology, const RoleBinding& roles) {
    std::vector<int> levels = objectLevels(scene);
    std::vector<Affordance> out;
    for (const ActionDefinition& a : ontology.actions()) out.push_back(evaluateAffordance(scene, a, roles, levels));
    return out;
}

}  // namespace sec
}  // namespace cv
