// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// World files of the arm app and their random placements (see task.hpp).
#include "arm/task.hpp"

#include "arm/world.hpp"
#include "robovision/apps/config_reader.hpp"

#include <opencv2/secperc/primitives.hpp>

#include <cmath>
#include <functional>
#include "robovision/random_draws.hpp"

namespace rv {
namespace arm {

using cv::secperc::Primitive;
using cv::secperc::SceneObject;
using rv::apps::ConfigReader;

namespace {

const double kTableHalfX = 0.6, kTableHalfY = 0.4;

cv::secperc::PrimitiveShape shapeOf(const ConfigReader& entry) {
    const std::string s = entry.text("shape");
    if (s == "box") return cv::secperc::SHAPE_BOX;
    if (s == "cylinder") return cv::secperc::SHAPE_CYLINDER;
    if (s == "sphere") return cv::secperc::SHAPE_SPHERE;
    entry.fail("shape", "'" + s + "' is not box, cylinder or sphere");
}

bool isWord(const std::string& s) {
    if (s.empty()) return false;
    for (unsigned char c : s)
        if (!(std::isalnum(c) || c == '_')) return false;
    return true;
}

std::vector<std::string> wordsOf(const ConfigReader& entry, const std::string& key) {
    std::vector<std::string> words;
    if (!entry.has(key)) return words;
    const cv::FileNode list = entry.node()[key];
    if (!list.isSeq()) entry.fail(key, "expected a list of words");
    for (const cv::FileNode& w : list) {
        if (!w.isString() || !isWord((std::string)w)) entry.fail(key, "expected single words (letters, digits, _)");
        words.push_back((std::string)w);
    }
    return words;
}

cv::Vec3b colourOf(const ConfigReader& entry, const std::string& key) {
    const cv::Vec3d c = entry.vec3(key, 0, 255);
    return cv::Vec3b((uchar)std::lround(c[0]), (uchar)std::lround(c[1]), (uchar)std::lround(c[2]));
}

/** Solids of the same world that interpenetrate (more than 1 mm). */
bool overlaps(const Primitive& a, const Primitive& b) {
    for (const cv::Vec3d& s : a.surfaceSamples(400))
        if (b.signedDistance(s) < -0.001) return true;
    return false;
}

/** One entry of `objects`: the solid with its centre at height 0 (resolveHeights() stacks it). */
SceneObject readObject(const ConfigReader& entry, const cv::secperc::TabletopScene& scene) {
    SceneObject o;
    o.name = entry.text("name");
    if (!isWord(o.name)) entry.fail("name", "'" + o.name + "' is not a single word");
    if (o.name == "table" || o.name == "hand") entry.fail("name", "'" + o.name + "' is reserved (added by the reader)");
    if (scene.find(o.name) >= 0) entry.fail("name", "'" + o.name + "' is given twice");
    o.solid.shape = shapeOf(entry);
    const cv::Vec3d size = entry.vec3("size", 0, 0.5);
    const bool box = o.solid.shape == cv::secperc::SHAPE_BOX;
    const bool sphere = o.solid.shape == cv::secperc::SHAPE_SPHERE;
    if (size[0] <= 0 || (box && size[1] <= 0) || (!sphere && size[2] <= 0))
        entry.fail("size", "the half extents of a " + entry.text("shape") + " must be > 0");
    o.solid.size = box ? size : sphere ? cv::Vec3d(size[0], 0, 0) : cv::Vec3d(size[0], 0, size[2]);
    o.solid.colour = colourOf(entry, "colour");
    o.solid.visible = !entry.flagOr("hidden", false);
    o.solid.centre =
        cv::Vec3d(entry.realOr("x", 0, -kTableHalfX, kTableHalfX), entry.realOr("y", 0, -kTableHalfY, kTableHalfY), 0);
    return o;
}

/** Stands every object on the top of its `on` object (any object of the file; chains are followed) or at its
    `bottom` height, then rejects solids that interpenetrate. */
void resolveHeights(const ConfigReader& cfg, const std::vector<std::string>& on, cv::secperc::TabletopScene& scene) {
    const int n = (int)scene.objects.size();
    std::vector<int> state(n, 0);  // 0 open, 1 in progress, 2 done
    state[0] = 2;
    std::function<void(int)> stand = [&](int i) {
        if (state[i] == 2) return;
        const ConfigReader entry = cfg.element("objects", i - 1);
        if (state[i] == 1) entry.fail("on", "objects stand on each other in a cycle");
        state[i] = 1;
        if (on[i].empty()) {  // hangs at a given height (`bottom`), e.g. a knife in its holder
            Primitive& p = scene.objects[i].solid;
            p.centre[2] = entry.real("bottom", 0, 1) - (p.zRange()[0] - p.centre[2]);
            state[i] = 2;
            return;
        }
        const int below = scene.find(on[i]);
        if (below < 0 || below == i || scene.objects[below].hand)
            entry.fail("on", "'" + on[i] + "' is not another object of the file (or the table)");
        stand(below);
        Primitive& p = scene.objects[i].solid;
        p.centre[2] += scene.objects[below].solid.zRange()[1] - p.zRange()[0];
        state[i] = 2;
    };
    for (int i = 1; i < n; ++i) stand(i);
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < i; ++j) {
            const Primitive &a = scene.objects[i].solid, &b = scene.objects[j].solid;
            if (a.visible && b.visible && (overlaps(a, b) || overlaps(b, a)))
                cfg.element("objects", i - 1)
                    .fail("x", "object '" + scene.objects[i].name + "' overlaps '" + scene.objects[j].name + "'");
        }
}

SceneObject tableObject() {
    SceneObject t;
    t.name = "table";
    t.support = true;
    t.solid.shape = cv::secperc::SHAPE_BOX;
    t.solid.size = cv::Vec3d(kTableHalfX, kTableHalfY, 0.01);
    t.solid.centre = cv::Vec3d(0, 0, -0.01);
    t.solid.colour = cv::Vec3b(150, 175, 195);
    return t;
}

SceneObject handObject() {
    // as the secperc scenes park it: high at the side, outside the objects' area
    SceneObject h;
    h.name = "hand";
    h.hand = true;
    h.solid.shape = cv::secperc::SHAPE_CAPSULE;
    h.solid.size = cv::Vec3d(0.02, 0, 0.05);
    h.solid.centre = cv::Vec3d(0.45, 0.3, 0.45 + 0.07);
    h.solid.colour = cv::Vec3b(90, 120, 230);
    return h;
}

}  // namespace

ArmTask loadArmTask(const std::string& file) {
    const ConfigReader cfg = ConfigReader::open(file);
    ArmTask task;
    task.name = cfg.textOr("name", "world");
    task.goal = cfg.textOr("goal", "");
    task.symbolic = cfg.flagOr("symbolic", false);
    task.scene.objects.push_back(tableObject());
    const cv::FileNode list = cfg.node()["objects"];
    if (!list.isSeq() || list.size() == 0) cfg.fail("objects", "expected a non-empty list of objects");
    std::vector<std::string> on{""};
    for (int i = 0; i < (int)list.size(); ++i) {
        const ConfigReader entry = cfg.element("objects", i);
        SceneObject o = readObject(entry, task.scene);
        if (entry.has("bottom") && entry.has("on")) entry.fail("bottom", "give either 'on' or 'bottom'");
        on.push_back(entry.has("bottom") ? std::string() : entry.textOr("on", "table"));
        const std::vector<std::string> props = wordsOf(entry, "properties");
        if (!props.empty()) task.properties[o.name] = props;
        if (entry.has("piece_colour")) task.pieceColours[o.name] = colourOf(entry, "piece_colour");
        task.scene.objects.push_back(o);
    }
    resolveHeights(cfg, on, task.scene);
    task.scene.objects.push_back(handObject());
    return task;
}

ArmTask scenarioTask(int n, const std::string& dataDir) {
    if (n < 1 || n > 4)
        CV_Error(cv::Error::StsBadArg, "scenarioTask: scenario " + std::to_string(n) + " is not one of 1..4");
    return loadArmTask(dataDir + "/scenario" + std::to_string(n) + ".yml");
}

namespace {

/** Group of every object: objects connected through contacts above the table share a group. */
std::vector<int> contactGroups(const cv::secperc::TabletopScene& scene) {
    const int n = (int)scene.objects.size();
    std::vector<int> group(n);
    for (int i = 0; i < n; ++i) group[i] = i;
    std::function<int(int)> root = [&](int i) { return group[i] == i ? i : group[i] = root(group[i]); };
    for (int i = 1; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const SceneObject &a = scene.objects[i], &b = scene.objects[j];
            if (a.hand || b.hand || !a.solid.visible || !b.solid.visible) continue;
            if (cv::secperc::primitiveDistance(a.solid, b.solid, 400) < 0.004) group[root(i)] = root(j);
        }
    for (int i = 0; i < n; ++i) group[i] = root(i);
    return group;
}

bool groupsApart(const cv::secperc::TabletopScene& scene, const std::vector<int>& group) {
    for (size_t i = 1; i < scene.objects.size(); ++i)
        for (size_t j = i + 1; j < scene.objects.size(); ++j) {
            const SceneObject &a = scene.objects[i], &b = scene.objects[j];
            if (a.hand || b.hand || !a.solid.visible || !b.solid.visible || group[i] == group[j]) continue;
            if (cv::secperc::primitiveDistance(a.solid, b.solid, 400) < 0.04) return false;
        }
    return true;
}

}  // namespace

ArmTask randomPlacement(const ArmTask& task, uint64 seed, double shift) {
    CV_CheckGE(shift, 0.0, "randomPlacement: shift");
    const std::vector<int> group = contactGroups(task.scene);
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ULL + 7);
    for (int attempt = 0; attempt < 200; ++attempt) {
        ArmTask t = task;
        std::map<int, cv::Vec3d> offset;
        for (size_t i = 1; i < t.scene.objects.size(); ++i) {
            if (t.scene.objects[i].hand) continue;
            if (!offset.count(group[i]))
                offset[group[i]] = rv::uniformVec(rng, cv::Vec3d(-shift, -shift, 0), cv::Vec3d(shift, shift, 0));
            t.scene.objects[i].solid.centre += offset[group[i]];
        }
        bool onTable = true;
        for (const SceneObject& o : t.scene.objects)
            if (!o.hand && !o.support)
                onTable &= std::abs(o.solid.centre[0]) < kTableHalfX - 0.05 &&
                           std::abs(o.solid.centre[1]) < kTableHalfY - 0.05;
        if (onTable && groupsApart(t.scene, group)) return t;
    }
    return task;  // no placement found: the file's own (the caller's scene is valid)
}

}  // namespace arm
}  // namespace rv
