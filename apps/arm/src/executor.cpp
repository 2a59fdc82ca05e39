// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Plan step -> primitives from the perceived geometry (see executor.hpp).
#include "arm/executor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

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

/** Forbidden directions of scene object @p object against its perceived neighbours (3.2.3), without
    @p exclude, and against the unmatched segments near it; the support's "down" half-sphere when @p withSupport. */
cv::secperc::DirectionSet forbiddenDirections(int object, int exclude, bool withSupport, const Perception& seen,
                                              const cv::Vec3d& viewpoint, const ExecutorParams& params) {
    cv::secperc::DirectionSet set;
    if (withSupport) set.addSupport(cv::Vec3d(0, 0, -1));
    cv::secperc::ReasoningParams rp = params.reasoningParams;
    rp.viewpoint = viewpoint;
    const PerceivedObject& main = seen.objects[object];
    auto addObstacle = [&](const std::vector<cv::Vec3f>& points) {
        if (!points.empty() && boxGap(main.points, points) <= params.neighbourRadius)
            set.merge(cv::secperc::reasonDirections(main.points, points, rp));
    };
    const std::vector<PerceivedObject> none;
    const std::vector<PerceivedObject>& unmatched = params.unmatchedAreObstacles ? seen.unmatched : none;
    for (int s = 1; s < (int)seen.objects.size(); ++s) {
        if (s == object || s == exclude || !seen.objects[s].seen) continue;
        // an object with the parts its colour model missed: one contact, one touching face
        std::vector<cv::Vec3f> points = seen.objects[s].points;
        for (const PerceivedObject& part : unmatched)
            if (part.partOf == s) points.insert(points.end(), part.points.begin(), part.points.end());
        addObstacle(points);
    }
    for (const PerceivedObject& o : unmatched)  // something of no known colour is still in the way
        if (o.partOf < 0 || (o.partOf != object && o.partOf != exclude && !seen.objects[o.partOf].seen))
            addObstacle(o.points);
    return set;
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

PrimitiveCommand command(PrimitiveCommand::Kind kind, const cv::Vec3d& at, const cv::Vec3d& target,
                         const cv::Vec3d& direction, const std::string& object, const std::string& other) {
    return PrimitiveCommand{kind, at, target, direction, object, other};
}

StepCommands failed(const std::string& why) {
    StepCommands s;
    s.reason = why;
    return s;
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
            return s + " to above " + c.other + " " + vec(c.target);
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
                            std::vector<cv::secperc::DirectionCone>* forbidden) {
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
        cv::secperc::DirectionSet set = forbiddenDirections(object, -1, true, seen, viewpoint, params);
        set.forbidden.insert(set.forbidden.end(), learned.begin(), learned.end());
        d = set.largestFreeCone(&half);
        if (forbidden) *forbidden = set.forbidden;
        if (half <= 0 && why) *why = "no free approach direction for " + seen.scene.name(object);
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
        out.approach = approachDirection(
            taken, seen, viewpoint, params, &out.freeHalfAngleDeg, &out.reasoningMs, &why,
            known == learned.end() ? std::vector<cv::secperc::DirectionCone>() : known->second, &out.forbidden);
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
            out.commands.push_back(command(PrimitiveCommand::MOVE, at, spot, out.approach, mainName, other));
            out.commands.push_back(command(PrimitiveCommand::PLACE, at, spot, out.approach, mainName, other));
        }
    } else if (e.attachSecondary && e.detach == cv::sec::ActionEffect::DETACH_NONE) {
        // join by pushing main towards the secondary; the gripper comes from behind
        cv::Vec3d dir = seen.objects[secondary].centroid - seen.objects[main].centroid;
        dir[2] = 0;
        if (cv::norm(dir) < 1e-6)
            return failed(def.name + ": " + mainName + " and " + seen.scene.name(secondary) + " are at the same place");
        dir = cv::normalize(dir);
        out.approach = -dir;
        if (params.reasoning) {
            const int64 start = cv::getTickCount();
            const bool free = forbiddenDirections(main, secondary, false, seen, viewpoint, params).isFree(-dir);
            out.reasoningMs = elapsedMs(start);
            if (!free) return failed(def.name + " " + mainName + ": the gripper's way in from behind is blocked");
        }
        out.commands.push_back(command(PrimitiveCommand::PUSH, seen.objects[main].centroid,
                                       seen.objects[secondary].centroid, dir, mainName, seen.scene.name(secondary)));
    } else {
        return failed("no motion primitive for the action " + def.name);
    }
    out.ok = true;
    return out;
}

PrimitiveResult executeCommand(ArmWorld& world, const PrimitiveCommand& c) {
    switch (c.kind) {
        case PrimitiveCommand::GRASP:
            return world.grasp(c.at, c.direction);
        case PrimitiveCommand::LIFT:
            return world.lift(c.direction);
        case PrimitiveCommand::MOVE:
            return world.move(c.target);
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
