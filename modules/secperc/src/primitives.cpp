// Ray intersection, signed distance and surface samples of the scene primitives (local frame math).
#include "precomp.hpp"

namespace cv {
namespace secperc {

namespace {

/** Keeps the nearest candidate hit with t > tMin. */
struct NearestHit {
    double tMin;
    double t = -1;
    cv::Vec3d normal;
    void offer(double candidate, const cv::Vec3d& n) {
        if (candidate > tMin && (t < 0 || candidate < t)) {
            t = candidate;
            normal = n;
        }
    }
};

void hitBox(const cv::Vec3d& o, const cv::Vec3d& d, const cv::Vec3d& h, NearestHit& hit) {
    // every face plane, kept if the hit lies within the face (handles rays from inside and outside)
    for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] == 0) continue;
        for (int side = -1; side <= 1; side += 2) {
            double t = (side * h[axis] - o[axis]) / d[axis];
            cv::Vec3d p = o + t * d;
            int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            if (std::abs(p[a1]) <= h[a1] && std::abs(p[a2]) <= h[a2]) {
                cv::Vec3d n(0, 0, 0);
                n[axis] = side;
                hit.offer(t, n);
            }
        }
    }
}

void hitSphere(const cv::Vec3d& o, const cv::Vec3d& d, const cv::Vec3d& centre, double r, NearestHit& hit) {
    cv::Vec3d oc = o - centre;
    double b = oc.dot(d), c = oc.dot(oc) - r * r, disc = b * b - c;
    if (disc < 0) return;
    double s = std::sqrt(disc);
    for (double t : {-b - s, -b + s}) hit.offer(t, (oc + t * d) * (1.0 / r));
}

/** The side of a z-axis cylinder of radius r, |z| <= h. */
void hitTube(const cv::Vec3d& o, const cv::Vec3d& d, double r, double h, NearestHit& hit) {
    double a = d[0] * d[0] + d[1] * d[1];
    if (a < 1e-15) return;
    double b = o[0] * d[0] + o[1] * d[1], c = o[0] * o[0] + o[1] * o[1] - r * r, disc = b * b - a * c;
    if (disc < 0) return;
    double s = std::sqrt(disc);
    for (double t : {(-b - s) / a, (-b + s) / a}) {
        cv::Vec3d p = o + t * d;
        if (std::abs(p[2]) <= h) hit.offer(t, cv::Vec3d(p[0] / r, p[1] / r, 0));
    }
}

void hitCaps(const cv::Vec3d& o, const cv::Vec3d& d, double r, double h, NearestHit& hit) {
    if (d[2] == 0) return;
    for (int side = -1; side <= 1; side += 2) {
        double t = (side * h - o[2]) / d[2];
        cv::Vec3d p = o + t * d;
        if (p[0] * p[0] + p[1] * p[1] <= r * r) hit.offer(t, cv::Vec3d(0, 0, side));
    }
}

}  // namespace

double Primitive::intersect(const cv::Vec3d& origin, const cv::Vec3d& dir, double tMin, cv::Vec3d& normal) const {
    cv::Matx33d rt = rotation.t();
    cv::Vec3d o = rt * (origin - centre), d = rt * dir;
    NearestHit hit{tMin, -1, cv::Vec3d()};
    switch (shape) {
        case SHAPE_BOX:
            hitBox(o, d, size, hit);
            break;
        case SHAPE_SPHERE:
            hitSphere(o, d, cv::Vec3d(0, 0, 0), size[0], hit);
            break;
        case SHAPE_CYLINDER:
            hitTube(o, d, size[0], size[2], hit);
            hitCaps(o, d, size[0], size[2], hit);
            break;
        case SHAPE_CAPSULE:
            hitTube(o, d, size[0], size[2], hit);
            hitSphere(o, d, cv::Vec3d(0, 0, size[2]), size[0], hit);
            hitSphere(o, d, cv::Vec3d(0, 0, -size[2]), size[0], hit);
            break;
    }
    if (hit.t > 0) normal = rotation * hit.normal;
    return hit.t;
}

