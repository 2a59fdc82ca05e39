// Scripted manipulation actions: piecewise-linear hand and object motions, ground-truth SEMs per frame.
#include "precomp.hpp"
#include "random_draws.hpp"

namespace cv {
namespace secperc {

sec::SemanticEventChain ActionSequence::chain() const {
    std::vector<std::string> names;
    for (const SceneObject& o : frames.front().objects) names.push_back(o.name);
    sec::SemanticEventChain c(names);
    for (int k : keyframes()) c.append(relations[k], k);
    return c;
}

std::vector<int> ActionSequence::keyframes() const {
    std::vector<int> k;
    for (int f = 0; f < (int)relations.size(); ++f)
        if (f == 0 || relations[f] != relations[f - 1]) k.push_back(f);
    return k;
}

std::vector<std::string> scriptedActions() {
    return {"push", "pick_and_place", "put_on_top", "take_down", "push_apart", "push_together"};
}

namespace {

/** Poses of the hand and of main at one instant of the script. */
struct Waypoint {
    cv::Vec3d hand;
    cv::Vec3d main;
};

const double kHandRadius = 0.02;
const double kLift = 0.10;

double halfHeight(const Primitive& p) { return p.centre[2] - p.zRange()[0]; }
double halfExtent(const Primitive& p, int axis) { return p.shape == SHAPE_BOX ? p.size[axis] : p.size[0]; }

/** Hand height for pushing: its lowest point 2.5 cm above main's bottom (well clear of the support: more
    than the touching threshold at 1.2 m, so the hand never seems to touch the table). */
double pushHeight(const Primitive& hand, const Primitive& main) {
    return main.zRange()[0] + 0.025 + hand.size[2] + hand.size[0];
}

/** Hand centre touching main's top from above. */
double graspHeight(const Primitive& hand, const Primitive& main) {
    return main.zRange()[1] + hand.size[2] + hand.size[0];
}

/** Push main by @p shift along the horizontal unit @p dir, the hand touching main's side opposite to it. */
std::vector<Waypoint> pushWaypoints(const Primitive& hand, const Primitive& main, const cv::Vec3d& dir, double shift) {
    int axis = std::abs(dir[0]) > 0.5 ? 0 : 1;
    cv::Vec3d m = main.centre;
    cv::Vec3d contact = m - dir * (halfExtent(main, axis) + hand.size[0]);
    contact[2] = pushHeight(hand, main);
    cv::Vec3d high = contact - dir * 0.08;
    high[2] = m[2] + 0.25;
    cv::Vec3d moved = dir * shift;
    return {{high, m},
            {contact - dir * 0.06, m},
            {contact, m},
            {contact + moved, m + moved},
            {contact + moved - dir * 0.06, m + moved},
            {high + moved, m + moved}};
}

/** Pick main from the top, carry it and set it down with its bottom at @p place (x, y, z of the bottom). */
std::vector<Waypoint> pickWaypoints(const Primitive& hand, const Primitive& main, const cv::Vec3d& place) {
    cv::Vec3d m = main.centre;
    cv::Vec3d grasp(m[0], m[1], graspHeight(hand, main));
    cv::Vec3d placed(place[0], place[1], place[2] + halfHeight(main));
    cv::Vec3d handPlaced = placed + (grasp - m);
    double carryZ = std::max(m[2], placed[2]) + kLift;
    cv::Vec3d carryFrom(m[0], m[1], carryZ), carryTo(placed[0], placed[1], carryZ);
    return {{grasp + cv::Vec3d(0, 0, 0.15), m}, {grasp, m},           {grasp + (carryFrom - m), carryFrom},
            {grasp + (carryTo - m), carryTo},   {handPlaced, placed}, {handPlaced + cv::Vec3d(0, 0, 0.12), placed}};
}

void requireRole(int id, const TabletopScene& s, const std::string& action, const std::string& role) {
    if (id < 0 || id >= (int)s.objects.size() || s.objects[id].hand)
        CV_Error(cv::Error::StsBadArg, "scriptAction: " + action + " needs the role '" + role +
                                           "' bound to an object id, got " + std::to_string(id));
}

std::vector<Waypoint> actionWaypoints(const TabletopScene& s, const std::string& action, const sec::RoleBinding& r,
                                      const cv::Vec2d& target) {
    const Primitive& hand = s.objects[s.hand()].solid;
    requireRole(r.main, s, action, "main");
    const Primitive& main = s.objects[r.main].solid;
    if (s.objects[r.main].support)
        CV_Error(cv::Error::StsBadArg, "scriptAction: main must not be a support, got " + s.objects[r.main].name);
    if (action == "push") return pushWaypoints(hand, main, cv::Vec3d(1, 0, 0), 0.08);
    if (action == "push_apart") {
        requireRole(r.primary, s, action, "primary");
        // slide main away along y, across the shared face, until it is clear of primary
        double shift = 2 * halfExtent(main, 1) + 0.04;
        return pushWaypoints(hand, main, cv::Vec3d(0, 1, 0), shift);
    }
    if (action == "push_together") {
        requireRole(r.secondary, s, action, "secondary");
        const Primitive& sec = s.objects[r.secondary].solid;
        double gap = std::abs(sec.centre[0] - main.centre[0]) - halfExtent(main, 0) - halfExtent(sec, 0);
        if (gap <= 0.01 || sec.centre[0] < main.centre[0] || std::abs(sec.centre[1] - main.centre[1]) > 0.02)
            CV_Error(cv::Error::StsBadArg,
                     "scriptAction: push_together needs secondary on main's +x side, in line, "
                     "more than 1 cm away");
        return pushWaypoints(hand, main, cv::Vec3d(1, 0, 0), gap);
    }
    if (action == "put_on_top") {
        requireRole(r.secondary, s, action, "secondary");
        const Primitive& sec = s.objects[r.secondary].solid;
        return pickWaypoints(hand, main, cv::Vec3d(sec.centre[0], sec.centre[1], sec.zRange()[1]));
    }
    if (action == "pick_and_place" || action == "take_down")
        return pickWaypoints(hand, main, cv::Vec3d(target[0], target[1], 0));
    CV_Error(cv::Error::StsBadArg, "scriptAction: unknown action '" + action +
                                       "' (push, pick_and_place, put_on_top, take_down, push_apart, push_together)");
}

}  // namespace

ActionSequence scriptAction(const TabletopScene& scene, const std::string& action, const sec::RoleBinding& roles,
                            const cv::Vec2d& target, int framesPerPhase) {
    CV_CheckGE(framesPerPhase, 2, "scriptAction: framesPerPhase");
    if (scene.hand() < 0) CV_Error(cv::Error::StsBadArg, "scriptAction: the scene has no hand");
    std::vector<Waypoint> w = actionWaypoints(scene, action, roles, target);
    ActionSequence seq;
    seq.action = action;
    seq.roles = roles;
    const int hand = scene.hand();
    for (size_t k = 0; k + 1 < w.size(); ++k)
        for (int f = (k == 0 ? 0 : 1); f <= framesPerPhase; ++f) {
            double s = double(f) / framesPerPhase;
            TabletopScene frame = scene;
            frame.objects[hand].solid.centre = w[k].hand * (1 - s) + w[k + 1].hand * s;
            frame.objects[roles.main].solid.centre = w[k].main * (1 - s) + w[k + 1].main * s;
            seq.relations.push_back(frame.relations());
            seq.frames.push_back(frame);
        }
    return seq;
}

namespace {

/** A small scene for one action type: main and the role objects placed so the script fits, plus clutter
away from the hand's path. */
ActionSequence randomSequenceOf(const std::string& action, cv::RNG& rng, int framesPerPhase) {
    TabletopScene s = makeTabletopScene("two_boxes");
    SceneObject handObject = s.objects[s.hand()];
    s.objects.resize(1);  // the table; the hand goes last (below)
    auto addBox = [&](const std::string& name, const cv::Vec2d& xy, double onZ, double h) {
        SceneObject o;
        o.name = name;
        o.solid.shape = SHAPE_BOX;
        const cv::Vec2d footprint = detail::uniformXY(rng, 0.03, 0.045, 0.03, 0.045);
        o.solid.size = cv::Vec3d(footprint[0], footprint[1], h);
        o.solid.centre = cv::Vec3d(xy[0], xy[1], onZ + h);
        o.solid.colour = detail::randomColour(rng);
        s.objects.push_back(o);
        return (int)s.objects.size() - 1;
    };
    cv::Vec2d m = detail::uniformXY(rng, -0.15, 0.0, -0.08, 0.05);
    sec::RoleBinding roles;
    roles.main = addBox("main", m, 0, rng.uniform(0.03, 0.05));
    const Primitive& main = s.objects[roles.main].solid;
    cv::Vec2d target(m[0] + 0.2, m[1] + rng.uniform(-0.05, 0.05));
    if (action == "push_apart") {
        double hx = main.size[0];
        roles.primary = addBox("primary", cv::Vec2d(0, 0), 0, rng.uniform(0.03, 0.05));
        Primitive& p = s.objects[roles.primary].solid;
        p.centre[0] = m[0] + hx + p.size[0];
        p.centre[1] = m[1];
    } else if (action == "push_together") {
        roles.secondary = addBox("secondary", cv::Vec2d(0, 0), 0, rng.uniform(0.03, 0.05));
        Primitive& p = s.objects[roles.secondary].solid;
        p.centre[0] = m[0] + main.size[0] + p.size[0] + rng.uniform(0.03, 0.06);
        p.centre[1] = m[1];
    } else if (action == "put_on_top") {
        roles.secondary = addBox("secondary", target, 0, rng.uniform(0.02, 0.04));
    } else if (action == "take_down") {
        // main stands on a base: rebuild it on top
        int base = addBox("base", m, 0, rng.uniform(0.02, 0.035));
        Primitive& b = s.objects[base].solid;
        b.size[0] = b.size[1] = 0.05;
        s.objects[roles.main].solid.centre[2] += b.zRange()[1];
        roles.secondary = 0;  // put down on the table
    } else if (action == "pick_and_place") {
        roles.secondary = 0;
    }
    // clutter behind the scene, away from every path
    int clutter = rng.uniform(0, 3);
    for (int i = 0; i < clutter; ++i) {
        const double h = rng.uniform(0.03, 0.06);  // before the position: see random_draws.hpp
        addBox("clutter_" + std::to_string(i + 1), cv::Vec2d(-0.25 + 0.2 * i + rng.uniform(-0.03, 0.03), 0.32), 0, h);
    }
    s.objects.push_back(handObject);
    return scriptAction(s, action, roles, target, framesPerPhase);
}

}  // namespace

ActionSequence randomActionSequence(uint64 seed, int actionIndex, int framesPerPhase) {
    std::vector<std::string> actions = scriptedActions();
    CV_CheckLT(actionIndex, (int)actions.size(), "randomActionSequence: actionIndex");
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ULL + 3);
    int a = actionIndex >= 0 ? actionIndex : rng.uniform(0, (int)actions.size());
    return randomSequenceOf(actions[a], rng, framesPerPhase);
}

}  // namespace secperc
}  // namespace cv
