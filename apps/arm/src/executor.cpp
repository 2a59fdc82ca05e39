// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Plan step -> primitives from the perceived geometry (see executor.hpp).
#include "arm/executor.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace rv {
namespace arm {

namespace {

std::string vec(const cv::Vec3d& v) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(3);
    s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
    return s.str();
}

/** Gap between the axis-aligned boxes around two point sets (0 if they overlap). */
double boxGap(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b) {
    cv::Vec3f loA(1e9f, 1e9f, 1e9f), hiA(-1e9f, -1e9f, -1e9f), loB = loA, hiB = hiA;
    for (const cv::Vec3f& p : a)
        for (int k = 0; k < 3; ++k) loA[k] = std::min(loA[k], p[k]), hiA[k] = std::max(hiA[k], p[k]);
    for (const cv::Vec3f& p : b)
        for (int k = 0; k < 3; ++k) loB[k] = std::min(loB[k], p[k]), hiB[k] = std::max(hiB[k], p[k]);
    double g2 = 0;
    for (int k = 0; k < 3; ++k) {
        const double g = std::max({0.f, loB[k] - hiA[k], loA[k] - hiB[k]});
        g2 += g * g;
    }
    return std::sqrt(g2);
}

/** Scene object @p object of @p seen with the points of the unmatched segments that are part of it
    (ExecutorParams::partsMoveAlong): the object the reasoning moves, as its obstacles are joined with their
    parts. */
PerceivedObject withParts(int object, const Perception& seen, const ExecutorParams& params) {
    PerceivedObject whole = seen.objects[object];
    if (!params.unmatchedAreObstacles || !params.partsMoveAlong) return whole;
    for (const PerceivedObject& part : seen.unmatched)
        if (part.partOf == object) whole.points.insert(whole.points.end(), part.points.begin(), part.points.end());
    return whole;
}

/** The perceived point sets near scene object @p object that the reasoning and the sweep test it against: every
    seen object but @p object and @p exclude (with the unmatched segments that are part of it: one contact, one
    touching face) and every other unmatched segment, each within neighbourRadius; @p ids (if given) receives the
    scene object of each set (-1: an unmatched segment of its own). */
std::vector<std::vector<cv::Vec3f>> obstacleSets(int object, int exclude, const Perception& seen,
                                                 const ExecutorParams& params, std::vector<int>* ids = nullptr) {
    std::vector<std::vector<cv::Vec3f>> sets;
    const PerceivedObject main = withParts(object, seen, params);
    int id = -1;
    auto add = [&](std::vector<cv::Vec3f>&& points) {
        if (points.empty() || boxGap(main.points, points) > params.neighbourRadius) return;
        sets.push_back(points);
        if (ids) ids->push_back(id);
    };
    const std::vector<PerceivedObject> none;
    const std::vector<PerceivedObject>& unmatched = params.unmatchedAreObstacles ? seen.unmatched : none;
    for (int s = 1; s < (int)seen.objects.size(); ++s) {
        if (s == object || s == exclude || !seen.objects[s].seen) continue;
        std::vector<cv::Vec3f> points = seen.objects[s].points;
        for (const PerceivedObject& part : unmatched)
            if (part.partOf == s) points.insert(points.end(), part.points.begin(), part.points.end());
        id = s;
        add(std::move(points));
    }
    id = -1;
    for (const PerceivedObject& o : unmatched)  // something of no known colour is still in the way
        if (o.partOf < 0 || (o.partOf != object && o.partOf != exclude && !seen.objects[o.partOf].seen))
            add(std::vector<cv::Vec3f>(o.points));
    return sets;
}

/** The points of @p of within @p reach of a point of @p to (every stride-th point of @p to is looked at, at most
    about 800: the touching points of a contact). */
std::vector<cv::Vec3d> pointsNear(const std::vector<cv::Vec3f>& of, const std::vector<cv::Vec3f>& to, double reach) {
    std::vector<cv::Vec3d> near;
    if (to.empty()) return near;
    const int stride = std::max(1, (int)to.size() / 800);
    cv::Vec3f lo(1e9f, 1e9f, 1e9f), hi(-1e9f, -1e9f, -1e9f);
    for (const cv::Vec3f& a : to)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], a[k]), hi[k] = std::max(hi[k], a[k]);
    const double reach2 = reach * reach;
    for (const cv::Vec3f& q : of) {
        bool inside = true;
        for (int k = 0; k < 3; ++k) inside &= q[k] > lo[k] - reach && q[k] < hi[k] + reach;
        if (!inside) continue;
        for (size_t i = 0; i < to.size(); i += stride) {
            const cv::Vec3f r = to[i] - q;
            if ((double)r.dot(r) < reach2) {
                near.emplace_back(q);
                break;
            }
        }
    }
    return near;
}

/** The cone into the face of @p obstacle that @p main touches (ExecutorParams::faceContacts); false if the
    obstacle's touching points are too few or do not lie on a plane. */
