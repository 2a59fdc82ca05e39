// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmWorld primitives against analytic expectations: resting heights, push contact, swept collisions, faults.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using cv::secperc::primitiveDistance;

/** A world from the `objects` list of a world file (the table and the hand are added). */
ArmWorld worldOf(const std::string& objects) {
    const ArmTask t = loadArmTask(writeTempFile(".yml", "%YAML:1.0\n---\nobjects:\n" + objects));
    return ArmWorld(t.scene, ArmWorldParams(), t.properties, t.pieceColours);
}

const cv::secperc::Primitive& solid(const ArmWorld& w, const std::string& name) {
    return w.scene().objects[w.require(name)].solid;
}

cv::sec::Relation relation(const ArmWorld& w, const std::string& a, const std::string& b) {
    const cv::sec::Scene s = w.trueSecScene();
    return s.sem.at(s.find(a), s.find(b));
}

const cv::Vec3d up(0, 0, 1);

TEST(Arm_World, placed_object_rests_on_the_top_of_its_support) {
    ArmWorld w = worldOf(
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.15, colour: [40, 40, 200] }\n"
        "  - { name: box, shape: box, size: [0.05, 0.05, 0.03], x: 0.1, colour: [40, 200, 220] }\n");
    const cv::Vec3d ball = solid(w, "ball").centre, box = solid(w, "box").centre;
    ASSERT_TRUE(w.grasp(ball + cv::Vec3d(0, 0, 0.03), up).ok);
    ASSERT_TRUE(w.lift(up).ok);
    EXPECT_GT(solid(w, "ball").zRange()[0], 0.1);
    ASSERT_TRUE(w.move(box + cv::Vec3d(0, 0, 0.15), 0.2).ok);
    const PrimitiveResult r = w.place(box + cv::Vec3d(0.01, -0.01, 0));
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(w.require("box"), r.object);
    EXPECT_NEAR(0.06, solid(w, "ball").zRange()[0], 1e-9);  // the box top: 2 x 0.03
    EXPECT_NEAR(0.11, solid(w, "ball").centre[0], 1e-9);
    EXPECT_NEAR(-0.01, solid(w, "ball").centre[1], 1e-9);
    EXPECT_EQ(-1, w.holding());
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "ball", "box"));
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "ball", "table"));
}

TEST(Arm_World, pushed_object_moves_until_it_touches_the_target) {
    ArmWorld w = worldOf(
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.15, colour: [40, 40, 200] }\n"
        "  - { name: box, shape: box, size: [0.03, 0.03, 0.05], x: 0.05, colour: [40, 200, 220] }\n");
    const cv::Vec3d start = solid(w, "ball").centre;
    const PrimitiveResult r = w.push(start, cv::Vec3d(1, 0, 0));
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(w.require("box"), r.object);
    const cv::Vec3d end = solid(w, "ball").centre;
    EXPECT_NEAR(0.05 - 0.03 - 0.03, end[0], 0.003);  // touching the box face: centre one radius before it
    EXPECT_NEAR(start[1], end[1], 1e-12);
    EXPECT_NEAR(start[2], end[2], 1e-12);
    EXPECT_LT(primitiveDistance(solid(w, "ball"), solid(w, "box")), 0.004);
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "ball", "box"));
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "ball", "table"));
}

TEST(Arm_World, push_stops_at_an_object_in_the_way) {
    ArmWorld w = worldOf(
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.2, colour: [40, 40, 200] }\n"
        "  - { name: block, shape: box, size: [0.02, 0.02, 0.02], x: -0.08, colour: [50, 170, 60] }\n"
        "  - { name: box, shape: box, size: [0.03, 0.03, 0.05], x: 0.05, colour: [40, 200, 220] }\n");
    const PrimitiveResult r = w.push(solid(w, "ball").centre, cv::Vec3d(1, 0, 0));
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(w.require("block"), r.object);
    EXPECT_NEAR(-0.08 - 0.02 - 0.03, solid(w, "ball").centre[0], 0.003);
}

