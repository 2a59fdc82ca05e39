// Geometric reasoning (3.2.3, Fig. 3.8): the thesis algorithm and the improved default.
#include "pcl_backend.hpp"
#include <opencv2/core/utility.hpp>
#include <unordered_map>

namespace cv {
namespace secperc {

bool DirectionCone::contains(const cv::Vec3d& d) const {
    double n = cv::norm(d);
    return n > 0 && std::acos(std::max(-1.0, std::min(1.0, axis.dot(d) / n))) <= halfAngle;
}

bool DirectionSet::isFree(const cv::Vec3d& d) const {
    for (const DirectionCone& c : forbidden)
        if (c.contains(d)) return false;
    return true;
}

void DirectionSet::addSupport(const cv::Vec3d& down) {
    DirectionCone c;
    c.axis = cv::normalize(down);
    c.halfAngle = CV_PI / 2;
    forbidden.push_back(c);
}

void DirectionSet::merge(const DirectionSet& other) {
    forbidden.insert(forbidden.end(), other.forbidden.begin(), other.forbidden.end());
}

cv::Vec3d DirectionSet::largestFreeCone(double* halfAngle, int samples) const {
    if (forbidden.empty()) {
        if (halfAngle) *halfAngle = CV_PI;
        return cv::Vec3d(0, 0, 1);
    }
    // clearance of a direction: its angular distance to the nearest forbidden cone
    double best = 0;
    cv::Vec3d centre(0, 0, 0);
    for (const cv::Vec3d& d : sphereDirections(samples)) {
        double clearance = CV_PI;
        for (const DirectionCone& c : forbidden)
            clearance = std::min(clearance, std::acos(std::max(-1.0, std::min(1.0, c.axis.dot(d)))) - c.halfAngle);
        if (clearance > best) {
            best = clearance;
            centre = d;
        }
    }
    if (halfAngle) *halfAngle = best;
    return centre;
}

double DirectionSet::freeSolidAngle(int samples) const {
    int free = 0;
    std::vector<cv::Vec3d> dirs = sphereDirections(samples);
    for (const cv::Vec3d& d : dirs) free += isFree(d);
    return 4 * CV_PI * free / dirs.size();
}

std::vector<cv::Vec3d> sphereDirections(int n) {
    CV_CheckGT(n, 0, "sphereDirections: n");
    std::vector<cv::Vec3d> out(n);
    const double golden = CV_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
        out[i] = cv::Vec3d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return out;
}

namespace {

/** Voxel grid: the centroid of the points in every occupied cell. */
std::vector<cv::Vec3f> voxelise(const std::vector<cv::Vec3f>& pts, double size) {
    struct Cell {
        cv::Vec3d sum = cv::Vec3d(0, 0, 0);
        int n = 0;
    };
    std::unordered_map<long long, Cell> cells;
    cells.reserve(pts.size());  // no rehashing while filling
    std::vector<long long> order;
    for (const cv::Vec3f& p : pts) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
        long long key = 0;
        for (int k = 0; k < 3; ++k) key = key * 2000003LL + (long long)std::floor(p[k] / size) + 1000000LL;
        Cell& c = cells[key];
        if (c.n == 0) order.push_back(key);
        c.sum += cv::Vec3d(p);
        ++c.n;
    }
    std::vector<cv::Vec3f> out;
    for (long long key : order)  // insertion order: deterministic
        out.push_back(cv::Vec3f(cells[key].sum * (1.0 / cells[key].n)));
    return out;
}

std::vector<cv::Vec3f> voxeliseAtMost(const std::vector<cv::Vec3f>& pts, double size, int maxVoxels) {
    std::vector<cv::Vec3f> v = voxelise(pts, size);
    while ((int)v.size() > maxVoxels) {
        size *= 1.3;
        v = voxelise(pts, size);
    }
    return v;
}

/** Thesis: the first local maximum of the histogram of all voxel-pair distances. */
double firstHistogramMaximum(const std::vector<cv::Vec3f>& va, const std::vector<cv::Vec3f>& vb, int bins) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    std::vector<double> d;
    d.reserve(va.size() * vb.size());
    for (const cv::Vec3f& p : va)
        for (const cv::Vec3f& q : vb) {
            d.push_back(cv::norm(p - q));
            lo = std::min(lo, d.back());
            hi = std::max(hi, d.back());
        }
    double width = std::max(hi - lo, 1e-9) / bins;
    std::vector<int> h(bins, 0);
    for (double x : d) ++h[std::min(bins - 1, (int)((x - lo) / width))];
    for (int i = 0; i < bins; ++i) {
        bool left = i == 0 || h[i] >= h[i - 1], right = i == bins - 1 || h[i] >= h[i + 1];
        if (h[i] > 0 && left && right) return lo + (i + 0.5) * width;
    }
    return hi;
}

DirectionSet reasonThesis(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b, const ReasoningParams& p) {
    std::vector<cv::Vec3f> va = voxelise(a, p.voxel), vb = voxelise(b, p.voxel);
    double cut = firstHistogramMaximum(va, vb, p.histogramBins);
    std::vector<cv::Vec3f> normals = detail::estimateNormals(va, p.normalNeighbours, cv::Vec3f(p.viewpoint));
    std::vector<cv::Vec3f> selected;
    double closest = std::numeric_limits<double>::infinity();
    int closestIndex = 0;
    for (size_t i = 0; i < va.size(); ++i) {
        double m = std::numeric_limits<double>::infinity();
        for (const cv::Vec3f& q : vb) m = std::min(m, (double)cv::norm(va[i] - q));
        if (m < closest) {
            closest = m;
            closestIndex = (int)i;
        }
        if (m < cut && cv::norm(normals[i]) > 0) selected.push_back(normals[i]);
    }
    if (selected.empty()) selected.push_back(normals[closestIndex]);
    int k = std::min<int>(p.k, (int)selected.size());
    cv::Mat samples((int)selected.size(), 3, CV_32F, selected.data()), labels, centres;
    cv::RNG saved = cv::theRNG();
    cv::theRNG() = cv::RNG(p.seed);  // cv::kmeans draws from theRNG: keep the result reproducible
    cv::kmeans(samples, k, labels, cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-4), 3,
               cv::KMEANS_PP_CENTERS, centres);
    cv::theRNG() = saved;
    DirectionSet set;
    for (int c = 0; c < centres.rows; ++c) {
        cv::Vec3d axis(centres.at<float>(c, 0), centres.at<float>(c, 1), centres.at<float>(c, 2));
        if (cv::norm(axis) < 1e-9) continue;
        DirectionCone cone;
        cone.axis = cv::normalize(axis);
        cone.halfAngle = CV_PI / 2;  // a half-sphere around every cluster centre
        set.forbidden.push_back(cone);
    }
    return set;
}