bool faceContactCone(const PerceivedObject& main, const std::vector<cv::Vec3f>& obstacle, const cv::Vec3d& viewpoint,
                     const ExecutorParams& p, cv::secperc::DirectionCone& cone) {
    const std::vector<cv::Vec3d> touching = pointsNear(obstacle, main.points, p.reasoningParams.contactDistance);
    if ((int)touching.size() < p.faceMinPoints) return false;
    // the face's normal: the mean of the local normals (least principal axis of the obstacle's points within
    // faceRadius) at the touching points, each turned away from the camera (into the seen surface); a face only if
    // they agree
    cv::Vec3d sum(0, 0, 0);
    int planar = 0;
    for (const cv::Vec3d& t : touching) {
        // the patch's scatter accumulated in place (no point list, no cv::PCA allocation per touching point)
        cv::Vec3d first(0, 0, 0);
        cv::Matx33d second = cv::Matx33d::zeros();
        int count = 0;
        for (const cv::Vec3f& q : obstacle) {
            const cv::Vec3d r = cv::Vec3d(q) - t;  // relative to t: no cancellation in the scatter
            if (cv::norm(r) >= p.faceRadius) continue;
            first += r;
            second += r * r.t();
            ++count;
        }
        if (count < 6) continue;
        const cv::Vec3d mean = first * (1.0 / count);
        cv::Matx33d covariance = second * (1.0 / count) - mean * mean.t(), vectors;
        cv::Vec3d values;
        cv::eigen(covariance, values, vectors);  // descending, eigenvectors as rows
        const double middle = std::sqrt(std::max(0.0, values[1])), least = std::sqrt(std::max(0.0, values[2]));
        if (middle <= 0 || least > p.facePlanarity * middle) continue;  // an edge or a corner: no normal
        cv::Vec3d n(vectors(2, 0), vectors(2, 1), vectors(2, 2));
        // the seen surface faces the camera: its outward normal points to the viewpoint, the inward one away
        if ((viewpoint - t).dot(n) > 0) n = -n;
        sum += n;
        ++planar;
    }
    if (planar < p.faceMinPoints || cv::norm(sum) < p.faceAgreement * planar) return false;
    const cv::Vec3d normal = sum;
    cone.axis = cv::normalize(normal);
    cone.halfAngle = p.faceConeDeg * CV_PI / 180;
    return true;
}

/** The cone towards @p obstacle's inside that @p main touches from the side (ExecutorParams::solidContacts): the
    obstacle is taken as a solid, the box around its perceived points (footprint cv::minAreaRect, up to its highest
    point), so the volume hidden behind its seen surfaces counts as occupied; main's touching points (those within
    contactDistance of the obstacle's points) below its top make a side contact, and the horizontal direction
    from their centroid to the footprint's centre is the way into the solid. False if fewer than solidMinPoints
    of main's points touch, if they lie on the obstacle's top (main rests on it: the support's "down" covers it) or
    over the footprint's centre. @p believed: the scene the arm believes has main touching the obstacle; if the
    points show too few touching points, the contact is hidden in this look (ExecutorParams::believedContacts): all
    of main's points stand for the touching ones, wherever they lie (the obstacle's seen top may be too low). */
bool solidContactCone(const PerceivedObject& main, const std::vector<cv::Vec3f>& obstacle, bool believed,
                      const ExecutorParams& p, cv::secperc::DirectionCone& cone) {
    std::vector<cv::Vec3d> touching = pointsNear(main.points, obstacle, p.reasoningParams.contactDistance);
    const bool hidden = (int)touching.size() < p.solidMinPoints && believed && p.believedContacts;
    if (hidden) touching.assign(main.points.begin(), main.points.end());
    if ((int)touching.size() < p.solidMinPoints) return false;
    std::vector<cv::Point2f> footprint;
    footprint.reserve(obstacle.size());
    float top = -1e9f;
    for (const cv::Vec3f& q : obstacle) {
        footprint.emplace_back(q[0], q[1]);
        top = std::max(top, q[2]);
    }
    cv::Vec3d contact(0, 0, 0);
    for (const cv::Vec3d& t : touching) contact += t;
    contact *= 1.0 / (double)touching.size();
    if (!hidden && contact[2] > top - p.solidTopMargin) return false;
    const cv::Point2f centre = cv::minAreaRect(footprint).center;
    const cv::Vec3d inward(centre.x - contact[0], centre.y - contact[1], 0);
    if (cv::norm(inward) < 1e-3) return false;
    cone.axis = cv::normalize(inward);
    cone.halfAngle = p.faceConeDeg * CV_PI / 180;
    return true;
}

/** Forbidden directions of @p main against @p obstacles (3.2.3) and their touching faces; the support's "down"
    half-sphere when @p withSupport. @p believed[i]: the believed scene has main touching obstacle i (may be empty). */
cv::secperc::DirectionSet forbiddenDirections(const PerceivedObject& main,
                                              const std::vector<std::vector<cv::Vec3f>>& obstacles, bool withSupport,
                                              const cv::Vec3d& viewpoint, const ExecutorParams& params,
                                              const std::vector<bool>& believed = {}) {
    cv::secperc::DirectionSet set;
    if (withSupport) set.addSupport(cv::Vec3d(0, 0, -1));
    cv::secperc::ReasoningParams rp = params.reasoningParams;
    rp.viewpoint = viewpoint;
    for (size_t i = 0; i < obstacles.size(); ++i) {
        const std::vector<cv::Vec3f>& points = obstacles[i];
        set.merge(cv::secperc::reasonDirections(main.points, points, rp));
        cv::secperc::DirectionCone face;
        if (params.faceContacts && faceContactCone(main, points, viewpoint, params, face))
            set.forbidden.push_back(face);
        cv::secperc::DirectionCone solid;
        if (params.solidContacts && solidContactCone(main, points, i < believed.size() && believed[i], params, solid))
            set.forbidden.push_back(solid);
    }
    return set;
}