TEST(Arm_World, grasp_along_a_forbidden_direction_collides_and_changes_nothing) {
    // two touching boxes side by side along x (the Fig. 3.8 situation)
    ArmWorld w = worldOf(
        "  - { name: a, shape: box, size: [0.03, 0.03, 0.03], x: -0.03, colour: [60, 170, 60] }\n"
        "  - { name: b, shape: box, size: [0.03, 0.03, 0.03], x: 0.03, colour: [190, 90, 50] }\n");
    const cv::Vec3d a = solid(w, "a").centre;
    PrimitiveResult r = w.grasp(a, cv::Vec3d(1, 0, 0));  // the gripper would sit inside b
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.collision);
    EXPECT_PRED2(contains, r.reason, "collides with b");
    EXPECT_EQ(-1, w.holding());
    r = w.grasp(a, cv::Vec3d(0.7, 0, 0.7));  // sweeping diagonally over b still runs into it
    EXPECT_TRUE(r.collision) << r.reason;
    ASSERT_TRUE(w.grasp(a, cv::Vec3d(-1, 0, 0)).ok);  // from the free side
    // lifting towards b collides; lifting away does not
    r = w.lift(cv::Vec3d(1, 0, 0));
    EXPECT_TRUE(r.collision);
    EXPECT_EQ(-1, w.holding());  // released
    EXPECT_EQ(a, solid(w, "a").centre);
    ASSERT_TRUE(w.grasp(a, up).ok);
    EXPECT_TRUE(w.lift(up).ok);
}

TEST(Arm_World, lifting_an_object_that_carries_another_collides) {
    ArmWorld w = worldOf(
        "  - { name: board, shape: box, size: [0.1, 0.07, 0.015], colour: [40, 100, 160] }\n"
        "  - { name: apple, shape: sphere, size: [0.03, 0, 0], x: 0.05, on: board, colour: [40, 40, 200] }\n");
    ASSERT_TRUE(w.grasp(solid(w, "board").centre, cv::Vec3d(-0.7, 0, 0.7)).ok);
    const PrimitiveResult r = w.lift(up);
    EXPECT_TRUE(r.collision);
    EXPECT_PRED2(contains, r.reason, "apple");
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "apple", "board"));
}

TEST(Arm_World, a_slipping_grasp_leaves_the_object_where_it_was) {
    ArmWorld w = worldOf(
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.15, colour: [40, 40, 200] }\n"
        "  - { name: box, shape: box, size: [0.05, 0.05, 0.03], x: 0.1, colour: [40, 200, 220] }\n");
    const cv::Vec3d ball = solid(w, "ball").centre;
    w.slipNextGrasp();
    EXPECT_TRUE(w.grasp(ball, up).ok);  // the arm is not told
    EXPECT_TRUE(w.lift(up).ok);
    EXPECT_TRUE(w.move(solid(w, "box").centre, 0.2).ok);
    EXPECT_TRUE(w.place(solid(w, "box").centre).ok);
    EXPECT_EQ(ball, solid(w, "ball").centre);
    EXPECT_FALSE(w.lift(up).ok);  // a later primitive on an empty gripper is an error again
}

TEST(Arm_World, a_dropped_object_falls_onto_what_is_below) {
    ArmWorld w = worldOf(
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.15, colour: [40, 40, 200] }\n"
        "  - { name: box, shape: box, size: [0.05, 0.05, 0.03], x: 0.15, colour: [40, 200, 220] }\n");
    ASSERT_TRUE(w.grasp(solid(w, "ball").centre, up).ok);
    ASSERT_TRUE(w.lift(up).ok);
    ASSERT_TRUE(w.move(cv::Vec3d(0, 0.05, 0.15), 0.15).ok);  // half way
    w.dropHeld();
    EXPECT_EQ(-1, w.holding());
    EXPECT_NEAR(0.0, solid(w, "ball").zRange()[0], 1e-9);
    EXPECT_NEAR(0.05, solid(w, "ball").centre[1], 1e-9);
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "ball", "table"));
}

TEST(Arm_World, a_displaced_object_takes_what_rests_or_hangs_on_it_along) {
    // a board with an apple on it (and a ball beside it on the table), a holder with a knife hanging on its side
    ArmWorld w = worldOf(
        "  - { name: apple, shape: sphere, size: [0.03, 0, 0], x: 0.0, y: 0.0, on: board, colour: [40, 40, 200] }\n"
        "  - { name: board, shape: box, size: [0.08, 0.06, 0.02], x: 0.0, y: 0.0, colour: [40, 100, 160] }\n"
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: 0.11, y: 0.0, colour: [200, 40, 40] }\n"
        "  - { name: holder, shape: box, size: [0.03, 0.03, 0.05], x: 0.22, y: 0.12, colour: [120, 60, 40] }\n"
        "  - { name: knife, shape: box, size: [0.012, 0.004, 0.06], x: 0.22, y: 0.086, bottom: 0.05, "
        "colour: [40, 200, 230] }\n");
    const cv::Vec3d apple = solid(w, "apple").centre, ball = solid(w, "ball").centre;
    w.displace(w.require("board"), cv::Vec2d(-0.2, -0.1));
    // the board rests on the table at the new place, the apple on it at the same place on the board
    EXPECT_NEAR(-0.2, solid(w, "board").centre[0], 1e-9);
    EXPECT_NEAR(-0.1, solid(w, "board").centre[1], 1e-9);
    EXPECT_NEAR(0.0, solid(w, "board").zRange()[0], 1e-9);
    EXPECT_LT(cv::norm(solid(w, "apple").centre - (apple + cv::Vec3d(-0.2, -0.1, 0))), 1e-9);
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "apple", "board"));
    EXPECT_LT(cv::norm(solid(w, "ball").centre - ball), 1e-12);  // beside it, on the table: stays
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "ball", "board"));

    const cv::Vec3d knife = solid(w, "knife").centre;
    w.displace(w.require("holder"), cv::Vec2d(0.3, -0.2));
    EXPECT_LT(cv::norm(solid(w, "knife").centre - (knife + cv::Vec3d(0.08, -0.32, 0))), 1e-9);
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "knife", "holder"));
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "knife", "table"));
}

