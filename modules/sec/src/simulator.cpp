// Forward simulation on the SEC level (thesis 3.2.6, Table 3.4 made concrete by ActionEffect).
#include "precomp.hpp"
#include "effect.hpp"

namespace cv {
namespace sec {

namespace {

std::string freshName(const Scene& scene, const std::string& base) {
    std::string name = base;
    for (int k = 2; scene.find(name) >= 0; ++k) name = base + "_" + std::to_string(k);
    return name;
}

}  // namespace

namespace detail {

SemanticEventMatrix applyEffect(const SemanticEventMatrix& sem, const std::vector<int>& levels, const ActionEffect& e,
                                const RoleBinding& roles) {
    SemanticEventMatrix next = sem;
    applyEffectTo(next, levels, e, roles);
    return next;
}

}  // namespace detail

Scene simulateAction(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles) {
    if (roles.main < 0 || roles.main >= scene.size())
        CV_Error(cv::Error::StsBadArg,
                 cv::format("simulateAction(%s): main id %d out of range", action.name.c_str(), roles.main));
    Scene next = scene;
    next.sem = detail::applyEffect(scene.sem, objectLevels(scene), action.effect, roles);
    while (next.size() < next.sem.size()) {  // a piece appeared: name it after main
        Object o;
        o.id = next.size();
        o.name = freshName(next, scene.name(roles.main) + "_piece");
        o.properties = scene.objects[roles.main].properties;
        next.objects.push_back(o);
    }
    return next;
}

int relationChanges(const SemanticEventMatrix& before, const SemanticEventMatrix& after) {
    int n = std::max(before.size(), after.size());
    int changes = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            Relation a = (i < before.size() && j < before.size()) ? before.at(i, j) : REL_ABSENT;
            Relation b = (i < after.size() && j < after.size()) ? after.at(i, j) : REL_ABSENT;
            changes += a != b;
        }
    return changes;
}

StructureSet structuresAround(const Scene& scene, int main) {
    StructureSet set = 0;
    for (const Subgraph& g : decomposeAround(scene, main)) set |= structureBit(g.type);
    return set;
}

}  // namespace sec
}  // namespace cv