/** Does moving @p main along @p d run into @p obstacles (sweptHits over every set)? */
bool sweepCollides(const PerceivedObject& main, const std::vector<std::vector<cv::Vec3f>>& obstacles,
                   const cv::Vec3d& d, const ExecutorParams& p) {
    int hits = 0;
    for (const std::vector<cv::Vec3f>& points : obstacles)
        hits += sweptHits(main.points, main.centroid, points, d, p.sweepReach, p.sweepRadius, p.gripperRadius);
    return hits > p.sweepHits;
}

/** Angle (radians) from @p d to the nearest forbidden cone of @p set (negative inside one). */
double clearance(const cv::secperc::DirectionSet& set, const cv::Vec3d& d) {
    double c = CV_PI;
    for (const cv::secperc::DirectionCone& cone : set.forbidden)
        c = std::min(c, std::acos(std::max(-1.0, std::min(1.0, d.dot(cone.axis)))) - cone.halfAngle);
    return c;
}

/** The free direction of largest clearance whose sweep does not collide, starting with the cone centre @p centre;
    zero if none of the sweepCandidates best ones is free. */
cv::Vec3d sweptFreeApproach(const PerceivedObject& main, const std::vector<std::vector<cv::Vec3f>>& obstacles,
                            const cv::secperc::DirectionSet& set, const cv::Vec3d& centre, double* half,
                            const ExecutorParams& p) {
    if (!sweepCollides(main, obstacles, centre, p)) return centre;
    std::vector<std::pair<double, cv::Vec3d>> free;
    for (const cv::Vec3d& d : cv::secperc::sphereDirections(2000)) {
        const double c = clearance(set, d);
        if (c > 0) free.emplace_back(c, d);
    }
    std::sort(
        free.begin(), free.end(),
        [](const std::pair<double, cv::Vec3d>& a, const std::pair<double, cv::Vec3d>& b) { return a.first > b.first; });
    for (size_t i = 0; i < free.size() && (int)i < p.sweepCandidates; ++i)
        if (!sweepCollides(main, obstacles, free[i].second, p)) {
            *half = free[i].first;
            return free[i].second;
        }
    *half = 0;
    return cv::Vec3d(0, 0, 0);
}

/** @p d turned by @p deg degrees about the vertical. */
cv::Vec3d turned(const cv::Vec3d& d, double deg) {
    const double a = deg * CV_PI / 180, c = std::cos(a), s = std::sin(a);
    return cv::Vec3d(c * d[0] - s * d[1], s * d[0] + c * d[1], d[2]);
}

double elapsedMs(int64 start) { return (cv::getTickCount() - start) * 1000.0 / cv::getTickFrequency(); }

cv::Vec2d xy(const cv::Vec3d& v) { return cv::Vec2d(v[0], v[1]); }

/** Is a footprint of radius @p r at @p c clear of every seen object but @p a and @p b? */
bool clearAt(const cv::Vec2d& c, double r, double margin, int a, int b, const Perception& seen) {
    for (int s = 1; s < (int)seen.objects.size(); ++s) {
        const PerceivedObject& o = seen.objects[s];
        if (s == a || s == b || !o.seen) continue;
        if (cv::norm(c - xy(o.centroid)) < r + o.radius + margin) return false;
    }
    return true;
}

/** Where to put @p object down on @p support: on the table the free spot nearest the object, on another
    object the point of its top nearest the top's centre that keeps clear of the other objects. */
bool placeSpot(int object, int support, const Perception& seen, const ExecutorParams& p, cv::Vec3d& spot,
               std::string& why) {
    const PerceivedObject& main = seen.objects[object];
    const double r = main.radius + 0.01;  // the unseen back of the object
    bool found = false;
    double best = 1e9;
    if (support == 0) {
        for (double x = p.tableMin[0]; x <= p.tableMax[0] + 1e-9; x += p.grid)
            for (double y = p.tableMin[1]; y <= p.tableMax[1] + 1e-9; y += p.grid) {
                const cv::Vec2d c(x, y);
                const double cost = cv::norm(c - xy(main.centroid));
                if (cost < best && clearAt(c, r, p.clearance, object, -1, seen)) {
                    best = cost;
                    spot = cv::Vec3d(x, y, 0);
                    found = true;
                }
            }
        if (!found) why = "no free place on the table";
        return found;
    }
    const PerceivedObject& under = seen.objects[support];
    for (const cv::Vec3f& q : under.points) {
        if (q[2] < under.top[2] - 0.01) continue;
        const cv::Vec2d c(q[0], q[1]);
        const double cost = cv::norm(c - xy(under.top));
        if (cost < best && clearAt(c, r, 0.005, object, support, seen)) {
            best = cost;
            spot = cv::Vec3d(q[0], q[1], under.top[2]);
            found = true;
        }
    }
    if (!found) why = "no free place on the top of " + seen.scene.name(support);
    return found;
}