TEST(Arm_World, cutting_creates_a_touching_piece_on_the_same_support) {
    ArmWorld w = worldOf(
        "  - { name: cucumber, shape: box, size: [0.06, 0.02, 0.02], on: board, colour: [60, 140, 30], "
        "piece_colour: [90, 230, 160], properties: [food] }\n"
        "  - { name: board, shape: box, size: [0.1, 0.08, 0.015], colour: [40, 100, 160] }\n"
        "  - { name: knife, shape: box, size: [0.004, 0.012, 0.06], x: 0.25, colour: [40, 200, 230] }\n");
    const cv::Vec3d knife = solid(w, "knife").centre;
    const PrimitiveResult r = w.cut(solid(w, "cucumber").centre, knife, up);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_GE(w.scene().find("cucumber_piece"), 0);
    const cv::secperc::Primitive& main = solid(w, "cucumber");
    const cv::secperc::Primitive& piece = solid(w, "cucumber_piece");
    EXPECT_NEAR(0.03, main.size[0], 1e-12);
    EXPECT_NEAR(0.03, piece.size[0], 1e-12);
    EXPECT_NEAR(-0.03, main.centre[0], 1e-12);
    EXPECT_NEAR(0.03, piece.centre[0], 1e-12);
    EXPECT_NEAR(main.zRange()[0], piece.zRange()[0], 1e-12);
    EXPECT_EQ(cv::Vec3b(90, 230, 160), piece.colour);
    EXPECT_EQ(knife, solid(w, "knife").centre);  // put back
    EXPECT_EQ(w.scene().hand(), (int)w.scene().objects.size() - 1);
    const cv::sec::Scene s = w.trueSecScene();
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "cucumber", "cucumber_piece"));
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "cucumber_piece", "board"));
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "cucumber_piece", "table"));
    EXPECT_TRUE(s.objects[s.find("cucumber_piece")].hasProperty("food"));
}

TEST(Arm_World, pouring_makes_the_hidden_load_appear_on_the_container) {
    ArmWorld w = worldOf(
        "  - { name: bowl, shape: cylinder, size: [0.06, 0, 0.03], colour: [190, 90, 160] }\n"
        "  - { name: bottle, shape: cylinder, size: [0.03, 0, 0.08], x: -0.2, colour: [160, 160, 40] }\n"
        "  - { name: sauce, shape: cylinder, size: [0.035, 0, 0.01], hidden: true, colour: [20, 90, 140] }\n");
    EXPECT_EQ(cv::sec::REL_ABSENT, relation(w, "sauce", "bowl"));
    const cv::Vec3d bottle = solid(w, "bottle").centre;
    const PrimitiveResult r = w.pour(bottle, solid(w, "bowl").centre, up);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "sauce", "bowl"));
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "sauce", "table"));
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "sauce", "bottle"));
    EXPECT_NEAR(0.06, solid(w, "sauce").zRange()[0], 1e-9);
    EXPECT_EQ(bottle, solid(w, "bottle").centre);
}

