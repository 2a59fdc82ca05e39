// Affordance: SEC-level preconditions of an action for chosen objects (thesis 3.2.5, Table 3.3).
#include "precomp.hpp"

namespace cv {
namespace sec {

const char* affordanceName(AffordanceStatus s)
{
    switch (s) {
    case AFFORD_ALLOWED: return "allowed";
    case AFFORD_UNDECIDABLE: return "undecidable";
    default: return "denied";
    }
}

namespace {

Affordance result(AffordanceStatus s, const std::string& reason)
{
    Affordance a;
    a.status = s;
    a.reason = reason;
    return a;
}

void checkId(const Scene& scene, int id, const char* role)
{
    if (id < -1 || id >= scene.size())
        CV_Error(cv::Error::StsBadArg, cv::format("evaluateAffordance: %s id %d out of range [0, %d)", role, id, scene.size()));
}

// Layer 2 (3.2.5): every subgraph around the object must be one of the allowed Fig. 3.9 structures.
bool structuresAllowed(const Scene& scene, int object, StructureSet allowed, const std::vector<int>& levels,
                       const char* role, std::string& reason)
{
    for (const Subgraph& g : decomposeAround(scene, object, levels)) {
        if (allowed & structureBit(g.type))
            continue;
        reason = std::string(role) + " '" + scene.name(object) + "': " + structureName(g.type) + " subgraph (Fig. 3.9" +
                 char('a' + (int)g.type) + ")";
        if (g.primary >= 0)
            reason += " with '" + scene.name(g.primary) + "'";
        reason += " is not allowed (Table 3.3)";
        return false;
    }
    return true;
}

// Objects that can take part at all: present and standing on a support (hanging structures are not
// analysed, 3.2.4).
bool placed(const Scene& scene, int object, const std::vector<int>& levels, const char* role, std::string& reason)
{
    if (scene.isAbsent(object)) {
        reason = std::string(role) + " '" + scene.name(object) + "' is absent";
        return false;
    }
    if (levels[object] < 0) {
        reason = std::string(role) + " '" + scene.name(object) + "' has no support below it";
        return false;
    }
    return true;
}

bool standsOnSupportOf(const Scene& scene, int other, int main, const std::vector<int>& levels)
{
    if (levels[other] != levels[main])
        return false;
    for (int s = 0; s < scene.size(); ++s)
        if (s != main && s != other && levels[s] < levels[main] && scene.sem.at(main, s) == REL_TOUCHING &&
            scene.sem.at(other, s) == REL_TOUCHING)
            return true;
    return false;
}

}  // namespace

Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles,
                              const std::vector<int>& levels)
{
    checkId(scene, roles.main, "main");
    checkId(scene, roles.primary, "primary");
    checkId(scene, roles.secondary, "secondary");
    if (roles.main < 0)
        CV_Error(cv::Error::StsBadArg, "evaluateAffordance: no main object given");
    if (action.needsHighLevel)
        return result(AFFORD_UNDECIDABLE, "needs high-level object knowledge (Table 3.8 'n')");
    const int m = roles.main;
    std::string reason;
    if (scene.isSupport(m))
        return result(AFFORD_DENIED, "main '" + scene.name(m) + "' is a support");
    if (!placed(scene, m, levels, "main", reason))
        return result(AFFORD_DENIED, reason);

    // Layer 1: relations of the roles at the start (3.2.1).
    if (action.needsPrimary) {
        if (roles.primary < 0)
            return result(AFFORD_UNDECIDABLE, "needs a primary object");
        if (roles.primary == m || scene.sem.at(m, roles.primary) != REL_TOUCHING)
            return result(AFFORD_DENIED, "primary '" + scene.name(roles.primary) + "' does not touch main '" +
                                             scene.name(m) + "' (3.2.1)");
        // Pushing main away from primary keeps main on its support (actions with main support, Table 3.2):
        // the primary it separates from is beside it, not below it.
        if (action.effect.detach == ActionEffect::DETACH_PRIMARY && levels[roles.primary] < levels[m])
            return result(AFFORD_DENIED, "primary '" + scene.name(roles.primary) + "' is the support of main '" +
                                             scene.name(m) + "'; main keeps its support (Table 3.2)");
    }
    const int s = roles.secondary;
    if (action.needsSecondary) {
        if (s < 0)
            return result(AFFORD_UNDECIDABLE, "needs a secondary object");
        if (s == m)
            return result(AFFORD_DENIED, "secondary and main are the same object");
        if (!placed(scene, s, levels, "secondary", reason))
            return result(AFFORD_DENIED, reason);
        if (scene.sem.at(m, s) == REL_TOUCHING)
            return result(AFFORD_DENIED, "secondary '" + scene.name(s) + "' already touches main '" + scene.name(m) +
                                             "' (3.2.1)");
        if (action.sameSupport && !standsOnSupportOf(scene, s, m, levels))
            return result(AFFORD_DENIED, "secondary '" + scene.name(s) + "' does not stand on the support of main '" +
                                             scene.name(m) + "' (action with main support, Table 3.2)");
    }
    // Layer 2: topology around main and, where Table 3.3 asks, around secondary.
    if (!structuresAllowed(scene, m, action.preMain, levels, "main", reason))
        return result(AFFORD_DENIED, reason);
    if (action.needsSecondary && action.secondaryRelevant && !scene.isSupport(s) &&
        !structuresAllowed(scene, s, action.preSecondary, levels, "secondary", reason))
        return result(AFFORD_DENIED, reason);
    return result(AFFORD_ALLOWED, "all SEC-level preconditions hold");
}

Affordance evaluateAffordance(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles)
{
    return evaluateAffordance(scene, action, roles, objectLevels(scene));
}

std::vector<Affordance> affordAll(const Scene& scene, const Ontology& ontology, const RoleBinding& roles)
{
    std::vector<int> levels = objectLevels(scene);
    std::vector<Affordance> out;
    for (const ActionDefinition& a : ontology.actions())
        out.push_back(evaluateAffordance(scene, a, roles, levels));
    return out;
}

}  // namespace sec
}  // namespace cv