/** The carried object's bottom: its lowest perceived point, or the top of what the perceived scene has it touching
    below its centroid (the table: z = 0) if that is lower (the underside of a sphere is not seen). */
double carriedBottom(int object, const PerceivedObject& whole, const Perception& seen) {
    double lowest = std::numeric_limits<double>::infinity(), support = -std::numeric_limits<double>::infinity();
    for (const cv::Vec3f& p : whole.points) lowest = std::min(lowest, (double)p[2]);
    const cv::Vec3d& c = seen.objects[object].centroid;
    for (int s = 0; s < (int)seen.objects.size(); ++s) {
        if (s == object || seen.scene.sem.at(object, s) != cv::sec::REL_TOUCHING) continue;
        const double top = s == 0 ? 0.0 : seen.objects[s].top[2];
        if ((s == 0 || seen.objects[s].seen) && top < c[2]) support = std::max(support, top);
    }
    return std::min(lowest, std::isfinite(support) ? support : lowest);
}

/** Distance of the point @p p from the segment @p a - @p b (x, y). */
double segmentDistance(const cv::Vec2d& p, const cv::Vec2d& a, const cv::Vec2d& b) {
    const cv::Vec2d ab = b - a;
    const double len2 = ab.dot(ab);
    const double t = len2 > 0 ? std::min(1.0, std::max(0.0, (p - a).dot(ab) / len2)) : 0.0;
    return cv::norm(p - (a + t * ab));
}

/** Calls @p visit for every perceived point of the seen objects and unmatched segments other than @p a and @p b
    and their parts (the table has no points). */
template <class Visit>
void forPointsOfOthers(const Perception& seen, int a, int b, Visit visit) {
    for (int s = 1; s < (int)seen.objects.size(); ++s)
        if (s != a && s != b && seen.objects[s].seen)
            for (const cv::Vec3f& q : seen.objects[s].points) visit(q);
    for (const PerceivedObject& o : seen.unmatched)
        if (o.partOf != a && o.partOf != b)
            for (const cv::Vec3f& q : o.points) visit(q);
}

/** The highest perceived point (table: z = 0) within @p reach (x, y) of the way @p from - @p to, the carried object
    @p object and its parts left out. */
double highestAlong(const Perception& seen, int object, const cv::Vec2d& from, const cv::Vec2d& to, double reach) {
    double ceiling = 0;
    forPointsOfOthers(seen, object, object, [&](const cv::Vec3f& q) {
        if (q[2] > ceiling && segmentDistance(cv::Vec2d(q[0], q[1]), from, to) < reach) ceiling = q[2];
    });
    return ceiling;
}

PrimitiveCommand command(PrimitiveCommand::Kind kind, const cv::Vec3d& at, const cv::Vec3d& target,
                         const cv::Vec3d& direction, const std::string& object, const std::string& other) {
    return PrimitiveCommand{kind, at, target, direction, object, other};
}

/** The objects of @p seen that @p scene (the believed one) has touching object @p object of @p seen. */
std::vector<int> believedTouching(int object, const cv::sec::Scene& scene, const Perception& seen) {
    std::vector<int> out;
    const int self = scene.find(seen.scene.name(object));
    for (int s = 1; self > 0 && s < (int)seen.objects.size(); ++s) {
        const int other = scene.find(seen.scene.name(s));
        if (s != object && other > 0 && scene.sem.at(self, other) == cv::sec::REL_TOUCHING) out.push_back(s);
    }
    return out;
}

StepCommands failed(const std::string& why) {
    StepCommands s;
    s.reason = why;
    return s;
}

/** Does a push of @p main from @p from along @p d meet @p secondary first? With the footprint widened by
    pushPathWiden (nothing else is touched before it) and with the bare one (it is touched at all: scenario 1 with the
    red apple behind the green one, the widened footprint grazed the pedestal's corner, the apple passed it). */
bool meetsFirst(const Perception& seen, int main, const cv::Vec2d& from, const cv::Vec3d& d, int secondary,
                const ExecutorParams& p) {
    int wide = -1, bare = -1;
    pushPathGap(seen, main, from, d, p.pushPathWiden, &wide);
    if (wide != secondary) return false;
    pushPathGap(seen, main, from, d, 0, &bare);
    return bare == secondary;
}

/** The least (x, y) distance of a perceived point of an object other than @p main and @p secondary (and their
    parts) from the segment @p from - @p to. */
double pathClearance(const Perception& seen, int main, int secondary, const cv::Vec2d& from, const cv::Vec2d& to) {
    double least = std::numeric_limits<double>::infinity();
    forPointsOfOthers(seen, main, secondary, [&](const cv::Vec3f& q) {
        least = std::min(least, segmentDistance(cv::Vec2d(q[0], q[1]), from, to));
    });
    return least;
}

