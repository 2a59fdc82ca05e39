// Synthetic tabletop scenes: the named scenes (Fig. 3.8, 3.13 copies), random clutter and the views.
#include "random_draws.hpp"
#include "scene_view.hpp"

namespace cv {
namespace secperc {

int TabletopScene::find(const std::string& name) const {
    for (size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return (int)i;
    return -1;
}

int TabletopScene::hand() const {
    for (size_t i = 0; i < objects.size(); ++i)
        if (objects[i].hand) return (int)i;
    return -1;
}

std::vector<Primitive> TabletopScene::primitives() const {
    std::vector<Primitive> out;
    for (const SceneObject& o : objects) out.push_back(o.solid);
    return out;
}

sec::SemanticEventMatrix TabletopScene::relations(double contactTolerance) const {
    sec::SemanticEventMatrix sem((int)objects.size());
    for (int i = 0; i < (int)objects.size(); ++i)
        for (int j = i + 1; j < (int)objects.size(); ++j) {
            if (!objects[i].solid.visible || !objects[j].solid.visible)
                sem.set(i, j, sec::REL_ABSENT);
            else if (primitiveDistance(objects[i].solid, objects[j].solid) < contactTolerance)
                sem.set(i, j, sec::REL_TOUCHING);
        }
    return sem;
}

sec::Scene TabletopScene::toSecScene(bool withHand, double contactTolerance) const {
    std::vector<std::string> names;
    std::vector<int> supports;
    for (int i = 0; i < (int)objects.size(); ++i) {
        names.push_back(objects[i].name);
        if (objects[i].support) supports.push_back(i);
    }
    sec::Scene s = detail::sceneWithout(relations(contactTolerance), names, supports, withHand ? -1 : hand());
    s.validate("TabletopScene::toSecScene");
    return s;
}

namespace {

/** Builds scenes: every solid is axis-aligned and stands on the given height (0 = the table top). */
struct SceneBuilder {
    TabletopScene scene;

    SceneBuilder() {
        add("table", SHAPE_BOX, cv::Vec3d(0.6, 0.4, 0.01), cv::Vec2d(0, 0), -0.02, cv::Vec3b(150, 175, 195)).support =
            true;
    }
    /** The scene with the hand appended last, so object ids are the same with and without it. */
    TabletopScene finish() {
        // the gripper parked high at the side, outside the objects' area
        SceneObject& h =
            add("hand", SHAPE_CAPSULE, cv::Vec3d(0.02, 0, 0.05), cv::Vec2d(0.45, 0.3), 0.45, cv::Vec3b(90, 120, 230));
        h.hand = true;
        return scene;
    }
    SceneObject& add(const std::string& name, PrimitiveShape shape, const cv::Vec3d& size, const cv::Vec2d& xy,
                     double standOn, const cv::Vec3b& colour) {
        SceneObject o;
        o.name = name;
        o.solid.shape = shape;
        o.solid.size = size;
        o.solid.colour = colour;
        double half = shape == SHAPE_BOX       ? size[2]
                      : shape == SHAPE_SPHERE  ? size[0]
                      : shape == SHAPE_CAPSULE ? size[2] + size[0]
                                               : size[2];
        o.solid.centre = cv::Vec3d(xy[0], xy[1], standOn + half);
        scene.objects.push_back(o);
        return scene.objects.back();
    }
    double top(const std::string& name) const { return scene.objects[scene.find(name)].solid.zRange()[1]; }
};

TabletopScene scene1() {
    SceneBuilder b;
    b.add("cup", SHAPE_CYLINDER, cv::Vec3d(0.04, 0, 0.05), cv::Vec2d(-0.15, 0.0), 0, cv::Vec3b(200, 80, 40));
    b.add("box", SHAPE_BOX, cv::Vec3d(0.06, 0.05, 0.07), cv::Vec2d(-0.05, 0.0), 0, cv::Vec3b(60, 160, 200));
    b.add("red_pedestal", SHAPE_BOX, cv::Vec3d(0.04, 0.04, 0.05), cv::Vec2d(0.15, 0.05), 0, cv::Vec3b(40, 40, 200));
    b.add("apple", SHAPE_SPHERE, cv::Vec3d(0.04, 0, 0), cv::Vec2d(0.15, 0.05), b.top("red_pedestal"),
          cv::Vec3b(60, 60, 170));
    return b.finish();
}

TabletopScene scene2() {
    SceneBuilder b;
    b.add("cutting_board", SHAPE_BOX, cv::Vec3d(0.12, 0.08, 0.01), cv::Vec2d(-0.2, 0), 0, cv::Vec3b(70, 130, 170));
    b.add("blue_plate", SHAPE_CYLINDER, cv::Vec3d(0.07, 0, 0.008), cv::Vec2d(-0.2, 0), b.top("cutting_board"),
          cv::Vec3b(190, 90, 50));
    b.add("green_plate", SHAPE_CYLINDER, cv::Vec3d(0.11, 0, 0.008), cv::Vec2d(0.12, 0.02), 0, cv::Vec3b(60, 170, 60));
    b.add("apple", SHAPE_SPHERE, cv::Vec3d(0.035, 0, 0), cv::Vec2d(0.07, 0.02), b.top("green_plate"),
          cv::Vec3b(50, 50, 180));
    b.add("yellow_pedestal", SHAPE_BOX, cv::Vec3d(0.03, 0.03, 0.04), cv::Vec2d(0.135, 0.02), b.top("green_plate"),
          cv::Vec3b(40, 200, 220));
    b.add("jar", SHAPE_CYLINDER, cv::Vec3d(0.03, 0, 0.05), cv::Vec2d(0.135, 0.02), b.top("yellow_pedestal"),
          cv::Vec3b(170, 170, 150));
    return b.finish();
}

TabletopScene scene3() {
    SceneBuilder b;
    b.add("apple", SHAPE_SPHERE, cv::Vec3d(0.04, 0, 0), cv::Vec2d(-0.25, -0.05), 0, cv::Vec3b(60, 170, 90));
    b.add("cup", SHAPE_CYLINDER, cv::Vec3d(0.04, 0, 0.05), cv::Vec2d(-0.17, -0.05), 0, cv::Vec3b(200, 80, 40));
    b.add("spoon_holder", SHAPE_CYLINDER, cv::Vec3d(0.035, 0, 0.06), cv::Vec2d(0, 0.1), 0, cv::Vec3b(80, 80, 80));
    // the spoons stand in the holder: their lower ends are inside it, they do not reach the table
    b.add("spoon_1", SHAPE_BOX, cv::Vec3d(0.004, 0.012, 0.06), cv::Vec2d(-0.012, 0.1), 0.08, cv::Vec3b(30, 30, 30));
    b.add("spoon_2", SHAPE_BOX, cv::Vec3d(0.004, 0.012, 0.06), cv::Vec2d(0.012, 0.1), 0.08, cv::Vec3b(40, 140, 240));
    b.add("board", SHAPE_BOX, cv::Vec3d(0.08, 0.06, 0.01), cv::Vec2d(0.2, -0.08), 0, cv::Vec3b(70, 130, 170));
    b.add("orange", SHAPE_SPHERE, cv::Vec3d(0.035, 0, 0), cv::Vec2d(0.2, -0.08), b.top("board"),
          cv::Vec3b(30, 140, 250));
    b.add("knife_holder", SHAPE_BOX, cv::Vec3d(0.04, 0.03, 0.06), cv::Vec2d(0.3, 0.15), 0, cv::Vec3b(50, 90, 120));
    b.add("knife", SHAPE_BOX, cv::Vec3d(0.003, 0.01, 0.08), cv::Vec2d(0.257, 0.15), 0.03, cv::Vec3b(200, 200, 200));
    b.add("red_pedestal", SHAPE_BOX, cv::Vec3d(0.04, 0.04, 0.05), cv::Vec2d(-0.05, 0.2), 0, cv::Vec3b(40, 40, 200));
    return b.finish();
}

TabletopScene sceneSideBySide() {
    SceneBuilder b;
    b.add("box_a", SHAPE_BOX, cv::Vec3d(0.04, 0.04, 0.04), cv::Vec2d(-0.04, 0), 0, cv::Vec3b(60, 170, 60));
    b.add("box_b", SHAPE_BOX, cv::Vec3d(0.04, 0.04, 0.04), cv::Vec2d(0.04, 0), 0, cv::Vec3b(190, 90, 50));
    return b.finish();
}

TabletopScene sceneStacked() {
    SceneBuilder b;
    b.add("box_a", SHAPE_BOX, cv::Vec3d(0.05, 0.05, 0.04), cv::Vec2d(0, 0), 0, cv::Vec3b(60, 170, 60));
    b.add("box_b", SHAPE_BOX, cv::Vec3d(0.035, 0.035, 0.03), cv::Vec2d(0, 0), b.top("box_a"), cv::Vec3b(190, 90, 50));
    return b.finish();
}

TabletopScene sceneTwoBoxes() {
    SceneBuilder b;
    b.add("green_cube", SHAPE_BOX, cv::Vec3d(0.03, 0.03, 0.03), cv::Vec2d(-0.05, 0), 0, cv::Vec3b(60, 170, 60));
    b.add("blue_cube", SHAPE_BOX, cv::Vec3d(0.03, 0.03, 0.03), cv::Vec2d(0.05, 0), 0, cv::Vec3b(190, 90, 50));
    return b.finish();
}

/** Radius of the solid's footprint (a circle containing it seen from above). */
double footprint(const Primitive& p) { return p.shape == SHAPE_BOX ? std::hypot(p.size[0], p.size[1]) : p.size[0]; }

/** True if a footprint of radius r at xy keeps @p clearance from every object standing on the table. */
bool placeIsFree(const TabletopScene& s, const cv::Vec2d& xy, double r, double clearance, int ignore = -1) {
    for (int i = 0; i < (int)s.objects.size(); ++i) {
        const SceneObject& o = s.objects[i];
        if (o.support || o.hand || i == ignore) continue;
        double d = std::hypot(o.solid.centre[0] - xy[0], o.solid.centre[1] - xy[1]);
        if (d < r + footprint(o.solid) + clearance) return false;
    }
    return true;
}

}  // namespace

std::vector<std::string> tabletopSceneNames() {
    return {"side_by_side", "stacked", "two_boxes", "scene1", "scene2", "scene3"};
}

TabletopScene makeTabletopScene(const std::string& name) {
    if (name == "side_by_side") return sceneSideBySide();
    if (name == "stacked") return sceneStacked();
    if (name == "two_boxes") return sceneTwoBoxes();
    if (name == "scene1") return scene1();
    if (name == "scene2") return scene2();
    if (name == "scene3") return scene3();
    CV_Error(cv::Error::StsBadArg, "makeTabletopScene: unknown scene name '" + name +
                                       "' (side_by_side, stacked, two_boxes, scene1, scene2, scene3)");
}

TabletopScene randomTabletopScene(int objects, uint64 seed) {
    CV_CheckGE(objects, 1, "randomTabletopScene: objects");
    CV_CheckLE(objects, 12, "randomTabletopScene: objects");
    cv::RNG rng(seed * 2654435761ULL + 17);
    SceneBuilder b;
    int placed = 0;
    for (int attempt = 0; attempt < 500 && placed < objects; ++attempt) {
        int kind = rng.uniform(0, 3);
        PrimitiveShape shape = kind == 0 ? SHAPE_BOX : kind == 1 ? SHAPE_CYLINDER : SHAPE_SPHERE;
        double s = rng.uniform(0.03, 0.05);
        cv::Vec3d size(s, 0, 0);
        if (shape == SHAPE_BOX) {
            size[2] = rng.uniform(0.025, 0.05);  // the height first: see random_draws.hpp
            size[1] = rng.uniform(0.03, 0.05);
        } else if (shape == SHAPE_CYLINDER) {
            size[2] = rng.uniform(0.025, 0.06);
        }
        std::string name = "object_" + std::to_string(placed + 1);
        double mode = rng.uniform(0.0, 1.0);
        int base = 1 + (placed > 0 ? rng.uniform(0, placed) : 0);
        if (placed > 0 && mode < 0.2 && b.scene.objects[base].solid.shape != SHAPE_SPHERE) {
            // stack on a flat-topped object
            const Primitive& under = b.scene.objects[base].solid;
            cv::Vec2d xy(under.centre[0], under.centre[1]);
            bool onTop = false;
            for (size_t i = 1; i < b.scene.objects.size(); ++i)
                onTop |= b.scene.objects[i].solid.zRange()[0] > under.zRange()[1] - 1e-9 &&
                         std::hypot(b.scene.objects[i].solid.centre[0] - xy[0],
                                    b.scene.objects[i].solid.centre[1] - xy[1]) < 0.01;
            Primitive probe;
            probe.shape = shape;
            probe.size = size;
            if (onTop || under.zRange()[1] > 0.15 || !placeIsFree(b.scene, xy, footprint(probe), 0.03, base)) continue;
            b.add(name, shape, size, xy, under.zRange()[1], detail::randomColour(rng));
        } else if (placed > 0 && mode < 0.4 && shape == SHAPE_BOX && b.scene.objects[base].solid.shape == SHAPE_BOX &&
                   b.scene.objects[base].solid.zRange()[0] < 1e-9) {
            // side by side with a box on the table, touching along x
            const Primitive& next = b.scene.objects[base].solid;
            cv::Vec2d xy(next.centre[0] + next.size[0] + size[0], next.centre[1]);
            Primitive probe;
            probe.size = size;
            if (!placeIsFree(b.scene, xy, footprint(probe), 0.04, base) || std::abs(xy[0]) > 0.4) continue;
            b.add(name, shape, size, xy, 0, detail::randomColour(rng));
        } else {
            cv::Vec2d xy = detail::uniformXY(rng, -0.35, 0.35, -0.2, 0.25);
            Primitive probe;
            probe.shape = shape;
            probe.size = size;
            if (!placeIsFree(b.scene, xy, footprint(probe), 0.04)) continue;
            b.add(name, shape, size, xy, 0, detail::randomColour(rng));
        }
        ++placed;
    }
    return b.finish();
}

RenderView frontView(int index, const PinholeCamera& camera) {
    CV_CheckGE(index, 0, "frontView: index");
    CV_CheckLT(index, 10, "frontView: index");
    double azimuth = (-40.0 + index * 80.0 / 9.0) * CV_PI / 180.0;
    double elevation = (30.0 + 20.0 * ((index * 3) % 10) / 9.0) * CV_PI / 180.0;
    double distance = 0.9 + 0.3 * ((index * 7) % 10) / 9.0;
    cv::Vec3d target(0, 0.03, 0.05);
    cv::Vec3d eye = target + distance * cv::Vec3d(std::sin(azimuth) * std::cos(elevation),
                                                  -std::cos(azimuth) * std::cos(elevation), std::sin(elevation));
    return RenderView::lookAt(eye, target, camera);
}

}  // namespace secperc
}  // namespace cv