/** Spherical k-means of the unit vectors @p u: centres from a strided sample of at most kMeansSample (8192) of them
    (farthest-point start from a seeded first centre, 12 Lloyd iterations), then every vector of @p u is given
    to its nearest centre and each cone is widened to hold all its members plus @p margin, so the cones cover
    every direction of @p u however the sample fell. */
std::vector<DirectionCone> sphericalKMeans(const std::vector<cv::Vec3f>& u, int k, uint64 seed, double margin) {
    const int kMeansSample = 8192;
    const size_t stride = (u.size() + kMeansSample - 1) / kMeansSample;
    std::vector<cv::Vec3f> sample;
    for (size_t i = 0; i < u.size(); i += stride) sample.push_back(u[i]);
    cv::RNG rng(seed);
    std::vector<cv::Vec3f> centres{sample[rng.uniform(0, (int)sample.size())]};
    std::vector<float> nearest(sample.size(), 4.f);  // 1 - cos to the nearest centre so far
    while ((int)centres.size() < k) {
        float far = -1;
        int pick = 0;
        for (int i = 0; i < (int)sample.size(); ++i) {
            nearest[i] = std::min(nearest[i], 1 - sample[i].dot(centres.back()));
            if (nearest[i] > far) {
                far = nearest[i];
                pick = i;
            }
        }
        if (far < 1e-6f) break;  // fewer distinct directions than k
        centres.push_back(sample[pick]);
    }
    auto nearestCentre = [&](const cv::Vec3f& d) {
        int best = 0;
        float bestCos = d.dot(centres[0]);
        for (int c = 1; c < (int)centres.size(); ++c) {
            float cosine = d.dot(centres[c]);
            if (cosine > bestCos) {
                bestCos = cosine;
                best = c;
            }
        }
        return best;
    };
    for (int iter = 0; iter < 12; ++iter) {
        std::vector<cv::Vec3d> sums(centres.size(), cv::Vec3d(0, 0, 0));
        for (const cv::Vec3f& d : sample) sums[nearestCentre(d)] += cv::Vec3d(d);
        for (size_t c = 0; c < centres.size(); ++c)
            if (cv::norm(sums[c]) > 1e-12) centres[c] = cv::Vec3f(cv::normalize(sums[c]));
    }
    // the widest member of every cluster over all of u, in parallel
    std::vector<float> minCos(centres.size(), 1.f);
    cv::Mutex lock;
    cv::parallel_for_(cv::Range(0, (int)u.size()), [&](const cv::Range& r) {
        std::vector<float> local(centres.size(), 1.f);
        for (int i = r.start; i < r.end; ++i) {
            int c = nearestCentre(u[i]);
            local[c] = std::min(local[c], u[i].dot(centres[c]));
        }
        cv::AutoLock guard(lock);
        for (size_t c = 0; c < local.size(); ++c) minCos[c] = std::min(minCos[c], local[c]);
    });
    std::vector<DirectionCone> cones(centres.size());
    for (size_t c = 0; c < centres.size(); ++c) {
        cones[c].axis = cv::normalize(cv::Vec3d(centres[c]));
        cones[c].halfAngle = std::min(CV_PI, std::acos(std::max(-1.0, std::min(1.0, (double)minCos[c]))) + margin);
    }
    return cones;
}