TEST(Arm_World, bad_commands_fail_with_a_reason_or_throw) {
    ArmWorld w = worldOf("  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.15, colour: [40, 40, 200] }\n");
    PrimitiveResult r = w.grasp(cv::Vec3d(0.3, 0.3, 0.03), up);
    EXPECT_FALSE(r.ok);
    EXPECT_PRED2(contains, r.reason, "no object at");
    EXPECT_FALSE(w.place(cv::Vec3d(0, 0, 0)).ok);
    EXPECT_PRED2(contains, cvErrorMessage([&] { w.grasp(solid(w, "ball").centre, cv::Vec3d(0, 0, 0)); }), "approach");
    EXPECT_PRED2(contains, cvErrorMessage([&] { w.require("cup"); }), "unknown object 'cup'");
    ASSERT_TRUE(w.grasp(solid(w, "ball").centre, up).ok);
    ASSERT_TRUE(w.lift(up).ok);
    r = w.place(cv::Vec3d(2.0, 0, 0));  // off the table
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(w.require("ball"), w.holding());
}

/** What a perfect camera would give the arm: every object's whole surface as its points (the table's none, as the
    perceiver leaves them out), the true relations. */
Perception perfectPerception(const ArmWorld& w) {
    Perception p;
    p.scene = w.trueSecScene();
    for (int i = 0; i < p.scene.size(); ++i) {
        PerceivedObject o;
        o.seen = true;
        const cv::secperc::Primitive& s = w.scene().objects[i].solid;
        if (i > 0)
            for (const cv::Vec3d& q : s.surfaceSamples(3000)) o.points.push_back(cv::Vec3f(q));
        o.centroid = s.centre;
        o.top = cv::Vec3d(s.centre[0], s.centre[1], s.zRange()[1]);
        o.radius = footprintRadius(s);
        p.objects.push_back(o);
    }
    return p;
}

/** Grasps @p name from above and lifts it by approachReach; the MOVE to @p spot on the table planned from @p seen. */
PrimitiveCommand graspFromAboveAndPlan(ArmWorld& w, const std::string& name, const cv::Vec3d& spot,
                                       const Perception& seen) {
    const cv::Vec3d c = solid(w, name).centre;
    EXPECT_TRUE(w.grasp(c, up).ok);
    EXPECT_TRUE(w.lift(up).ok);
    return transportCommand(seen, w.require(name), up, spot, "table", ExecutorParams());
}

TEST(Arm_World, a_transfer_too_low_runs_into_a_tall_object_the_planned_one_clears_it) {
    // a ball (r 3 cm) left of a tower 24 cm tall, to be put down right of it
    const std::string objects =
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.2, colour: [40, 40, 200] }\n"
        "  - { name: tower, shape: box, size: [0.03, 0.03, 0.12], x: 0.0, colour: [40, 200, 220] }\n";
    ArmWorld w = worldOf(objects);
    const cv::Vec3d spot(0.2, 0, 0);
    const PrimitiveCommand move = graspFromAboveAndPlan(w, "ball", spot, perfectPerception(worldOf(objects)));
    // lifted 15 cm, the ball's centre is at 0.18, its bottom at 0.15: at that height the transfer hits the tower
    ArmWorld low = w;
    PrimitiveResult r = low.move(move.target, 0.18);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.collision);
    EXPECT_PRED2(contains, r.reason, "collides with tower");
    EXPECT_EQ(-1, low.holding());  // it fell where the arm stopped, before the tower, onto the table
    EXPECT_NEAR(0.0, solid(low, "ball").zRange()[0], 1e-9);
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(low, "ball", "tower"));
    // 1 cm under the tower's top it still collides; the bottom 5 mm above it is free
    EXPECT_TRUE(ArmWorld(w).move(move.target, 0.24 + 0.03 - 0.01).collision);
    EXPECT_TRUE(ArmWorld(w).move(move.target, 0.24 + 0.03 + 0.005).ok);
    // the plan: the tower's top + margin + the ball's extent below its centre; the descent ends with the bottom
    // the margin above the table
    const double margin = ExecutorParams().transportMargin;
    EXPECT_NEAR(0.24 + margin + 0.03, move.at[2], 1e-3);
    EXPECT_NEAR(margin + 0.03, move.target[2], 1e-3);
    r = w.move(move.target, move.at[2]);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_NEAR(margin + 0.03, solid(w, "ball").centre[2], 1e-3);
    r = w.place(spot);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_NEAR(0.2, solid(w, "ball").centre[0], 1e-9);
    EXPECT_EQ(cv::sec::REL_TOUCHING, relation(w, "ball", "table"));
}

