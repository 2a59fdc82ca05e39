// The planner's search state: materialised base, change-list views and the recorder (issue #14).
#include "precomp.hpp"
#include "effect.hpp"
#include "search_state.hpp"
#include <climits>
#include <cstdlib>
#include <deque>

namespace cv {
namespace sec {
namespace detail {

namespace {

long long pairKey(int i, int j) { return ((long long)i << 32) | (unsigned)j; }

const size_t kIndexFrom = 8;  // below this many changes a linear scan is faster than a hash lookup

}  // namespace

void SearchBase::load(const std::vector<int>& supportIds, const SemanticEventMatrix& s) {
    supports = &supportIds;
    sem = s;
    const int n = sem.size();
    touching.assign(n, std::vector<int>());
    const std::vector<uint8_t>& d = sem.data();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (j != i && d[(size_t)i * n + j] == REL_TOUCHING) touching[i].push_back(j);
    absent.assign(n, 0);
    absentIds.clear();
    for (int i = 0; i < n; ++i)
        if ((absent[i] = isAbsentIn(sem, i)) != 0) absentIds.push_back(i);
    support.assign(n, 0);
    for (int id : supportIds)
        if (id < n) support[id] = 1;
    levels = SearchView(*this, nullptr, n, nullptr).computeLevels();
    structures.clear();  // the view below computes them while the cache is empty
    std::vector<StructureSet> sets(n);
    const SearchView view(*this, nullptr, n, &levels);
    for (int i = 0; i < n; ++i) sets[i] = structureSetOf(view, i);
    structures.swap(sets);
}

const RelationChange* SearchView::changedPair(int i, int j) const {
    RelationChange key{std::min(i, j), std::max(i, j), 0, 0};
    auto it = std::lower_bound(changes_->begin(), changes_->end(), key);
    return it != changes_->end() && it->samePair(key) ? &*it : nullptr;
}

Relation SearchView::changedAt(int i, int j) const {
    if (changes_)
        if (const RelationChange* c = changedPair(i, j)) return (Relation)c->to;
    const int n = base_.sem.size();
    if (i >= n || j >= n) return REL_ABSENT;
    return (Relation)base_.sem.data()[(size_t)i * n + j];
}

bool SearchView::isAbsent(int i) const {
    if (i < (int)base_.absent.size() && !base_.absent[i]) return false;
    if (changes_)
        for (const RelationChange& c : *changes_)
            if ((c.i == i || c.j == i) && c.to != REL_ABSENT) return false;
    return size_ > 1;
}

std::vector<int> SearchView::computeLevels() const {
    // Supports are always below (3.2.4): an object's height is its touching distance to a support.
    std::vector<int> level(size_, -1);
    std::deque<int> queue;
    for (int s : *base_.supports)
        if (s < size_) {
            level[s] = 0;
            queue.push_back(s);
        }
    while (!queue.empty()) {
        int i = queue.front();
        queue.pop_front();
        forEachTouching(i, [&](int j) {
            if (level[j] < 0) {
                level[j] = level[i] + 1;
                queue.push_back(j);
            }
        });
    }
    return level;
}

namespace {

// The object every change involves and that loses all its T relations, gains at most one (@p to, else -1)
// and carries nothing (no touching object above it); -1 if the changes are not such a move.
int movedLeaf(const SearchBase& base, const ChangeList& changes, int& to) {
    const int m = changes.front().i;
    const int alt = changes.front().j;
    to = -1;
    int moved = -1;
    for (int candidate : {m, alt}) {
        size_t removed = 0;
        int added = 0, target = -1;
        bool ok = true;
        for (const RelationChange& c : changes) {
            ok = ok && (c.i == candidate || c.j == candidate) && (c.from == REL_TOUCHING || c.to == REL_TOUCHING);
            removed += c.from == REL_TOUCHING;
            if (c.to == REL_TOUCHING) {
                ++added;
                target = c.i == candidate ? c.j : c.i;
            }
        }
        if (ok && candidate < (int)base.touching.size() && removed == base.touching[candidate].size() && added <= 1) {
            moved = candidate;
            to = target;
            break;
        }
    }
    if (moved < 0 || base.levels[moved] <= 0) return -1;
    for (int j : base.touching[moved])
        if (base.levels[j] > base.levels[moved]) return -1;
    return moved;
}

// Levels stay exact under added T relations that create no shortcut: BFS distances d are exact iff the
// supports have 0, every T pair differs by at most 1 and every other reached object has a neighbour one
// lower. So an added pair of placed objects whose levels differ by <= 1 keeps them, and an added object
// touching placed objects whose levels span <= 2 lies one above the lowest. False if that does not apply.
bool levelsAfterAdding(const SearchBase& base, const ChangeList& changes, int size, std::vector<int>& levels) {
    const int n0 = base.sem.size();
    levels = base.levels;
    levels.resize(size, -1);
    std::vector<int> lo(size - n0, INT_MAX), hi(size - n0, -1);
    for (const RelationChange& c : changes) {
        if (c.from == REL_TOUCHING) return false;  // a relation ends: a shortest path may break
        if (c.to != REL_TOUCHING) continue;        // N <-> A: no path changes
        if (c.i >= n0) return false;               // two added objects touch each other
        if (levels[c.i] < 0 || (c.j < n0 && levels[c.j] < 0)) return false;  // a hanging object gets a support
        if (c.j < n0) {
            if (std::abs(levels[c.i] - levels[c.j]) > 1) return false;
            continue;
        }
        lo[c.j - n0] = std::min(lo[c.j - n0], levels[c.i]);
        hi[c.j - n0] = std::max(hi[c.j - n0], levels[c.i]);
    }
    for (int k = 0; k < size - n0; ++k)
        if (hi[k] >= 0) {
            if (hi[k] - lo[k] > 2) return false;
            levels[n0 + k] = lo[k] + 1;
        }
    return true;
}

}  // namespace

std::vector<int> SearchView::levelsAfter(const SearchBase& base, const ChangeList& changes, int size) {
    std::vector<int> levels;
    if (levelsAfterAdding(base, changes, size, levels)) return levels;
    int to = -1;
    const int moved = size == base.sem.size() && !changes.empty() ? movedLeaf(base, changes, to) : -1;
    if (moved < 0) return SearchView(base, &changes, size, nullptr).computeLevels();
    // No other object's shortest path to a support runs through the moved object (a path through it would
    // continue to a higher neighbour, and it has none); as a leaf of `to` it lies one above it.
    levels = base.levels;
    levels[moved] = to >= 0 && levels[to] >= 0 ? levels[to] + 1 : -1;
    return levels;
}

void ChangeRecorder::reset(const SearchView& view) {
    view_ = &view;
    size_ = view.size();
    changes_.clear();
    index_.clear();
    addedRows_.clear();
}

RelationChange* ChangeRecorder::find(int i, int j) {
    if (index_.empty()) {
        for (RelationChange& c : changes_)
            if (c.i == i && c.j == j) return &c;
        return nullptr;
    }
    auto it = index_.find(pairKey(i, j));
    return it == index_.end() ? nullptr : &changes_[it->second];
}

Relation ChangeRecorder::at(int i, int j) const {
    if (i > j) std::swap(i, j);
    if (j >= view_->size()) {
        const std::vector<uint8_t>& row = addedRows_[j - view_->size()];
        return (Relation)row[i];
    }
    const RelationChange* c = find(i, j);
    return c ? (Relation)c->to : view_->at(i, j);
}

void ChangeRecorder::set(int i, int j, Relation r) {
    if (i > j) std::swap(i, j);
    if (j >= view_->size()) {
        addedRows_[j - view_->size()][i] = (uint8_t)r;
        return;
    }
    if (RelationChange* c = find(i, j)) {
        c->to = (uint8_t)r;  // a pair set back to its old value stays listed; take() drops it
        return;
    }
    const Relation old = view_->at(i, j);
    if (old == r) return;
    changes_.push_back(RelationChange{i, j, (uint8_t)old, (uint8_t)r});
    if (changes_.size() == kIndexFrom)
        for (size_t k = 0; k < changes_.size(); ++k) index_[pairKey(changes_[k].i, changes_[k].j)] = k;
    else if (changes_.size() > kIndexFrom)
        index_[pairKey(i, j)] = changes_.size() - 1;
}

int ChangeRecorder::addObject(Relation fill) {
    addedRows_.push_back(std::vector<uint8_t>((size_t)size_, (uint8_t)fill));
    return size_++;
}

int ChangeRecorder::firstAbsent() const {
    for (int l : view_->base().absentIds)
        if (isAbsentIn(*this, l)) return l;
    for (int l = view_->base().sem.size(); l < size_; ++l)
        if (isAbsentIn(*this, l)) return l;
    return -1;
}

const std::vector<int>& ChangeRecorder::touchingOf(int m) const {
    std::vector<int>& out = touching_;
    out.clear();
    if (m < view_->size())
        view_->forEachTouching(m, [&](int j) {
            if (at(m, j) == REL_TOUCHING) out.push_back(j);
        });
    for (const RelationChange& c : changes_)
        if (c.to == REL_TOUCHING && c.from != REL_TOUCHING && (c.i == m || c.j == m))
            out.push_back(c.i == m ? c.j : c.i);
    for (int j = std::max(m + 1, view_->size()); j < size_; ++j)
        if (at(m, j) == REL_TOUCHING) out.push_back(j);
    if (m >= view_->size())
        for (int j = 0; j < m; ++j)
            if (at(m, j) == REL_TOUCHING) out.push_back(j);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

ChangeList ChangeRecorder::take(int& size) const {
    ChangeList out;
    for (const RelationChange& c : changes_)
        if (c.from != c.to) out.push_back(c);
    for (size_t k = 0; k < addedRows_.size(); ++k)
        for (size_t i = 0; i < addedRows_[k].size(); ++i)
            if (addedRows_[k][i] != REL_ABSENT)
                out.push_back(RelationChange{(int)i, view_->size() + (int)k, REL_ABSENT, addedRows_[k][i]});
    std::sort(out.begin(), out.end());
    size = size_;
    return out;
}

}  // namespace detail
}  // namespace sec
}  // namespace cv