/** The seen surface plus copies pushed behind it along the viewing rays (the object's unseen volume). */
std::vector<cv::Vec3f> withHiddenVolume(const std::vector<cv::Vec3f>& pts, const ReasoningParams& p) {
    std::vector<cv::Vec3f> out = pts;
    if (p.hiddenDepth <= 0) return out;
    cv::Vec3f eye(p.viewpoint);
    for (const cv::Vec3f& q : pts) {
        cv::Vec3f ray = q - eye;
        float n = (float)cv::norm(ray);
        if (n < 1e-6f) continue;
        for (int step = 1; step <= 2; ++step) out.push_back(q + ray * float(p.hiddenDepth * step / 2 / n));
    }
    return out;
}

/** @p q-quantile (0..1) of @p values (reordered). */
float quantile(std::vector<float>& values, double q) {
    const size_t k = std::min(values.size() - 1, (size_t)(q * (values.size() - 1) + 0.5));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
}

/** Contact normal of a touching pair from its near voxels (A's within the contact distance of B and B's of A):
    the direction of least penetration, the d in which A's near voxels extend least past B's (90 % / 10 %
    quantiles of the projections, robust to single noisy voxels), i.e. the normal of the touching face, pointing
    from A into B. The mean of the near pairs' unit vectors, used before, leans towards where the overlap
    happens to lie: a knife touching the front face of its holder got an axis pointing mostly down, and a lift
    with a small component into the face came out free. */
cv::Vec3d leastPenetrationDirection(const std::vector<cv::Vec3f>& nearA, const std::vector<cv::Vec3f>& nearB) {
    std::vector<float> pa(nearA.size()), pb(nearB.size());
    double best = std::numeric_limits<double>::infinity();
    cv::Vec3d normal(0, 0, 1);
    auto consider = [&](const cv::Vec3d& d) {
        const cv::Vec3f df(d);
        for (size_t i = 0; i < nearA.size(); ++i) pa[i] = nearA[i].dot(df);
        for (size_t i = 0; i < nearB.size(); ++i) pb[i] = nearB[i].dot(df);
        const double depth = quantile(pa, 0.9) - quantile(pb, 0.1);
        if (depth < best) {
            best = depth;
            normal = d;
        }
    };
    for (const cv::Vec3d& d : sphereDirections(1000)) consider(d);  // about 6.4 degrees apart
    // then around the best in finer tangent steps (3 and 1 degrees)
    for (double stepDeg : {3.0, 1.0}) {
        const cv::Vec3d centre = normal;
        const cv::Vec3d u =
            cv::normalize(centre.cross(std::abs(centre[2]) < 0.9 ? cv::Vec3d(0, 0, 1) : cv::Vec3d(1, 0, 0)));
        const cv::Vec3d v = centre.cross(u);
        const double step = std::tan(stepDeg * CV_PI / 180);
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j)
                if (i != 0 || j != 0) consider(cv::normalize(centre + u * (i * step) + v * (j * step)));
    }
    return normal;
}