TEST(Arm_World, a_carried_tall_object_clears_a_box_by_its_own_extent_below_the_gripper) {
    // a bottle 20 cm tall grasped at its top, carried over a box 30 cm tall: a height that keeps only the gripper
    // (at the bottle's top) the margin above the box is below the lifted one, and the bottle hangs 20 cm below it
    const std::string objects =
        "  - { name: bottle, shape: cylinder, size: [0.03, 0, 0.1], x: -0.2, colour: [160, 160, 40] }\n"
        "  - { name: box, shape: box, size: [0.05, 0.05, 0.15], x: 0.0, colour: [40, 200, 220] }\n";
    ArmWorld w = worldOf(objects);
    const cv::Vec3d spot(0.2, 0.05, 0);
    const PrimitiveCommand move = graspFromAboveAndPlan(w, "bottle", spot, perfectPerception(worldOf(objects)));
    const double margin = ExecutorParams().transportMargin;
    EXPECT_NEAR(0.3 + margin + 0.1, move.at[2], 1e-3);  // the box's top + margin + the bottle's half height
    EXPECT_NEAR(margin + 0.1, move.target[2], 1e-3);
    // the gripper-only height (0.3 + margin - 0.1) is under the lifted centre (0.25): carried at 0.25 it collides
    const PrimitiveResult r = ArmWorld(w).move(move.target, std::max(0.3 + margin - 0.1, 0.1 + 0.15));
    EXPECT_TRUE(r.collision);
    EXPECT_PRED2(contains, r.reason, "collides with box");
    ASSERT_TRUE(w.move(move.target, move.at[2]).ok);
    ASSERT_TRUE(w.place(spot).ok);
    EXPECT_NEAR(0.0, solid(w, "bottle").zRange()[0], 1e-9);
    EXPECT_EQ(cv::sec::REL_NOT_TOUCHING, relation(w, "bottle", "box"));
}

TEST(Arm_World, a_transfer_rises_only_for_what_lies_along_its_way) {
    // the tower 30 cm beside the way: no higher than the lift left the ball
    const std::string objects =
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.2, colour: [40, 40, 200] }\n"
        "  - { name: tower, shape: box, size: [0.03, 0.03, 0.12], x: 0.0, y: 0.3, colour: [40, 200, 220] }\n";
    ArmWorld w = worldOf(objects);
    const PrimitiveCommand move =
        graspFromAboveAndPlan(w, "ball", cv::Vec3d(0.2, 0, 0), perfectPerception(worldOf(objects)));
    EXPECT_NEAR(0.03 + 0.15, move.at[2], 1e-9);
    EXPECT_TRUE(w.move(move.target, move.at[2]).ok);
}

TEST(Arm_World, bad_transports_throw_or_are_refused) {
    const std::string objects =
        "  - { name: ball, shape: sphere, size: [0.03, 0, 0], x: -0.2, colour: [40, 40, 200] }\n";
    ArmWorld w = worldOf(objects);
    const Perception seen = perfectPerception(w);
    ASSERT_TRUE(w.grasp(solid(w, "ball").centre, up).ok);
    ASSERT_TRUE(w.lift(up).ok);
    const cv::Vec3d ball = solid(w, "ball").centre;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_PRED2(contains, cvErrorMessage([&] { w.move(cv::Vec3d(0.1, nan, 0.1), 0.3); }), "target");
    EXPECT_PRED2(contains, cvErrorMessage([&] { w.move(cv::Vec3d(0.1, 0, 0.1), nan); }), "height");
    // out of the workspace: off the table, above the arm's reach, below the table top; nothing moves
    for (const std::pair<cv::Vec3d, double>& bad :
         {std::make_pair(cv::Vec3d(0.9, 0, 0.1), 0.3), std::make_pair(cv::Vec3d(0.1, 0, 0.1), 0.7),
          std::make_pair(cv::Vec3d(0.1, 0, -0.05), 0.3)}) {
        const PrimitiveResult r = w.move(bad.first, bad.second);
        EXPECT_FALSE(r.ok);
        EXPECT_FALSE(r.collision);
        EXPECT_PRED2(contains, r.reason, "leaves the workspace");
        EXPECT_EQ(ball, solid(w, "ball").centre);
        EXPECT_EQ(w.require("ball"), w.holding());
    }
    const ExecutorParams p;
    const cv::Vec3d spot(0.1, 0, 0);
    EXPECT_PRED2(contains, cvErrorMessage([&] { transportCommand(seen, 0, up, spot, "table", p); }), "object");
    EXPECT_PRED2(contains, cvErrorMessage([&] { transportCommand(seen, 2, up, spot, "table", p); }), "object");
    EXPECT_PRED2(contains, cvErrorMessage([&] { transportCommand(seen, 1, 2 * up, spot, "table", p); }), "approach");
    EXPECT_PRED2(contains, cvErrorMessage([&] { transportCommand(seen, 1, up, cv::Vec3d(nan, 0, 0), "table", p); }),
                 "spot");
}

}  // namespace
}  // namespace opencv_test
