// The SEC-level affordance test (thesis 3.2.5, Table 3.3) written once over a "touch graph" view, so that
// evaluateAffordance() runs it on a Scene and the planner on its indexed search state (issue #14) with
// exactly the same decisions.
//
// A view T provides: int level(int i) (objectLevels(), -1 when not on a support), bool isSupport(int i),
// bool isAbsent(int i), bool touching(int i, int j) (i != j), and forEachTouching(int i, F f) calling f(j)
// for every object j touching i (any order), StructureSet structures(int i) (structureSetOf() below, which
// a view may cache).
#ifndef OPENCV_SEC_AFFORDANCE_CHECK_HPP
#define OPENCV_SEC_AFFORDANCE_CHECK_HPP

#include "opencv2/sec.hpp"

namespace cv {
namespace sec {
namespace detail {

/** Outcome of the test: the first precondition that fails, in the order evaluateAffordance() reports. */
enum AffordanceCheck {
    CHECK_OK,
    CHECK_HIGH_LEVEL,  //!< undecidable: needs high-level knowledge
    CHECK_MAIN_IS_SUPPORT,
    CHECK_MAIN_ABSENT,
    CHECK_MAIN_UNSUPPORTED,
    CHECK_NO_PRIMARY,  //!< undecidable
    CHECK_PRIMARY_NOT_TOUCHING,
    CHECK_PRIMARY_SUPPORTS_MAIN,
    CHECK_NO_SECONDARY,  //!< undecidable
    CHECK_SECONDARY_IS_MAIN,
    CHECK_SECONDARY_ABSENT,
    CHECK_SECONDARY_UNSUPPORTED,
    CHECK_SECONDARY_TOUCHES,
    CHECK_NOT_SAME_SUPPORT,
    CHECK_MAIN_STRUCTURE,
    CHECK_SECONDARY_STRUCTURE
};

/** The Fig. 3.9 structures of decomposeAround() (0 for a support, an absent or a hanging object). */
template <class T>
StructureSet structureSetOf(const T& t, int object) {
    const int level = t.level(object);
    if (level <= 0) return 0;
    StructureSet set = 0;
    t.forEachTouching(object, [&](int j) {
        if (t.level(j) == level)
            set |= structureBit(STRUCT_SIDE);  // Fig. 3.9b
        else if (t.level(j) > level)
            set |= structureBit(STRUCT_TOWER);  // Fig. 3.9c; lower ones are main's supports
    });
    return set ? set : structureBit(STRUCT_ALONE);
}

/** @p other stands at main's height on one of main's supports (actions with main support, Table 3.2). */
template <class T>
bool standsOnSupportOf(const T& t, int other, int main) {
    if (t.level(other) != t.level(main)) return false;
    bool shared = false;
    t.forEachTouching(
        main, [&](int s) { shared = shared || (s != other && t.level(s) < t.level(main) && t.touching(other, s)); });
    return shared;
}

template <class T>
AffordanceCheck placedCheck(const T& t, int object, AffordanceCheck absent, AffordanceCheck unsupported) {
    if (t.isAbsent(object)) return absent;
    return t.level(object) < 0 ? unsupported : CHECK_OK;
}

/** Layer 1 (3.2.1 roles) then layer 2 (Fig. 3.9 structures) of 3.2.5; ids must be valid (-1: none). */
template <class T>
AffordanceCheck checkAffordance(const T& t, const ActionDefinition& action, const RoleBinding& roles) {
    if (action.needsHighLevel) return CHECK_HIGH_LEVEL;
    const int m = roles.main, p = roles.primary, s = roles.secondary;
    if (t.isSupport(m)) return CHECK_MAIN_IS_SUPPORT;
    if (AffordanceCheck c = placedCheck(t, m, CHECK_MAIN_ABSENT, CHECK_MAIN_UNSUPPORTED)) return c;
    if (action.needsPrimary) {
        if (p < 0) return CHECK_NO_PRIMARY;
        if (p == m || !t.touching(m, p)) return CHECK_PRIMARY_NOT_TOUCHING;
        // Pushing main away from primary keeps main on its support (Table 3.2): primary is beside main.
        if (action.effect.detach == ActionEffect::DETACH_PRIMARY && t.level(p) < t.level(m))
            return CHECK_PRIMARY_SUPPORTS_MAIN;
    }
    if (action.needsSecondary) {
        if (s < 0) return CHECK_NO_SECONDARY;
        if (s == m) return CHECK_SECONDARY_IS_MAIN;
        if (AffordanceCheck c = placedCheck(t, s, CHECK_SECONDARY_ABSENT, CHECK_SECONDARY_UNSUPPORTED)) return c;
        if (t.touching(m, s)) return CHECK_SECONDARY_TOUCHES;
        if (action.sameSupport && !standsOnSupportOf(t, s, m)) return CHECK_NOT_SAME_SUPPORT;
    }
    if (t.structures(m) & ~action.preMain) return CHECK_MAIN_STRUCTURE;
    if (action.needsSecondary && action.secondaryRelevant && !t.isSupport(s) &&
        (t.structures(s) & ~action.preSecondary))
        return CHECK_SECONDARY_STRUCTURE;
    return CHECK_OK;
}

}  // namespace detail
}  // namespace sec
}  // namespace cv

#endif