DirectionSet reasonImproved(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b,
                            const ReasoningParams& p) {
    std::vector<cv::Vec3f> va = voxeliseAtMost(withHiddenVolume(a, p), p.voxel, p.maxVoxels);
    std::vector<cv::Vec3f> vb = voxeliseAtMost(withHiddenVolume(b, p), p.voxel, p.maxVoxels);
    // all voxel pairs twice (closest, then directions): brute force on <= maxVoxels^2 pairs, vectorisable
    float closest2 = std::numeric_limits<float>::infinity();
    for (const cv::Vec3f& q : va)
        for (const cv::Vec3f& r : vb) {
            cv::Vec3f d = r - q;
            closest2 = std::min(closest2, d.dot(d));
        }
    const double closest = std::sqrt((double)closest2);
    DirectionSet set;
    if (closest > p.reach) return set;  // B cannot be reached
    const float reach2 = float(p.reach * p.reach), voxel2 = float(p.voxel * p.voxel);
    const float contact2 = float((closest + 2 * p.voxel) * (closest + 2 * p.voxel));
    std::vector<cv::Vec3f> u;
    u.reserve(va.size() * vb.size());
    std::vector<uchar> nearA(va.size(), 0), nearB(vb.size(), 0);
    for (size_t i = 0; i < va.size(); ++i)
        for (size_t j = 0; j < vb.size(); ++j) {
            cv::Vec3f d = vb[j] - va[i];
            float len2 = d.dot(d);
            if (len2 > reach2) continue;
            if (len2 <= contact2) nearA[i] = nearB[j] = 1;
            if (len2 >= voxel2) u.push_back(d * (1.f / std::sqrt(len2)));
        }
    if (!u.empty())
        set.forbidden = sphericalKMeans(u, std::min<int>(p.k, (int)u.size()), p.seed, p.marginDeg * CV_PI / 180);
    if (closest <= p.contactDistance) {
        std::vector<cv::Vec3f> touchingA, touchingB;
        for (size_t i = 0; i < va.size(); ++i)
            if (nearA[i]) touchingA.push_back(va[i]);
        for (size_t j = 0; j < vb.size(); ++j)
            if (nearB[j]) touchingB.push_back(vb[j]);
        DirectionCone half;
        half.axis = leastPenetrationDirection(touchingA, touchingB);
        half.halfAngle = std::min(CV_PI, CV_PI / 2 + p.marginDeg * CV_PI / 180);  // touching: all towards B
        set.forbidden.push_back(half);
    }
    return set;
}

void checkPoints(const std::vector<cv::Vec3f>& pts, const char* name) {
    for (const cv::Vec3f& p : pts)
        if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) return;
    CV_Error(cv::Error::StsBadArg,
             std::string("reasonDirections: ") + name + (pts.empty() ? " is empty" : " has no finite point"));
}

}  // namespace

DirectionSet reasonDirections(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b,
                              const ReasoningParams& params) {
    checkPoints(a, "a");
    checkPoints(b, "b");
    CV_CheckGT(params.voxel, 0.0, "reasonDirections: params.voxel");
    CV_CheckGE(params.k, 1, "reasonDirections: params.k");
    CV_CheckGE(params.histogramBins, 2, "reasonDirections: params.histogramBins");
    CV_CheckGT(params.reach, 0.0, "reasonDirections: params.reach");
    CV_CheckGE(params.maxVoxels, 8, "reasonDirections: params.maxVoxels");
    return params.mode == REASON_THESIS ? reasonThesis(a, b, params) : reasonImproved(a, b, params);
}

}  // namespace secperc
}  // namespace cv
