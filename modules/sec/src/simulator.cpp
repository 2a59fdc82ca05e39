// Forward simulation on the SEC level (thesis 3.2.6, Table 3.4 made concrete by ActionEffect).
#include "precomp.hpp"

namespace cv {
namespace sec {

namespace {

std::string freshName(const Scene& scene, const std::string& base)
{
    std::string name = base;
    for (int k = 2; scene.find(name) >= 0; ++k)
        name = base + "_" + std::to_string(k);
    return name;
}

bool isAbsentIn(const SemanticEventMatrix& sem, int id)
{
    for (int j = 0; j < sem.size(); ++j)
        if (j != id && sem.at(id, j) != REL_ABSENT)
            return false;
    return sem.size() > 1;
}

// A new object is present: N to every present object, A stays towards absent ones.
void makePresent(SemanticEventMatrix& sem, int id)
{
    std::vector<bool> absent(sem.size());
    for (int j = 0; j < sem.size(); ++j)
        absent[j] = j != id && isAbsentIn(sem, j);
    for (int j = 0; j < sem.size(); ++j)
        if (j != id && !absent[j])
            sem.set(id, j, REL_NOT_TOUCHING);
}

}  // namespace

namespace detail {

SemanticEventMatrix applyEffect(const SemanticEventMatrix& sem, const std::vector<int>& levels,
                                const ActionEffect& e, const RoleBinding& roles)
{
    const int m = roles.main;
    SemanticEventMatrix next = sem;
    std::vector<int> below;
    for (int j = 0; j < sem.size(); ++j)
        if (j != m && sem.at(m, j) == REL_TOUCHING && levels[j] >= 0 && levels[j] < levels[m])
            below.push_back(j);
    if (e.detach == ActionEffect::DETACH_ALL) {
        for (int j = 0; j < next.size(); ++j)
            if (j != m && next.at(m, j) == REL_TOUCHING)
                next.set(m, j, REL_NOT_TOUCHING);
    } else if (e.detach == ActionEffect::DETACH_PRIMARY && roles.primary >= 0) {
        next.set(m, roles.primary, REL_NOT_TOUCHING);
    }
    if (e.attachSecondary && roles.secondary >= 0)
        next.set(m, roles.secondary, REL_TOUCHING);
    if (e.createPiece) {
        // Cut / chop (Table 3.4: main ends with a second object next to it): the piece lies beside main
        // on main's supports.
        int piece = next.addObject(REL_ABSENT);
        makePresent(next, piece);
        next.set(piece, m, REL_TOUCHING);
        for (int b : below)
            next.set(piece, b, REL_TOUCHING);
    }
    if (e.loadToSecondary && roles.secondary >= 0) {
        // Pour (Table 3.2, unloading): the load hidden in main (the lowest-id absent object, e.g. the sauce
        // of scenario 3) appears touching the secondary (the container).
        for (int l = 0; l < next.size(); ++l)
            if (isAbsentIn(next, l)) {
                makePresent(next, l);
                next.set(l, roles.secondary, REL_TOUCHING);
                break;
            }
    }
    return next;
}

}  // namespace detail

Scene simulateAction(const Scene& scene, const ActionDefinition& action, const RoleBinding& roles)
{
    if (roles.main < 0 || roles.main >= scene.size())
        CV_Error(cv::Error::StsBadArg, cv::format("simulateAction(%s): main id %d out of range", action.name.c_str(),
                                                  roles.main));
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

int relationChanges(const SemanticEventMatrix& before, const SemanticEventMatrix& after)
{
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

StructureSet structuresAround(const Scene& scene, int main)
{
    StructureSet set = 0;
    for (const Subgraph& g : decomposeAround(scene, main))
        set |= structureBit(g.type);
    return set;
}

}  // namespace sec
}  // namespace cv
