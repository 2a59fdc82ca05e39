// The planner's search state (issue #14): one expanded node is materialised (SEM, touching lists, levels);
// its children are small change lists over it, read through SearchView, so that a child costs time in
// proportion to the relations it changes, not n^2 (no SEM copy, no full-matrix hashing or level search).
#ifndef OPENCV_SEC_SEARCH_STATE_HPP
#define OPENCV_SEC_SEARCH_STATE_HPP

#include "affordance_check.hpp"
#include <unordered_map>

namespace cv {
namespace sec {
namespace detail {

/** One changed relation of the pair i < j; `from` is the value before (REL_ABSENT beyond the matrix). */
struct RelationChange {
    int i, j;
    uint8_t from, to;
    bool samePair(const RelationChange& o) const { return i == o.i && j == o.j; }
    bool operator<(const RelationChange& o) const { return i != o.i ? i < o.i : j < o.j; }
    bool operator==(const RelationChange& o) const { return samePair(o) && to == o.to; }
};
/** Sorted by pair, one entry per pair, from != to. */
typedef std::vector<RelationChange> ChangeList;

/** A materialised scene of the search: the supports, the SEM and what is derived from it once. */
struct SearchBase {
    const std::vector<int>* supports = nullptr;  //!< ids of the supports (never change)
    SemanticEventMatrix sem;
    std::vector<std::vector<int>> touching;  //!< T neighbours of each object
    std::vector<int> levels;                 //!< objectLevels()
    std::vector<char> absent;                //!< Scene::isAbsent()
    std::vector<int> absentIds;              //!< the absent objects, ascending
    std::vector<char> support;               //!< Scene::isSupport()
    std::vector<StructureSet> structures;    //!< detail::structureSetOf() of every object

    /** Loads @p s (levels computed here). */
    void load(const std::vector<int>& supportIds, const SemanticEventMatrix& s);
};

/** A SearchBase seen with a change list applied (a child), or without (the base itself); the touch-graph
view of affordance_check.hpp and the matrix of effect.hpp (read only). */
class SearchView {
public:
    SearchView(const SearchBase& base, const ChangeList* changes, int size, const std::vector<int>* levels)
        : base_(base), changes_(changes), size_(size), levels_(levels) {}
    int size() const { return size_; }
    const SearchBase& base() const { return base_; }
    Relation at(int i, int j) const {
        if (!changes_ && i < base_.sem.size() && j < base_.sem.size())
            return (Relation)base_.sem.data()[(size_t)i * base_.sem.size() + j];
        return changedAt(i, j);
    }
    int level(int i) const { return (*levels_)[i]; }
    bool isSupport(int i) const { return i < (int)base_.support.size() && base_.support[i]; }
    bool isAbsent(int i) const;
    bool touching(int i, int j) const { return at(i, j) == REL_TOUCHING; }
    StructureSet structures(int i) const {
        return !changes_ && i < (int)base_.structures.size() ? base_.structures[i] : structureSetOf(*this, i);
    }
    template <class F>
    void forEachTouching(int i, F f) const {
        if (i < (int)base_.touching.size())
            for (int j : base_.touching[i])
                if (!changes_ || changedPair(i, j) == nullptr) f(j);
        if (changes_)
            for (const RelationChange& c : *changes_)
                if (c.to == REL_TOUCHING && (c.i == i || c.j == i)) f(c.i == i ? c.j : c.i);
    }
    /** Levels (objectLevels()) of this view, by a search over the touching lists. */
    std::vector<int> computeLevels() const;
    /** Levels of the base with @p changes applied and @p size objects: the base's levels updated when
    the changes only move one object carrying nothing (all its relations T -> N, at most one N -> T), else
    computeLevels() of that view. */
    static std::vector<int> levelsAfter(const SearchBase& base, const ChangeList& changes, int size);

private:
    const RelationChange* changedPair(int i, int j) const;
    Relation changedAt(int i, int j) const;

    const SearchBase& base_;
    const ChangeList* changes_;
    int size_;
    const std::vector<int>* levels_;
};

/** The matrix type of applyEffectTo(): records set() calls over a view as a ChangeList. Rows of added
objects are dense (a piece touches up to n relations), changes of existing pairs are indexed once they
are many (pour makes a hidden load present: up to n changes). */
class ChangeRecorder {
public:
    /** Starts recording over @p view (the buffers are kept from one effect to the next). */
    void reset(const SearchView& view);
    int size() const { return size_; }
    Relation at(int i, int j) const;
    void set(int i, int j, Relation r);
    int addObject(Relation fill);
    /** The lowest-id absent object now, or -1 (the firstAbsent() of effect.hpp for this type): effects
    never make an object absent, so only the base's absent objects and added ones can be. */
    int firstAbsent() const;
    /** Objects touching @p m now, ascending (the touchingOf() of effect.hpp for this type). */
    const std::vector<int>& touchingOf(int m) const;
    /** The changes in canonical order; the size after the effect in @p size. */
    ChangeList take(int& size) const;

private:
    RelationChange* find(int i, int j);
    const RelationChange* find(int i, int j) const { return const_cast<ChangeRecorder*>(this)->find(i, j); }

    const SearchView* view_ = nullptr;
    int size_ = 0;
    mutable std::vector<int> touching_;            // touchingOf()
    ChangeList changes_;                           // pairs of existing objects, unsorted
    std::unordered_map<long long, size_t> index_;  // pair -> position in changes_, once it is long
    std::vector<std::vector<uint8_t>> addedRows_;  // relations of each added object to every lower id
};

/** firstAbsent() of effect.hpp for the recorder. */
inline int firstAbsent(const ChangeRecorder& recorder) { return recorder.firstAbsent(); }

/** touchingOf() of effect.hpp for the recorder. */
inline const std::vector<int>& touchingOf(const ChangeRecorder& recorder, int m) { return recorder.touchingOf(m); }

}  // namespace detail
}  // namespace sec
}  // namespace cv

#endif