/** Where @p main (on the table) can be put down so that a push from there towards @p secondary's centroid meets
    it first (ExecutorParams::relocatePush): of the free spots on the ring, the one whose push path keeps farthest
    from every other object (a neighbour's unseen side may reach closer than its points: scenario 1, the green
    apple beside the pedestal, seen from the front only, was run into from the spot nearest the red apple). The
    spot in @p spot, the push direction in @p dir. */
bool pushStart(int main, int secondary, const Perception& seen, const ExecutorParams& p, cv::Vec3d& spot,
               cv::Vec3d& dir) {
    const PerceivedObject &m = seen.objects[main], &t = seen.objects[secondary];
    const double r = m.radius + 0.01;  // the unseen back, as for a place on the table
    const double ring = t.radius + r + p.clearance;
    const double behind = p.sweepReach + 2 * (p.gripperRadius + p.gripperHalfLength);  // the gripper's way in
    double best = -1;
    for (int k = 0; k < 72; ++k) {
        const double a = k * CV_PI / 36;
        const cv::Vec2d c = xy(t.centroid) + ring * cv::Vec2d(std::cos(a), std::sin(a));
        if (c[0] < p.tableMin[0] || c[1] < p.tableMin[1] || c[0] > p.tableMax[0] || c[1] > p.tableMax[1] ||
            !clearAt(c, r, p.clearance, main, secondary, seen))
            continue;
        const double clear = pathClearance(seen, main, secondary, c, xy(t.centroid));
        const cv::Vec3d d = cv::normalize(cv::Vec3d(t.centroid[0] - c[0], t.centroid[1] - c[1], 0));
        int back = -1;
        if (clear <= best || !meetsFirst(seen, main, c, d, secondary, p) ||
            pushPathGap(seen, main, c, -d, 0, &back) < behind)
            continue;
        best = clear;
        spot = cv::Vec3d(c[0], c[1], 0);
        dir = d;
    }
    return best >= 0;
}

/** A joining push none of whose paths meets @p secondary first, as a pick and place of @p main to the secondary's
    free side (pushStart) and a push from there; not ok if there is no such spot or no free approach. */
StepCommands relocatedPush(int main, int secondary, const Perception& seen, const cv::Vec3d& viewpoint,
                           const ExecutorParams& params, const std::vector<cv::secperc::DirectionCone>& learned,
                           const std::vector<int>& touching) {
    StepCommands out;
    cv::Vec3d spot, dir;
    if (!pushStart(main, secondary, seen, params, spot, dir)) return failed("no free side to push from");
    std::string why;
    out.approach = approachDirection(main, seen, viewpoint, params, &out.freeHalfAngleDeg, &out.reasoningMs, &why,
                                     learned, &out.forbidden, touching);
    if (cv::norm(out.approach) == 0) return failed(why);
    const std::string name = seen.scene.name(main), other = seen.scene.name(secondary);
    out.approachObject = name;
    const cv::Vec3d at = seen.objects[main].centroid;
    out.approachAt = at;
    out.commands.push_back(command(PrimitiveCommand::GRASP, at, at, out.approach, name, ""));
    out.commands.push_back(command(PrimitiveCommand::LIFT, at, at, out.approach, name, ""));
    out.commands.push_back(transportCommand(seen, main, out.approach, spot, "table", params));
    out.commands.push_back(command(PrimitiveCommand::PLACE, at, spot, out.approach, name, "table"));
    out.commands.push_back(command(PrimitiveCommand::PUSH, cv::Vec3d(spot[0], spot[1], at[2]),
                                   seen.objects[secondary].centroid, dir, name, other));
    out.ok = true;
    return out;
}

}  // namespace

std::string primitiveName(PrimitiveCommand::Kind kind) {
    static const char* names[] = {"grasp", "lift", "move", "place", "push", "pour", "cut"};
    return names[(int)kind];
}

std::string formatCommand(const PrimitiveCommand& c) {
    std::string s = primitiveName(c.kind) + " " + c.object;
    switch (c.kind) {
        case PrimitiveCommand::GRASP:
            return s + " at " + vec(c.at) + " approach " + vec(c.direction);
        case PrimitiveCommand::LIFT:
            return s + " along " + vec(c.direction);
        case PrimitiveCommand::MOVE:
            return s + " to above " + c.other + " " + vec(c.target) + " at height " + cv::format("%.3f", c.at[2]);
        case PrimitiveCommand::PLACE:
            return s + " on " + c.other + " at " + vec(c.target);
        case PrimitiveCommand::PUSH:
            return s + " at " + vec(c.at) + " towards " + c.other + " along " + vec(c.direction);
        case PrimitiveCommand::POUR:
            return s + " at " + vec(c.at) + " into " + c.other + " approach " + vec(c.direction);
        default:
            return s + " at " + vec(c.at) + " with " + c.other + " approach " + vec(c.direction);
    }
}