double Primitive::signedDistance(const cv::Vec3d& p) const {
    cv::Vec3d q = rotation.t() * (p - centre);
    switch (shape) {
        case SHAPE_BOX: {
            cv::Vec3d e(std::abs(q[0]) - size[0], std::abs(q[1]) - size[1], std::abs(q[2]) - size[2]);
            cv::Vec3d outside(std::max(e[0], 0.0), std::max(e[1], 0.0), std::max(e[2], 0.0));
            return cv::norm(outside) + std::min(std::max(e[0], std::max(e[1], e[2])), 0.0);
        }
        case SHAPE_SPHERE:
            return cv::norm(q) - size[0];
        case SHAPE_CYLINDER: {
            double er = std::hypot(q[0], q[1]) - size[0], ez = std::abs(q[2]) - size[2];
            return std::min(std::max(er, ez), 0.0) + std::hypot(std::max(er, 0.0), std::max(ez, 0.0));
        }
        case SHAPE_CAPSULE: {
            double z = std::min(std::max(q[2], -size[2]), size[2]);
            return cv::norm(q - cv::Vec3d(0, 0, z)) - size[0];
        }
    }
    return 0;
}

std::vector<cv::Vec3d> Primitive::surfaceSamples(int count) const {
    // Rays from the centre along a Fibonacci sphere hit every solid here (all are star-shaped about it).
    CV_CheckGT(count, 0, "surfaceSamples: count");
    std::vector<cv::Vec3d> out;
    out.reserve(count);
    const double golden = CV_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        double z = 1.0 - (2.0 * i + 1.0) / count, r = std::sqrt(1.0 - z * z), a = golden * i;
        cv::Vec3d dir = rotation * cv::Vec3d(r * std::cos(a), r * std::sin(a), z), n;
        double t = intersect(centre, dir, 0.0, n);
        if (t > 0) out.push_back(centre + t * dir);
    }
    return out;
}

cv::Vec2d Primitive::zRange() const {
    // half height of the solid along world z, from the world-z row of the rotation
    cv::Vec3d zr(rotation(2, 0), rotation(2, 1), rotation(2, 2));
    double half = 0;
    switch (shape) {
        case SHAPE_BOX:
            half = std::abs(zr[0]) * size[0] + std::abs(zr[1]) * size[1] + std::abs(zr[2]) * size[2];
            break;
        case SHAPE_SPHERE:
            half = size[0];
            break;
        case SHAPE_CYLINDER:
            half = std::abs(zr[2]) * size[2] + size[0] * std::sqrt(std::max(0.0, 1.0 - zr[2] * zr[2]));
            break;
        case SHAPE_CAPSULE:
            half = std::abs(zr[2]) * size[2] + size[0];
            break;
    }
    return cv::Vec2d(centre[2] - half, centre[2] + half);
}

double primitiveDistance(const Primitive& a, const Primitive& b, int samples) {
    double best = 1e300;
    for (const cv::Vec3d& p : a.surfaceSamples(samples)) best = std::min(best, b.signedDistance(p));
    for (const cv::Vec3d& p : b.surfaceSamples(samples)) best = std::min(best, a.signedDistance(p));
    return std::max(best, 0.0);
}

namespace {

/** True if a point of @p moving, translated by t * d with t in (0, reach], enters @p fixed (sliding
    along a contact face is free). */
bool sweepHits(const std::vector<cv::Vec3d>& moving, const Primitive& fixed, const cv::Vec3d& d, double reach) {
    const double step = 0.0005;
    for (const cv::Vec3d& p : moving) {
        if (fixed.signedDistance(p + step * d) < -1e-7)  // a touching point moving inwards
            return true;
        cv::Vec3d n;
        double t = fixed.intersect(p, d, 1e-6, n);
        if (t > 0 && t <= reach) return true;
    }
    return false;
}

}  // namespace

std::vector<bool> sweptFreeDirections(const Primitive& a, const Primitive& b, const std::vector<cv::Vec3d>& directions,
                                      double reach, int samples) {
    CV_CheckGT(reach, 0.0, "sweptFreeDirections: reach");
    std::vector<cv::Vec3d> sa = a.surfaceSamples(samples), sb = b.surfaceSamples(samples);
    std::vector<uchar> free(directions.size());  // bytes: threads write neighbouring entries
    cv::parallel_for_(cv::Range(0, (int)directions.size()), [&](const cv::Range& r) {
        for (int i = r.start; i < r.end; ++i) {
            cv::Vec3d d = cv::normalize(directions[i]);
            free[i] = !sweepHits(sa, b, d, reach) && !sweepHits(sb, a, -d, reach);
        }
    });
    return std::vector<bool>(free.begin(), free.end());
}

}  // namespace secperc
}  // namespace cv
