// Bounds and the closest pair of two point sets on a counting-sorted cell grid.
#include "segment_distance.hpp"

namespace cv {
namespace secperc {
namespace detail {

Bounds::Bounds(const std::vector<cv::Vec3f>& pts) : lo(pts[0]), hi(pts[0]) {
    for (const cv::Vec3f& p : pts)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
}

float Bounds::distance(const cv::Vec3f& p) const {
    float s = 0;
    for (int k = 0; k < 3; ++k) {
        float e = std::max(std::max(lo[k] - p[k], p[k] - hi[k]), 0.f);
        s += e * e;
    }
    return std::sqrt(s);
}

float Bounds::gap(const Bounds& o) const {
    float s = 0;
    for (int k = 0; k < 3; ++k) {
        float e = std::max(std::max(lo[k] - o.hi[k], o.lo[k] - hi[k]), 0.f);
        s += e * e;
    }
    return std::sqrt(s);
}

namespace {

std::vector<cv::Vec3f> nearBox(const std::vector<cv::Vec3f>& pts, const Bounds& box, float margin) {
    std::vector<cv::Vec3f> out;
    for (const cv::Vec3f& p : pts)
        if (box.distance(p) <= margin) out.push_back(p);
    return out;
}

/** Points bucketed into cubic cells by a counting sort: the points of one cell are contiguous. */
class CellGrid {
public:
    /** Cells of at least @p cell metres, at most kMaxCells per axis (coarser cells stay exact, only slower). */
    CellGrid(const std::vector<cv::Vec3f>& pts, float cell) : bounds_(pts) {
        cv::Vec3f extent = bounds_.hi - bounds_.lo;
        float size = std::max({cell, extent[0] / kMaxCells, extent[1] / kMaxCells, extent[2] / kMaxCells, 1e-6f});
        inv_ = 1.f / size;
        for (int k = 0; k < 3; ++k) dims_[k] = (int)(extent[k] * inv_) + 1;
        start_.assign((size_t)dims_[0] * dims_[1] * dims_[2] + 1, 0);
        std::vector<int> cellOf(pts.size());
        for (size_t i = 0; i < pts.size(); ++i) ++start_[(cellOf[i] = cellIndex(coords(pts[i]))) + 1];
        for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        sorted_.resize(pts.size());
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (size_t i = 0; i < pts.size(); ++i) sorted_[fill[cellOf[i]]++] = pts[i];
    }

    /** Calls @p visit(p) for every point p in the 27 cells around @p q (all points within one cell size). */
    template <class Visit>
    void forNeighbours(const cv::Vec3f& q, Visit visit) const {
        cv::Vec3i c = coords(q);
        for (int z = std::max(c[2] - 1, 0); z <= std::min(c[2] + 1, dims_[2] - 1); ++z)
            for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, dims_[1] - 1); ++y) {
                int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, dims_[0] - 1);
                if (x0 > x1) continue;
                // the cells x0..x1 of one row are contiguous
                for (int i = start_[cellIndex({x0, y, z})]; i < start_[cellIndex({x1, y, z}) + 1]; ++i)
                    visit(sorted_[i]);
            }
    }

private:
    static constexpr float kMaxCells = 64;
    cv::Vec3i coords(const cv::Vec3f& p) const {
        // points outside the grid clamp to -1 / dims (they still see the border cells)
        cv::Vec3i c;
        for (int k = 0; k < 3; ++k)
            c[k] = std::max(-1, std::min(dims_[k], (int)std::floor((p[k] - bounds_.lo[k]) * inv_)));
        return c;
    }
    int cellIndex(const cv::Vec3i& c) const { return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0]; }
    Bounds bounds_;
    float inv_ = 1;
    int dims_[3] = {1, 1, 1};
    std::vector<int> start_;
    std::vector<cv::Vec3f> sorted_;
};

}  // namespace

ClosestPair closestWithin(const std::vector<cv::Vec3f>& a, const Bounds& boxA, const std::vector<cv::Vec3f>& b,
                          const Bounds& boxB, double margin) {
    ClosestPair best;
    if (boxA.gap(boxB) > margin) return best;
    std::vector<cv::Vec3f> nearA = nearBox(a, boxB, (float)margin), nearB = nearBox(b, boxA, (float)margin);
    if (nearA.empty() || nearB.empty()) return best;
    // bucket the larger side, query the smaller
    const std::vector<cv::Vec3f>& bucketed = nearA.size() >= nearB.size() ? nearA : nearB;
    const std::vector<cv::Vec3f>& queries = nearA.size() >= nearB.size() ? nearB : nearA;
    CellGrid grid(bucketed, (float)margin);
    float best2 = (float)(margin * margin);
    bool found = false;
    for (const cv::Vec3f& q : queries)
        grid.forNeighbours(q, [&](const cv::Vec3f& p) {
            cv::Vec3f d = p - q;
            float d2 = d.dot(d);
            if (d2 <= best2 && (!found || d2 < best2)) {
                best2 = d2;
                found = true;
                best.depth = 0.5 * ((double)p[2] + q[2]);
            }
        });
    if (found) best.distance = std::sqrt((double)best2);
    return best;
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv
