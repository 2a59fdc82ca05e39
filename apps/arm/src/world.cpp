// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmWorld: primitives with physical checks on the tabletop scene (see world.hpp).
#include "arm/world.hpp"

#include <opencv2/secperc/primitives.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rv {
namespace arm {

using cv::secperc::Primitive;
using cv::secperc::SceneObject;

namespace {

cv::Vec3d unit(const cv::Vec3d& v, const char* what) {
    const double n = cv::norm(v);
    if (!(n > 1e-9) || !std::isfinite(n))
        CV_Error(cv::Error::StsBadArg, std::string("ArmWorld: ") + what + " must be a non-zero finite direction");
    return v / n;
}

std::string point(const cv::Vec3d& p) {
    std::ostringstream s;
    s.precision(3);
    s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    return s.str();
}

/** Rotation whose local z axis is @p d (unit). */
cv::Matx33d frameAlong(const cv::Vec3d& d) {
    const cv::Vec3d helper = std::abs(d[2]) < 0.9 ? cv::Vec3d(0, 0, 1) : cv::Vec3d(1, 0, 0);
    const cv::Vec3d u = cv::normalize(helper.cross(d));
    const cv::Vec3d v = d.cross(u);
    return cv::Matx33d(u[0], v[0], d[0], u[1], v[1], d[1], u[2], v[2], d[2]);
}

/** True if a point (x, y) lies inside the solid's outline seen from above. */
bool coversXY(const Primitive& p, const cv::Vec2d& xy) {
    const cv::Vec3d local = p.rotation.t() * (cv::Vec3d(xy[0], xy[1], p.centre[2]) - p.centre);
    if (p.shape == cv::secperc::SHAPE_BOX) return std::abs(local[0]) <= p.size[0] && std::abs(local[1]) <= p.size[1];
    return std::hypot(local[0], local[1]) <= p.size[0];
}

/** Deepest penetration of @p a's surface into @p b (0 if none), from surface samples. */
double penetration(const Primitive& a, const Primitive& b, int samples) {
    double deepest = 0;
    for (const cv::Vec3d& s : a.surfaceSamples(samples)) deepest = std::max(deepest, -b.signedDistance(s));
    return deepest;
}

void translate(Primitive& p, const cv::Vec3d& by) { p.centre += by; }

/** Radius of a sphere around the solid's centre holding it: its farthest surface sample plus 1 cm for the
    surface between the samples. */
double boundingRadius(const Primitive& p, const std::vector<cv::Vec3d>& samples) {
    double r = 0;
    for (const cv::Vec3d& s : samples) r = std::max(r, cv::norm(s - p.centre));
    return r + 0.01;
}

/** Distance of @p p from the segment @p a - @p b. */
double segmentDistance(const cv::Vec3d& p, const cv::Vec3d& a, const cv::Vec3d& b) {
    const cv::Vec3d ab = b - a;
    const double len2 = ab.dot(ab);
    const double t = len2 > 0 ? std::min(1.0, std::max(0.0, (p - a).dot(ab) / len2)) : 0.0;
    return cv::norm(p - (a + t * ab));
}

}  // namespace

PrimitiveResult PrimitiveResult::failure(const std::string& why, bool collided) {
    PrimitiveResult r;
    r.ok = false;
    r.collision = collided;
    r.reason = why;
    return r;
}

double extentAlong(const Primitive& p, const cv::Vec3d& d) {
    const cv::Vec3d l = p.rotation.t() * d;
    switch (p.shape) {
        case cv::secperc::SHAPE_BOX:
            return std::abs(l[0]) * p.size[0] + std::abs(l[1]) * p.size[1] + std::abs(l[2]) * p.size[2];
        case cv::secperc::SHAPE_CYLINDER:
            return p.size[0] * std::hypot(l[0], l[1]) + p.size[2] * std::abs(l[2]);
        case cv::secperc::SHAPE_SPHERE:
            return p.size[0];
        default:
            return p.size[0] + p.size[2] * std::abs(l[2]);
    }
}

double footprintRadius(const Primitive& p) {
    return p.shape == cv::secperc::SHAPE_BOX ? std::hypot(p.size[0], p.size[1]) : p.size[0];
}

ArmWorld::ArmWorld(const cv::secperc::TabletopScene& scene, const ArmWorldParams& params,
                   const std::map<std::string, std::vector<std::string>>& properties,
                   const std::map<std::string, cv::Vec3b>& pieceColours)
    : scene_(scene), params_(params), properties_(properties), pieceColours_(pieceColours) {
    if (scene_.objects.empty() || !scene_.objects[0].support)
        CV_Error(cv::Error::StsBadArg, "ArmWorld: scene: the first object must be the support (table)");
    hand_ = scene_.hand();
    if (hand_ < 0) CV_Error(cv::Error::StsBadArg, "ArmWorld: scene: no hand (gripper) object");
    CV_CheckGT(params_.gripperRadius, 0.0, "ArmWorld: params.gripperRadius");
    CV_CheckGT(params_.approachReach, 0.0, "ArmWorld: params.approachReach");
    CV_CheckGT(params_.graspTolerance, 0.0, "ArmWorld: params.graspTolerance");
    CV_CheckGE(params_.sweepSamples, 50, "ArmWorld: params.sweepSamples");
    parkedGripper_ = scene_.objects[hand_].solid;
}

int ArmWorld::require(const std::string& name) const {
    const int i = scene_.find(name);
    if (i < 0) CV_Error(cv::Error::StsBadArg, "ArmWorld: unknown object '" + name + "'");
    return i;
}

cv::sec::Scene ArmWorld::trueSecScene() const {
    cv::sec::Scene s = scene_.toSecScene(false, params_.contact);
    for (cv::sec::Object& o : s.objects) {
        auto it = properties_.find(o.name);
        if (it != properties_.end()) o.properties = it->second;
    }
    return s;
}

int ArmWorld::objectNear(const cv::Vec3d& at, double* distance) const {
    int best = -1;
    double bestDistance = 1e9;
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (o.support || o.hand || !o.solid.visible || i == held_) continue;
        const double d = std::max(0.0, o.solid.signedDistance(at));
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    if (distance) *distance = best < 0 ? -1 : bestDistance;
    return best;
}

int ArmWorld::objectWithin(const cv::Vec3d& at) const {
    double distance = 0;
    const int object = objectNear(at, &distance);
    return object >= 0 && distance <= params_.graspTolerance ? object : -1;
}

bool ArmWorld::sweepCollides(const Primitive& mover, const cv::Vec3d& direction, double reach,
                             const std::vector<int>& ignore, std::string* with) const {
    return std::isfinite(firstHit(mover, direction, reach, ignore, with));
}

double ArmWorld::firstHit(const Primitive& mover, const cv::Vec3d& direction, double reach,
                          const std::vector<int>& ignore, std::string* with) const {
    // The solid is moved in steps smaller than any solid here (5 mm) and must not enter another one at any
    // step (1 mm tolerance): sliding along a touching face is free, moving into a neighbour is not.
    const cv::Vec3d d = unit(direction, "direction");
    const int steps = std::max(1, (int)std::ceil(reach / 0.005));
    const std::vector<cv::Vec3d> samples = mover.surfaceSamples(params_.sweepSamples);
    const double moverRadius = boundingRadius(mover, samples);
    int first = steps + 1;
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (o.hand || !o.solid.visible || std::find(ignore.begin(), ignore.end(), i) != ignore.end()) continue;
        const std::vector<cv::Vec3d> theirs = o.solid.surfaceSamples(params_.sweepSamples);
        // broad phase: bounding spheres that never meet along the path cannot touch (a long transfer passes
        // most objects far away)
        if (segmentDistance(o.solid.centre, mover.centre, mover.centre + d * reach) >
            moverRadius + boundingRadius(o.solid, theirs))
            continue;
        bool hit = false;
        for (int k = 0; k < first && !hit; ++k) {
            const cv::Vec3d by = d * (reach * k / steps);
            Primitive moved = mover;
            moved.centre += by;
            for (size_t j = 0; j < samples.size() && !hit; ++j) hit = o.solid.signedDistance(samples[j] + by) < -0.001;
            for (size_t j = 0; j < theirs.size() && !hit; ++j) hit = moved.signedDistance(theirs[j]) < -0.001;
            if (hit) {
                first = k;
                if (with) *with = o.name;
            }
        }
    }
    return first > steps ? std::numeric_limits<double>::infinity() : reach * first / steps;
}