cv::Vec3d approachDirection(int object, const Perception& seen, const cv::Vec3d& viewpoint,
                            const ExecutorParams& params, double* halfAngleDeg, double* ms, std::string* why,
                            const std::vector<cv::secperc::DirectionCone>& learned,
                            std::vector<cv::secperc::DirectionCone>* forbidden, const std::vector<int>& touching) {
    CV_CheckGT(object, 0, "approachDirection: object");
    CV_CheckLT(object, (int)seen.objects.size(), "approachDirection: object");
    const int64 start = cv::getTickCount();
    const PerceivedObject& main = seen.objects[object];
    cv::Vec3d d;
    double half = 0;
    if (!params.reasoning) {
        cv::Vec3d side = params.robotBase - main.centroid;
        side[2] = 0;
        const double e = params.naiveElevationDeg * CV_PI / 180;
        d = cv::normalize(side) * std::cos(e) + cv::Vec3d(0, 0, std::sin(e));
    } else {
        std::vector<int> ids;
        const std::vector<std::vector<cv::Vec3f>> obstacles = obstacleSets(object, -1, seen, params, &ids);
        std::vector<bool> believed(ids.size(), false);
        for (size_t i = 0; i < ids.size(); ++i)
            believed[i] = ids[i] > 0 && std::find(touching.begin(), touching.end(), ids[i]) != touching.end();
        const PerceivedObject whole = withParts(object, seen, params);
        cv::secperc::DirectionSet set = forbiddenDirections(whole, obstacles, true, viewpoint, params, believed);
        set.forbidden.insert(set.forbidden.end(), learned.begin(), learned.end());
        d = set.largestFreeCone(&half);
        if (forbidden) *forbidden = set.forbidden;
        if (half <= 0 && why) *why = "no free approach direction for " + seen.scene.name(object);
        if (half > 0 && params.sweptCheck) {
            d = sweptFreeApproach(whole, obstacles, set, d, &half, params);
            if (half <= 0 && why) *why = "no approach direction of " + seen.scene.name(object) + " sweeps free";
        }
    }
    if (halfAngleDeg) *halfAngleDeg = half * 180 / CV_PI;
    if (ms) *ms = elapsedMs(start);
    return d;
}

StepCommands planPrimitives(const cv::sec::PlanStep& step, const cv::sec::Scene& scene,
                            const cv::sec::Ontology& ontology, const Perception& seen, const cv::Vec3d& viewpoint,
                            const ExecutorParams& params,
                            const std::map<std::string, std::vector<cv::secperc::DirectionCone>>& learned) {
    const cv::sec::ActionDefinition& def = ontology.actions()[step.action];
    auto seenId = [&](int id) { return id < 0 ? -1 : seen.scene.find(scene.name(id)); };
    const int main = seenId(step.roles.main), secondary = seenId(step.roles.secondary),
              primary = seenId(step.roles.primary);
    for (int id : {main, secondary, primary})
        if (id > 0 && !seen.objects[id].seen) return failed(def.name + ": " + seen.scene.name(id) + " is not seen");
    if (main <= 0 || (def.needsSecondary && secondary < 0))
        return failed(def.name + ": a role object is missing from the perceived scene");
    const cv::sec::ActionEffect& e = def.effect;
    const std::string mainName = seen.scene.name(main);
    StepCommands out;
    // separating main from the primary while it keeps its support (push apart): the arm lifts it to a free
    // place on the same support (pushing from the primary's side is impossible while they touch)
    const bool separate = e.detach == cv::sec::ActionEffect::DETACH_PRIMARY && !e.attachSecondary;
    if (separate && seen.scene.sem.at(main, 0) != cv::sec::REL_TOUCHING)
        return failed(def.name + " " + mainName + ": it does not stand on the table");
    const int destination = separate ? 0 : secondary;
    if (separate || e.createPiece || e.loadToSecondary ||
        (e.detach == cv::sec::ActionEffect::DETACH_ALL && e.attachSecondary)) {
        // the object the gripper takes: the tool for a cut, main otherwise
        const int taken = e.createPiece ? secondary : main;
        if (taken < 0) return failed(def.name + ": no tool given");
        std::string why;
        const auto known = learned.find(seen.scene.name(taken));
        out.approach =
            approachDirection(taken, seen, viewpoint, params, &out.freeHalfAngleDeg, &out.reasoningMs, &why,
                              known == learned.end() ? std::vector<cv::secperc::DirectionCone>() : known->second,
                              &out.forbidden, believedTouching(taken, scene, seen));
        out.approachObject = seen.scene.name(taken);
        out.approachAt = seen.objects[taken].centroid;
        if (cv::norm(out.approach) == 0) return failed(def.name + ": " + why);
        const std::string other = seen.scene.name(destination);
        if (e.createPiece) {
            out.commands.push_back(command(PrimitiveCommand::CUT, seen.objects[main].centroid,
                                           seen.objects[secondary].centroid, out.approach, mainName, other));
        } else if (e.loadToSecondary) {
            out.commands.push_back(command(PrimitiveCommand::POUR, seen.objects[main].centroid,
                                           seen.objects[secondary].centroid, out.approach, mainName, other));
        } else {
            cv::Vec3d spot;
            if (!placeSpot(main, destination, seen, params, spot, why))
                return failed(def.name + " " + mainName + ": " + why);
            const cv::Vec3d at = seen.objects[main].centroid;
            out.commands.push_back(command(PrimitiveCommand::GRASP, at, at, out.approach, mainName, ""));
            out.commands.push_back(command(PrimitiveCommand::LIFT, at, at, out.approach, mainName, ""));
            out.commands.push_back(transportCommand(seen, main, out.approach, spot, other, params));
            out.commands.push_back(command(PrimitiveCommand::PLACE, at, spot, out.approach, mainName, other));
        }
    } else if (e.attachSecondary && e.detach == cv::sec::ActionEffect::DETACH_NONE) {
        // join by pushing main towards the secondary; the gripper comes from behind
        cv::Vec3d aim = seen.objects[secondary].centroid - seen.objects[main].centroid;
        aim[2] = 0;
        if (cv::norm(aim) < 1e-6)
            return failed(def.name + ": " + mainName + " and " + seen.scene.name(secondary) + " are at the same place");
        aim = cv::normalize(aim);
        cv::Vec3d dir = aim;
        if (params.reasoning) {
            // the centroid direction, else the nearest turned one, whose way in is free and whose path meets the
            // secondary first; none with a free path: the first with a free way in (the monitor sees the rest)
            const int64 start = cv::getTickCount();
            const cv::secperc::DirectionSet set = forbiddenDirections(
                withParts(main, seen, params), obstacleSets(main, secondary, seen, params), false, viewpoint, params);
            bool found = false, wayIn = false;
            for (double turn = 0; turn <= params.pushTurnDeg + 1e-9 && !found; turn += 5)
                for (double sign : {1.0, -1.0}) {
                    const cv::Vec3d d = turned(aim, sign * turn);
                    if (!set.isFree(-d)) continue;
                    if (!wayIn) dir = d;
                    wayIn = true;
                    if (meetsFirst(seen, main, xy(seen.objects[main].centroid), d, secondary, params)) {
                        dir = d;
                        found = true;
                        break;
                    }
                }
            out.reasoningMs = elapsedMs(start);
            if (!found && params.relocatePush && seen.scene.sem.at(main, 0) == cv::sec::REL_TOUCHING) {
                const auto known = learned.find(mainName);
                StepCommands moved =
                    relocatedPush(main, secondary, seen, viewpoint, params,
                                  known == learned.end() ? std::vector<cv::secperc::DirectionCone>() : known->second,
                                  believedTouching(main, scene, seen));
                moved.reasoningMs += out.reasoningMs;
                if (moved.ok) return moved;
            }
            if (!wayIn) return failed(def.name + " " + mainName + ": the gripper's way in from behind is blocked");
        }
        out.approach = -dir;
        out.commands.push_back(command(PrimitiveCommand::PUSH, seen.objects[main].centroid,
                                       seen.objects[secondary].centroid, dir, mainName, seen.scene.name(secondary)));
    } else {
        return failed("no motion primitive for the action " + def.name);
    }
    out.ok = true;
    return out;
}

