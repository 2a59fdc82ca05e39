// The relation changes of an action (Table 3.4 made concrete by ActionEffect), written once over a matrix
// type M so that simulateAction() applies them to a SemanticEventMatrix and the planner records them as a
// small change list over its search state (issue #14).
//
// M provides: int size(), Relation at(int i, int j), void set(int i, int j, Relation r) (symmetric) and
// int addObject(Relation fill) (appends an object, returns its id).
#ifndef OPENCV_SEC_EFFECT_HPP
#define OPENCV_SEC_EFFECT_HPP

#include "opencv2/sec.hpp"

namespace cv {
namespace sec {
namespace detail {

template <class M>
bool isAbsentIn(const M& sem, int id) {
    for (int j = 0; j < sem.size(); ++j)
        if (j != id && sem.at(id, j) != REL_ABSENT) return false;
    return sem.size() > 1;
}

/** A new object is present: N to every present object, A stays towards absent ones. */
template <class M>
void makePresent(M& sem, int id) {
    std::vector<char> absent(sem.size());
    for (int j = 0; j < sem.size(); ++j) absent[j] = j != id && isAbsentIn(sem, j);
    for (int j = 0; j < sem.size(); ++j)
        if (j != id && !absent[j]) sem.set(id, j, REL_NOT_TOUCHING);
}

/** Objects touching @p m, ascending. Matrix types that keep touching lists overload it (found by
argument-dependent lookup), so an effect costs time in proportion to main's relations, not n. */
template <class M>
std::vector<int> touchingOf(const M& sem, int m) {
    std::vector<int> out;
    for (int j = 0; j < sem.size(); ++j)
        if (j != m && sem.at(m, j) == REL_TOUCHING) out.push_back(j);
    return out;
}

/** The lowest-id absent object, or -1. Matrix types that know their absent objects overload it. */
template <class M>
int firstAbsent(const M& sem) {
    for (int l = 0; l < sem.size(); ++l)
        if (isAbsentIn(sem, l)) return l;
    return -1;
}

/** Applies @p e for @p roles to @p next in place; @p levels are objectLevels() of the scene before. */
template <class M>
void applyEffectTo(M& next, const std::vector<int>& levels, const ActionEffect& e, const RoleBinding& roles) {
    const int m = roles.main;
    const std::vector<int>& touching = touchingOf(next, m);
    std::vector<int> below;  // main's supports before the action, where a piece will lie
    if (e.createPiece)
        for (int j : touching)
            if (levels[j] >= 0 && levels[j] < levels[m]) below.push_back(j);
    if (e.detach == ActionEffect::DETACH_ALL) {
        for (int j : touching) next.set(m, j, REL_NOT_TOUCHING);
    } else if (e.detach == ActionEffect::DETACH_PRIMARY && roles.primary >= 0) {
        next.set(m, roles.primary, REL_NOT_TOUCHING);
    }
    if (e.attachSecondary && roles.secondary >= 0) next.set(m, roles.secondary, REL_TOUCHING);
    if (e.createPiece) {
        // Cut / chop (Table 3.4: main ends with a second object next to it): the piece lies beside main
        // on main's supports.
        int piece = next.addObject(REL_ABSENT);
        makePresent(next, piece);
        next.set(piece, m, REL_TOUCHING);
        for (int b : below) next.set(piece, b, REL_TOUCHING);
    }
    if (e.loadToSecondary && roles.secondary >= 0) {
        // Pour (Table 3.2, unloading): the load hidden in main (the lowest-id absent object, e.g. the sauce
        // of scenario 3) appears touching the secondary (the container).
        const int load = firstAbsent(next);
        if (load >= 0) {
            makePresent(next, load);
            next.set(load, roles.secondary, REL_TOUCHING);
        }
    }
}

}  // namespace detail
}  // namespace sec
}  // namespace cv

#endif