Primitive ArmWorld::gripperAt(int object, const cv::Vec3d& approach) const {
    Primitive g = parkedGripper_;
    g.shape = cv::secperc::SHAPE_CAPSULE;
    g.size = cv::Vec3d(params_.gripperRadius, 0, params_.gripperHalfLength);
    g.rotation = frameAlong(approach);
    const Primitive& target = scene_.objects[object].solid;
    g.centre = target.centre +
               approach * (extentAlong(target, approach) + params_.gripperRadius + params_.gripperHalfLength + 0.001);
    return g;
}

std::vector<int> ArmWorld::supportsOf(int object) const {
    std::vector<int> below;
    const Primitive& p = scene_.objects[object].solid;
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const Primitive& q = scene_.objects[i].solid;
        if (i == object || scene_.objects[i].hand || !q.visible) continue;
        if (std::abs(q.zRange()[1] - p.zRange()[0]) < params_.contact &&
            cv::secperc::primitiveDistance(p, q, params_.sweepSamples) < params_.contact)
            below.push_back(i);
    }
    return below;
}

PrimitiveResult ArmWorld::grasp(const cv::Vec3d& at, const cv::Vec3d& approach) {
    const cv::Vec3d d = unit(approach, "approach");
    if (held_ >= 0) return PrimitiveResult::failure("grasp: the gripper already holds " + scene_.objects[held_].name);
    const int object = objectWithin(at);
    if (object < 0) return PrimitiveResult::failure("grasp: no object at " + point(at));
    const Primitive g = gripperAt(object, d);
    std::string with;
    if (sweepCollides(g, d, params_.approachReach, {object}, &with))
        return PrimitiveResult::failure(
            "grasp " + scene_.objects[object].name + ": the gripper's approach " + point(d) + " collides with " + with,
            true);
    scene_.objects[hand_].solid = g;
    PrimitiveResult r;
    r.object = object;
    if (slipNext_) {  // the fingers close on nothing: the arm is not told (it sees it in the next frame)
        slipNext_ = false;
        slipped_ = true;
        return r;
    }
    held_ = object;
    heldApproach_ = d;
    return r;
}

PrimitiveResult ArmWorld::lift(const cv::Vec3d& direction) {
    const cv::Vec3d d = unit(direction, "direction");
    if (held_ < 0) return slipped_ ? PrimitiveResult() : PrimitiveResult::failure("lift: the gripper holds nothing");
    std::vector<int> ignore{held_};
    if (d[2] > -0.1)
        for (int s : supportsOf(held_)) ignore.push_back(s);
    std::string with;
    Primitive& object = scene_.objects[held_].solid;
    const Primitive& gripper = scene_.objects[hand_].solid;
    if (sweepCollides(object, d, params_.approachReach, ignore, &with) ||
        sweepCollides(gripper, d, params_.approachReach, ignore, &with)) {
        const std::string name = scene_.objects[held_].name;
        held_ = -1;
        park();
        return PrimitiveResult::failure("lift " + name + " along " + point(d) + ": collides with " + with, true);
    }
    translate(object, d * params_.approachReach);
    translate(scene_.objects[hand_].solid, d * params_.approachReach);
    PrimitiveResult r;
    r.object = held_;
    return r;
}

PrimitiveResult ArmWorld::move(const cv::Vec3d& target, double height) {
    if (!std::isfinite(target[0]) || !std::isfinite(target[1]) || !std::isfinite(target[2]))
        CV_Error(cv::Error::StsBadArg, "ArmWorld::move: target must be finite");
    if (!std::isfinite(height)) CV_Error(cv::Error::StsBadArg, "ArmWorld::move: height must be finite");
    if (held_ < 0) return slipped_ ? PrimitiveResult() : PrimitiveResult::failure("move: the gripper holds nothing");
    const cv::Vec3d start = scene_.objects[held_].solid.centre;
    const std::vector<cv::Vec3d> path{cv::Vec3d(start[0], start[1], height), cv::Vec3d(target[0], target[1], height),
                                      target};
    for (const cv::Vec3d& p : path)
        if (!inWorkspace(p))
            return PrimitiveResult::failure("move " + scene_.objects[held_].name +
                                            ": the path leaves the workspace at " + point(p));
    return carryThrough(path, "move");
}

bool ArmWorld::inWorkspace(const cv::Vec3d& p) const {
    const Primitive& table = scene_.objects[0].solid;
    const double top = table.zRange()[1];
    return coversXY(table, cv::Vec2d(p[0], p[1])) && p[2] >= top && p[2] <= top + params_.workspaceHeight;
}

PrimitiveResult ArmWorld::carryThrough(const std::vector<cv::Vec3d>& waypoints, const std::string& what) {
    // the held object's centre goes through the waypoints; what rests or hangs on it and the gripper move with it,
    // each leg swept for all of them (none is an obstacle of another)
    std::vector<int> movers = carriedBy(held_);
    movers.push_back(held_);
    movers.push_back(hand_);
    const std::string name = scene_.objects[held_].name;
    for (const cv::Vec3d& to : waypoints) {
        const cv::Vec3d leg = to - scene_.objects[held_].solid.centre;
        const double length = cv::norm(leg);
        if (length < 1e-9) continue;
        double hit = std::numeric_limits<double>::infinity();
        std::string with;
        for (int m : movers) {
            std::string w;
            const double h = firstHit(scene_.objects[m].solid, leg / length, length, movers, &w);
            if (h < hit) hit = h, with = w;
        }
        const double travel = std::isfinite(hit) ? std::max(0.0, hit - 0.005) : length;  // the last free step
        for (int m : movers) translate(scene_.objects[m].solid, leg * (travel / length));
        if (std::isfinite(hit)) {
            const cv::Vec3d stop = scene_.objects[held_].solid.centre;
            dropHeld();
            return PrimitiveResult::failure(what + " " + name + ": collides with " + with + " at " + point(stop) +
                                                " on the way to " + point(to) + "; it fell there",
                                            true);
        }
    }
    PrimitiveResult r;
    r.object = held_;
    return r;
}

cv::Vec2d ArmWorld::freeSpotOnTop(int support, int object) const {
    // the point of the support's outline farthest from the objects already resting on it
    const Primitive& base = scene_.objects[support].solid;
    const double r = footprintRadius(base);
    cv::Vec2d best(base.centre[0], base.centre[1]);
    double bestClearance = -1e9;
    for (double x = -r; x <= r; x += 0.005)
        for (double y = -r; y <= r; y += 0.005) {
            const cv::Vec2d c(base.centre[0] + x, base.centre[1] + y);
            if (!coversXY(base, c)) continue;
            double clearance = 1e9;
            for (int i = 0; i < (int)scene_.objects.size(); ++i) {
                const Primitive& o = scene_.objects[i].solid;
                if (i == support || i == object || scene_.objects[i].hand || !o.visible ||
                    std::abs(o.zRange()[0] - base.zRange()[1]) > params_.contact)
                    continue;
                clearance =
                    std::min(clearance, std::hypot(o.centre[0] - c[0], o.centre[1] - c[1]) - footprintRadius(o));
            }
            clearance = std::min(clearance, 1.0) - 1e-3 * std::hypot(x, y);  // ties: nearer the centre
            if (clearance > bestClearance) {
                bestClearance = clearance;
                best = c;
            }
        }
    return best;
}

double ArmWorld::restHeight(int object, const cv::Vec2d& xy, int* below) const {
    double top = -1e9;
    *below = -1;
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (i == object || o.hand || !o.solid.visible || !coversXY(o.solid, xy)) continue;
        if (o.solid.zRange()[1] > top) {
            top = o.solid.zRange()[1];
            *below = i;
        }
    }
    return top;
}

void ArmWorld::settle(int object, const cv::Vec2d& xy) {
    Primitive& p = scene_.objects[object].solid;
    int below = -1;
    const double top = restHeight(object, xy, &below);
    if (below < 0)
        CV_Error(cv::Error::StsBadArg, "ArmWorld: " + scene_.objects[object].name + " would fall off the table at " +
                                           point(cv::Vec3d(xy[0], xy[1], 0)));
    p.centre = cv::Vec3d(xy[0], xy[1], p.centre[2] + top - p.zRange()[0]);
}

PrimitiveResult ArmWorld::place(const cv::Vec3d& target) {
    if (held_ < 0) return slipped_ ? releaseSlip() : PrimitiveResult::failure("place: the gripper holds nothing");
    const int object = held_;
    int below = -1;
    const cv::Vec2d xy(target[0], target[1]);
    restHeight(object, xy, &below);
    if (below < 0)
        return PrimitiveResult::failure("place " + scene_.objects[object].name + ": nothing to rest on at " +
                                        point(target));
    const Primitive before = scene_.objects[object].solid;
    settle(object, xy);
    const cv::Vec3d rest = scene_.objects[object].solid.centre;
    std::string into;
    for (int i = 0; i < (int)scene_.objects.size() && into.empty(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (i != object && !o.hand && o.solid.visible &&
            (penetration(scene_.objects[object].solid, o.solid, params_.sweepSamples) > 0.002 ||
             penetration(o.solid, scene_.objects[object].solid, params_.sweepSamples) > 0.002))
            into = o.name;
    }
    scene_.objects[object].solid = before;
    if (!into.empty())  // still held above the spot
        return PrimitiveResult::failure(
            "place " + scene_.objects[object].name + " at " + point(target) + ": no room, it would run into " + into,
            true);
    // the way down onto the resting place (from above it if it is not there yet) is swept like a move
    const PrimitiveResult down =
        carryThrough({cv::Vec3d(rest[0], rest[1], std::max(rest[2], before.centre[2])), rest}, "place");
    if (!down.ok) return down;
    held_ = -1;
    park();
    PrimitiveResult r;
    r.object = below;
    return r;
}

PrimitiveResult ArmWorld::releaseSlip() {
    slipped_ = false;
    park();
    return PrimitiveResult();
}

PrimitiveResult ArmWorld::push(const cv::Vec3d& at, const cv::Vec3d& direction) {
    const cv::Vec3d d = unit(cv::Vec3d(direction[0], direction[1], 0), "push direction (horizontal part)");
    if (held_ >= 0) return PrimitiveResult::failure("push: the gripper holds " + scene_.objects[held_].name);
    const int object = objectWithin(at);
    if (object < 0) return PrimitiveResult::failure("push: no object at " + point(at));
    std::vector<int> ignore = supportsOf(object);
    ignore.push_back(object);
    const Primitive g = gripperAt(object, -d);
    std::string with;
    if (sweepCollides(g, -d, params_.approachReach, ignore, &with))
        return PrimitiveResult::failure("push " + scene_.objects[object].name + ": the gripper's approach from " +
                                            point(-d) + " collides with " + with,
                                        true);
    scene_.objects[hand_].solid = g;
    const std::string name = scene_.objects[object].name;
    double travelled = 0;
    for (int iteration = 0; iteration < 60; ++iteration) {
        double gap = 1e9;
        int nearest = -1;
        for (int i = 0; i < (int)scene_.objects.size(); ++i) {
            const SceneObject& o = scene_.objects[i];
            if (o.hand || !o.solid.visible || std::find(ignore.begin(), ignore.end(), i) != ignore.end()) continue;
            const double gi =
                cv::secperc::primitiveDistance(scene_.objects[object].solid, o.solid, params_.sweepSamples);
            if (gi < gap) {
                gap = gi;
                nearest = i;
            }
        }
        if (nearest >= 0 && gap < params_.pushStop) {
            park();
            PrimitiveResult r;
            r.object = nearest;
            return r;
        }
        // conservative advancement: never farther than the (sampled) gap, so convex solids do not interpenetrate
        const double step = std::min(0.8 * (gap - 0.5 * params_.pushStop), params_.maxPush - travelled);
        if (step <= 1e-5) break;
        translate(scene_.objects[object].solid, d * step);
        translate(scene_.objects[hand_].solid, d * step);
        travelled += step;
    }
    park();
    return PrimitiveResult::failure("push " + name + ": touched nothing within " + std::to_string(params_.maxPush) +
                                    " m");
}

PrimitiveResult ArmWorld::pour(const cv::Vec3d& vesselAt, const cv::Vec3d& containerAt, const cv::Vec3d& approach) {
    PrimitiveResult g = grasp(vesselAt, approach);
    if (!g.ok) return g;
    const Primitive home = scene_.objects[g.object].solid;
    PrimitiveResult l = lift(approach);
    if (!l.ok) return l;
    const int container = objectWithin(containerAt);
    if (held_ >= 0 && container < 0) {
        scene_.objects[held_].solid = home;
        held_ = -1;
        park();
        return PrimitiveResult::failure("pour: no container at " + point(containerAt));
    }
    if (held_ >= 0) {
        // over the container at the height the lift left it (swept); the way back is the same path reversed
        const Primitive& vessel = scene_.objects[held_].solid;
        const Primitive& into = scene_.objects[container].solid;
        const cv::Vec3d over(into.centre[0], into.centre[1], vessel.centre[2]);
        const PrimitiveResult m = carryThrough({over}, "pour");
        if (!m.ok) return m;
        int load = -1;
        for (int i = 0; i < (int)scene_.objects.size() && load < 0; ++i)
            if (!scene_.objects[i].solid.visible && !scene_.objects[i].hand) load = i;
        scene_.objects[held_].solid = home;  // poured, then back where it stood
        held_ = -1;
        if (load >= 0) {
            scene_.objects[load].solid.visible = true;
            settle(load, freeSpotOnTop(container, load));
        }
    }
    slipped_ = false;
    park();
    PrimitiveResult r;
    r.object = container;
    return r;
}

PrimitiveResult ArmWorld::cut(const cv::Vec3d& objectAt, const cv::Vec3d& toolAt, const cv::Vec3d& approach) {
    PrimitiveResult g = grasp(toolAt, approach);
    if (!g.ok) return g;
    const Primitive home = scene_.objects[g.object].solid;
    const int tool = g.object;
    PrimitiveResult l = lift(approach);
    if (!l.ok) return l;
    if (held_ < 0) {  // the tool slipped: nothing is cut
        slipped_ = false;
        park();
        return PrimitiveResult();
    }
    const int object = objectWithin(objectAt);
    if (object < 0) {
        scene_.objects[tool].solid = home;
        held_ = -1;
        park();
        return PrimitiveResult::failure("cut: no object at " + point(objectAt));
    }
    if (scene_.objects[object].solid.shape != cv::secperc::SHAPE_BOX) {
        scene_.objects[tool].solid = home;
        held_ = -1;
        park();
        return PrimitiveResult::failure("cut " + scene_.objects[object].name + ": only box-shaped objects can be cut");
    }
    SceneObject piece = scene_.objects[object];
    Primitive& whole = scene_.objects[object].solid;
    const int axis = whole.size[0] >= whole.size[1] ? 0 : 1;
    const cv::Vec3d along(whole.rotation(0, axis), whole.rotation(1, axis), whole.rotation(2, axis));
    whole.size[axis] *= 0.5;
    piece.solid.size = whole.size;
    whole.centre -= along * whole.size[axis];
    piece.solid.centre = whole.centre + along * (2 * whole.size[axis]);
    piece.name = scene_.objects[object].name + "_piece";  // cv::sec's names: _piece, then _piece_2, ...
    for (int k = 2; scene_.find(piece.name) >= 0; ++k)
        piece.name = scene_.objects[object].name + "_piece_" + std::to_string(k);
    auto colour = pieceColours_.find(scene_.objects[object].name);
    if (colour != pieceColours_.end()) piece.solid.colour = colour->second;
    auto props = properties_.find(scene_.objects[object].name);
    if (props != properties_.end()) properties_[piece.name] = props->second;
    scene_.objects[tool].solid = home;  // the knife goes back into its holder
    held_ = -1;
    scene_.objects.insert(scene_.objects.begin() + hand_, piece);  // the hand stays last
    ++hand_;
    park();
    PrimitiveResult r;
    r.object = hand_ - 1;
    return r;
}

void ArmWorld::park() { scene_.objects[hand_].solid = parkedGripper_; }

bool ArmWorld::penetratesAny(int object) const {
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (i == object || o.hand || !o.solid.visible) continue;
        if (penetration(scene_.objects[object].solid, o.solid, params_.sweepSamples) > 0.002 ||
            penetration(o.solid, scene_.objects[object].solid, params_.sweepSamples) > 0.002)
            return true;
    }
    return false;
}

bool ArmWorld::clearOfOthers(int object, int below) const {
    for (int i = 0; i < (int)scene_.objects.size(); ++i) {
        const SceneObject& o = scene_.objects[i];
        if (i == object || i == below || o.hand || o.support || !o.solid.visible) continue;
        if (cv::secperc::primitiveDistance(scene_.objects[object].solid, o.solid, params_.sweepSamples) <
            params_.settleGap)
            return false;
    }
    return true;
}

std::vector<int> ArmWorld::carriedBy(int object) const {
    // what rests on a carrier (its top under the object's bottom) or hangs on it (touching it, resting on nothing)
    std::vector<int> carried, carriers{object};
    while (!carriers.empty()) {
        const int carrier = carriers.back();
        carriers.pop_back();
        for (int i = 1; i < (int)scene_.objects.size(); ++i) {
            const SceneObject& o = scene_.objects[i];
            if (i == object || o.hand || o.support || !o.solid.visible ||
                std::find(carried.begin(), carried.end(), i) != carried.end())
                continue;
            const std::vector<int> below = supportsOf(i);
            const bool rests = std::find(below.begin(), below.end(), carrier) != below.end();
            const bool hangs = below.empty() && cv::secperc::primitiveDistance(o.solid, scene_.objects[carrier].solid,
                                                                               params_.sweepSamples) < params_.contact;
            if (rests || hangs) {
                carried.push_back(i);
                carriers.push_back(i);
            }
        }
    }
    return carried;
}