PrimitiveCommand transportCommand(const Perception& seen, int object, const cv::Vec3d& approach, const cv::Vec3d& spot,
                                  const std::string& destination, const ExecutorParams& params) {
    CV_CheckGT(object, 0, "transportCommand: object");
    CV_CheckLT(object, (int)seen.objects.size(), "transportCommand: object");
    CV_CheckLT(std::abs(cv::norm(approach) - 1), 1e-6, "transportCommand: approach must be a unit vector");
    if (!std::isfinite(spot[0]) || !std::isfinite(spot[1]) || !std::isfinite(spot[2]))
        CV_Error(cv::Error::StsBadArg, "transportCommand: spot must be finite");
    const PerceivedObject& main = seen.objects[object];
    if (main.points.empty()) CV_Error(cv::Error::StsBadArg, "transportCommand: object has no perceived points");
    const PerceivedObject whole = withParts(object, seen, params);
    const cv::Vec3d c = main.centroid, lifted = c + approach * params.sweepReach;
    const double below = c[2] - carriedBottom(object, whole, seen);
    // the gripper capsule ahead of the object along the approach: its lowest point and its horizontal reach
    double ahead = 0;
    for (const cv::Vec3f& p : whole.points) ahead = std::max(ahead, (cv::Vec3d(p) - c).dot(approach));
    const double r = params.gripperRadius, h = params.gripperHalfLength;
    const double gripperBelow = r + std::abs(approach[2]) * h - approach[2] * (ahead + r + h);
    const double across = std::hypot(approach[0], approach[1]);
    const double reach = std::max(main.radius + 0.01, across * (ahead + r + 2 * h) + r) + params.transportMargin;
    const double ceiling = highestAlong(seen, object, xy(lifted), xy(spot), reach);
    const double height = std::max(ceiling + params.transportMargin + std::max(below, gripperBelow), lifted[2]);
    const cv::Vec3d end(spot[0], spot[1], spot[2] + params.transportMargin + below);
    return command(PrimitiveCommand::MOVE, cv::Vec3d(lifted[0], lifted[1], height), end, approach,
                   seen.scene.name(object), destination);
}

double pushPathGap(const Perception& seen, int object, const cv::Vec3d& direction, double widen, int* first) {
    CV_CheckGT((int)seen.objects.size(), object, "pushPathGap: object");
    CV_CheckGT(object, 0, "pushPathGap: object");
    return pushPathGap(seen, object, xy(seen.objects[object].centroid), direction, widen, first);
}

double pushPathGap(const Perception& seen, int object, const cv::Vec2d& from, const cv::Vec3d& direction, double widen,
                   int* first) {
    CV_CheckGT((int)seen.objects.size(), object, "pushPathGap: object");
    CV_CheckGT(object, 0, "pushPathGap: object");
    if (!std::isfinite(from[0]) || !std::isfinite(from[1])) CV_Error(cv::Error::StsBadArg, "pushPathGap: from");
    cv::Vec2d d(direction[0], direction[1]);
    CV_CheckGT(cv::norm(d), 1e-9, "pushPathGap: direction (horizontal part)");
    d /= cv::norm(d);
    const PerceivedObject& main = seen.objects[object];
    CV_CheckGE(widen, 0.0, "pushPathGap: widen");
    const double r = main.radius + widen;
    double best = std::numeric_limits<double>::infinity();
    *first = -1;
    auto scan = [&](const std::vector<cv::Vec3f>& points, int id) {
        for (const cv::Vec3f& q : points) {
            const cv::Vec2d rel(q[0] - from[0], q[1] - from[1]);
            const double along = rel.dot(d), perp = std::abs(rel[0] * d[1] - rel[1] * d[0]);
            if (along <= 0 || perp >= r) continue;
            const double gap = std::max(0.0, along - std::sqrt(r * r - perp * perp));
            if (gap < best) best = gap, *first = id;
        }
    };
    for (int s = 1; s < (int)seen.objects.size(); ++s)
        if (s != object && seen.objects[s].seen) scan(seen.objects[s].points, s);
    for (const PerceivedObject& o : seen.unmatched)
        if (o.partOf != object) scan(o.points, o.partOf >= 0 ? o.partOf : -2);
    return best;
}

int sweptHits(const std::vector<cv::Vec3f>& moving, const cv::Vec3d& centroid, const std::vector<cv::Vec3f>& obstacle,
              const cv::Vec3d& d, double reach, double radius, double gripperRadius) {
    CV_CheckGT(radius, 0.0, "sweptHits: radius");
    CV_CheckGT(reach, 0.0, "sweptHits: reach");
    CV_CheckLT(std::abs(cv::norm(d) - 1), 1e-6, "sweptHits: d must be a unit vector");
    // coordinates across (u, v) and along d; moving points binned across on a radius grid
    const cv::Vec3d helper = std::abs(d[2]) < 0.9 ? cv::Vec3d(0, 0, 1) : cv::Vec3d(1, 0, 0);
    const cv::Vec3d u = cv::normalize(d.cross(helper)), v = d.cross(u);
    struct Across {
        double u, v, along;
    };
    std::unordered_map<uint64, std::vector<Across>> cells;
    auto key = [](int64 a, int64 b) { return ((uint64)a << 32) ^ (uint64)(uint32_t)b; };
    auto cell = [&](double x) { return (int64)std::floor(x / radius); };
    double front = -1e9;
    for (const cv::Vec3f& p : moving) {
        const cv::Vec3d r = cv::Vec3d(p) - centroid;
        const Across a{r.dot(u), r.dot(v), r.dot(d)};
        front = std::max(front, a.along);
        cells[key(cell(a.u), cell(a.v))].push_back(a);
    }
    int hits = 0;
    for (const cv::Vec3f& q : obstacle) {
        const cv::Vec3d r = cv::Vec3d(q) - centroid;
        const double qu = r.dot(u), qv = r.dot(v), qa = r.dot(d);
        // the gripper capsule sits ahead of the object and leads the motion
        if (qa > front && qa <= front + reach + 2 * gripperRadius &&
            qu * qu + qv * qv < gripperRadius * gripperRadius) {
            ++hits;
            continue;
        }
        bool hit = false;
        const int64 cu = cell(qu), cv_ = cell(qv);
        for (int64 du = -1; du <= 1 && !hit; ++du)
            for (int64 dv = -1; dv <= 1 && !hit; ++dv) {
                const auto near = cells.find(key(cu + du, cv_ + dv));
                if (near == cells.end()) continue;
                for (const Across& p : near->second) {
                    const double ahead = qa - p.along;
                    if (ahead > radius && ahead <= reach &&
                        (qu - p.u) * (qu - p.u) + (qv - p.v) * (qv - p.v) < radius * radius) {
                        hit = true;
                        break;
                    }
                }
            }
        hits += hit;
    }
    return hits;
}

PrimitiveResult executeCommand(ArmWorld& world, const PrimitiveCommand& c) {
    switch (c.kind) {
        case PrimitiveCommand::GRASP:
            return world.grasp(c.at, c.direction);
        case PrimitiveCommand::LIFT:
            return world.lift(c.direction);
        case PrimitiveCommand::MOVE:
            return world.move(c.target, c.at[2]);
        case PrimitiveCommand::PLACE:
            return world.place(c.target);
        case PrimitiveCommand::PUSH:
            return world.push(c.at, c.direction);
        case PrimitiveCommand::POUR:
            return world.pour(c.at, c.target, c.direction);
        default:
            return world.cut(c.at, c.target, c.direction);
    }
}

}  // namespace arm
}  // namespace rv