bool ArmWorld::carriedFits(int object, const std::vector<int>& carried, const std::vector<cv::Vec3d>& offsets) {
    // the carried objects at their places on @p object, clear of everything outside the group
    for (size_t k = 0; k < carried.size(); ++k) {
        scene_.objects[carried[k]].solid.centre = scene_.objects[object].solid.centre + offsets[k];
        scene_.objects[carried[k]].solid.visible = true;
    }
    for (int c : carried)
        for (int i = 1; i < (int)scene_.objects.size(); ++i) {
            const SceneObject& o = scene_.objects[i];
            if (i == object || o.hand || o.support || !o.solid.visible ||
                std::find(carried.begin(), carried.end(), i) != carried.end())
                continue;
            if (cv::secperc::primitiveDistance(scene_.objects[c].solid, o.solid, params_.sweepSamples) <
                params_.settleGap) {
                for (int h : carried) scene_.objects[h].solid.visible = false;
                return false;
            }
        }
    return true;
}

void ArmWorld::settleFree(int object, const cv::Vec2d& xy, const std::vector<int>& carried, double highest) {
    // a falling or shoved object that would end inside or right beside another one rolls on: the nearest resting
    // place on rings of 1 cm around xy that keeps settleGap from every object but the one below, on a top no higher
    // than @p highest (a falling object does not roll up onto a taller neighbour); what it carries keeps its offset
    // and is hidden while the object itself is checked
    std::vector<cv::Vec3d> offsets;
    for (int c : carried) {
        offsets.push_back(scene_.objects[c].solid.centre - scene_.objects[object].solid.centre);
        scene_.objects[c].solid.visible = false;
    }
    for (int ring = 0; ring <= 20; ++ring) {
        const int count = ring == 0 ? 1 : 8 * ring;
        for (int k = 0; k < count; ++k) {
            const double a = 2 * CV_PI * k / count;
            const cv::Vec2d c = xy + 0.01 * ring * cv::Vec2d(std::cos(a), std::sin(a));
            int below = -1;
            if (restHeight(object, c, &below) > highest || below < 0) continue;
            settle(object, c);
            if (!penetratesAny(object) && clearOfOthers(object, below) && carriedFits(object, carried, offsets)) return;
        }
    }
    settle(object, xy);
    carriedFits(object, carried, offsets);
    for (int c : carried) scene_.objects[c].solid.visible = true;
}

void ArmWorld::dropHeld() {
    if (held_ < 0) return;
    const int object = held_;
    held_ = -1;
    const Primitive& p = scene_.objects[object].solid;
    settleFree(object, cv::Vec2d(p.centre[0], p.centre[1]), carriedBy(object), p.zRange()[0] + params_.contact);
    park();
}

void ArmWorld::displace(int object, const cv::Vec2d& xy) {
    CV_CheckGE(object, 1, "ArmWorld::displace: object");
    CV_CheckLT(object, hand_, "ArmWorld::displace: object");
    if (held_ == object) dropHeld();
    settleFree(object, xy, carriedBy(object));
}

void ArmWorld::remove(int object) {
    CV_CheckGE(object, 1, "ArmWorld::remove: object");
    CV_CheckLT(object, hand_, "ArmWorld::remove: object");
    if (held_ == object) {
        held_ = -1;
        park();
    }
    scene_.objects[object].solid.visible = false;
}

}  // namespace arm
}  // namespace rv
