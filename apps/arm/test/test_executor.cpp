// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Executor geometry against analytic point sets: the swept check of an approach, the path of a push.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

/** Points on the axis-aligned box face x = @p x, y in [y0, y1], z in [z0, z1], every @p step metres. */
std::vector<cv::Vec3f> faceX(double x, double y0, double y1, double z0, double z1, double step = 0.0015) {
    std::vector<cv::Vec3f> p;
    for (double y = y0; y <= y1 + 1e-9; y += step)
        for (double z = z0; z <= z1 + 1e-9; z += step) p.push_back(cv::Vec3f((float)x, (float)y, (float)z));
    return p;
}

cv::Vec3d centroidOf(const std::vector<cv::Vec3f>& p) {
    cv::Vec3d s(0, 0, 0);
    for (const cv::Vec3f& q : p) s += cv::Vec3d(q);
    return s / (double)p.size();
}

TEST(Arm_Executor, swept_approach_runs_into_a_face_ahead_but_slides_along_one_beside) {
    // a thin tool: its front face x = 0, y in [0, 0.024], z in [0.05, 0.17]; a wall 4 mm in front (x = 0.004)
    // reaching up to z = 0.10, and nothing else. Moving +x runs into the wall; moving +z slides up beside it
    // (every wall point stays 4 mm across the tool's paths), -x goes away from it.
    const std::vector<cv::Vec3f> tool = faceX(0, 0, 0.024, 0.05, 0.17);
    const std::vector<cv::Vec3f> wall = faceX(0.004, -0.03, 0.054, 0.0, 0.10);
    const cv::Vec3d c = centroidOf(tool);
    const int into = sweptHits(tool, c, wall, cv::Vec3d(1, 0, 0), 0.15, 0.002, 0.02);
    EXPECT_GT(into, 100);
    EXPECT_EQ(0, sweptHits(tool, c, wall, cv::Vec3d(0, 0, 1), 0.15, 0.002, 0.02));
    EXPECT_EQ(0, sweptHits(tool, c, wall, cv::Vec3d(-1, 0, 0), 0.15, 0.002, 0.02));
    // the gripper capsule leads the tool: a point 1.5 cm beside the axis, 5 cm above the tool's top, is hit going
    // up, not by a gripper of radius 1 cm
    const std::vector<cv::Vec3f> above{cv::Vec3f((float)c[0] + 0.015f, (float)c[1], 0.22f)};
    EXPECT_EQ(1, sweptHits(tool, c, above, cv::Vec3d(0, 0, 1), 0.15, 0.002, 0.02));
    EXPECT_EQ(0, sweptHits(tool, c, above, cv::Vec3d(0, 0, 1), 0.15, 0.002, 0.01));
    // reach: a wall 20 cm away is not reached by a 15 cm sweep
    const std::vector<cv::Vec3f> far = faceX(0.2, -0.03, 0.054, 0.0, 0.2);
    EXPECT_EQ(0, sweptHits(tool, c, far, cv::Vec3d(1, 0, 0), 0.15, 0.002, 0.0));
    EXPECT_GT(sweptHits(tool, c, far, cv::Vec3d(1, 0, 0), 0.25, 0.002, 0.0), 100);
    EXPECT_THROW(sweptHits(tool, c, wall, cv::Vec3d(2, 0, 0), 0.15, 0.002, 0.02), cv::Exception);
    EXPECT_THROW(sweptHits(tool, c, wall, cv::Vec3d(1, 0, 0), 0.15, 0.0, 0.02), cv::Exception);
    EXPECT_THROW(sweptHits(tool, c, wall, cv::Vec3d(1, 0, 0), -1, 0.002, 0.02), cv::Exception);
}

PerceivedObject disc(double x, double y, double r) {
    PerceivedObject o;
    for (int k = 0; k < 72; ++k) {
        const double a = k * CV_PI / 36;
        o.points.push_back(cv::Vec3f((float)(x + r * std::cos(a)), (float)(y + r * std::sin(a)), 0.03f));
    }
    o.centroid = cv::Vec3d(x, y, 0.03);
    o.radius = r;
    o.seen = true;
    return o;
}

TEST(Arm_Executor, push_path_meets_the_first_object_ahead_of_the_footprint) {
    // pushed disc r = 3 cm at the origin; target disc r = 3 cm at x = 0.2; a third one at (0.1, 0.055)
    Perception p;
    p.objects = {PerceivedObject(), disc(0, 0, 0.03), disc(0.2, 0, 0.03), disc(0.1, 0.055, 0.03)};
    p.objects[0].seen = true;
    int first = 0;
    // bare footprint: the third disc's nearest point (0.1, 0.025) lies 2.5 cm across: inside r = 3 cm; the discs
    // meet when their centres are 6 cm apart, after 0.1 - sqrt(0.06^2 - 0.055^2) = 7.60 cm (72 samples: 2 mm)
    EXPECT_NEAR(0.1 - std::sqrt(0.06 * 0.06 - 0.055 * 0.055), pushPathGap(p, 1, cv::Vec3d(1, 0, 0), 0, &first), 2e-3);
    EXPECT_EQ(3, first);
    p.objects[3] = disc(0.1, 0.07, 0.03);  // now 4 cm across: outside the bare footprint, inside one widened 2 cm
    EXPECT_NEAR(0.2 - 0.03 - 0.03, pushPathGap(p, 1, cv::Vec3d(1, 0, 0), 0, &first), 1e-6);
    EXPECT_EQ(2, first);
    pushPathGap(p, 1, cv::Vec3d(1, 0, 0), 0.02, &first);
    EXPECT_EQ(3, first);
    EXPECT_TRUE(std::isinf(pushPathGap(p, 1, cv::Vec3d(-1, 0, 0), 0, &first)));  // nothing behind
    EXPECT_EQ(-1, first);
    EXPECT_THROW(pushPathGap(p, 1, cv::Vec3d(0, 0, 1), 0, &first), cv::Exception);
    EXPECT_THROW(pushPathGap(p, 7, cv::Vec3d(1, 0, 0), 0, &first), cv::Exception);
    EXPECT_THROW(pushPathGap(p, 1, cv::Vec3d(1, 0, 0), -0.01, &first), cv::Exception);
}

/** Points of the rectangle @p origin + a @p e1 + b @p e2, a in [0, @p n1], b in [0, @p n2] metres, every 1.5 mm. */
std::vector<cv::Vec3f> patch(const cv::Vec3d& origin, const cv::Vec3d& e1, double n1, const cv::Vec3d& e2, double n2) {
    std::vector<cv::Vec3f> p;
    for (double a = 0; a <= n1 + 1e-9; a += 0.0015)
        for (double b = 0; b <= n2 + 1e-9; b += 0.0015) p.push_back(cv::Vec3f(origin + a * e1 + b * e2));
    return p;
}

/** Is one of @p cones the solid contact's: faceConeDeg around +x (into the holder)? */
bool hasConeIntoX(const std::vector<cv::secperc::DirectionCone>& cones, double halfAngleDeg) {
    for (const cv::secperc::DirectionCone& c : cones)
        if (c.axis[0] > 0.95 && std::abs(c.halfAngle * 180 / CV_PI - halfAngleDeg) < 1e-6) return true;
    return false;
}

TEST(Arm_Executor, a_side_contact_forbids_the_way_into_the_touched_solid) {
    // camera at -x. A holder box x in [0.008, 0.068], y in [-0.018, 0.042], z in [0, 0.10]: its top seen and its
    // front face x = 0.008 only beside a knife (y outside [-0.004, 0.028]): the face behind the knife is hidden.
    // The knife's front face x = 0, y in [0, 0.024]: its upper part (z 0.11-0.17) has its colour, the lower
    // part (z 0.05-0.105) is a segment of no model's colour, part of the knife (as in scenario 4 seed 415).
    const cv::Vec3d X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
    PerceivedObject holder, knife, lower;
    holder.points = patch(cv::Vec3d(0.008, -0.018, 0.10), X, 0.06, Y, 0.06);
    for (double y0 : {-0.018, 0.028}) {
        const std::vector<cv::Vec3f> side = patch(cv::Vec3d(0.008, y0, 0), Y, 0.014, Z, 0.10);
        holder.points.insert(holder.points.end(), side.begin(), side.end());
    }
    knife.points = patch(cv::Vec3d(0, 0, 0.11), Y, 0.024, Z, 0.06);
    lower.points = patch(cv::Vec3d(0, 0, 0.05), Y, 0.024, Z, 0.055);
    for (PerceivedObject* o : {&holder, &knife, &lower}) {
        o->seen = true;
        o->centroid = centroidOf(o->points);
    }
    lower.partOf = 2;
    Perception p;
    p.objects = {PerceivedObject(), holder, knife};
    p.objects[0].seen = true;
    p.unmatched = {lower};
    p.scene.objects.resize(3);
    const cv::Vec3d camera(-1, 0.012, 0.6);
    ExecutorParams params;
    params.faceContacts = false;  // the solid's cone alone (secperc's own contact cone stays)
    params.sweptCheck = false;
    std::vector<cv::secperc::DirectionCone> forbidden;
    double half = 0;
    const cv::Vec3d d = approachDirection(2, p, camera, params, &half, nullptr, nullptr, {}, &forbidden);
    EXPECT_TRUE(hasConeIntoX(forbidden, params.faceConeDeg));
    ASSERT_GT(half, 0.0);
    EXPECT_LT(d[0], -std::sin(5 * CV_PI / 180)) << d;  // away from the holder, not along or into it
    // without the rule, or without the knife's lower part moving along (then nothing touches), no such cone
    ExecutorParams off = params;
    off.solidContacts = false;
    approachDirection(2, p, camera, off, &half, nullptr, nullptr, {}, &forbidden);
    EXPECT_FALSE(hasConeIntoX(forbidden, params.faceConeDeg));
    off = params;
    off.partsMoveAlong = false;
    approachDirection(2, p, camera, off, &half, nullptr, nullptr, {}, &forbidden);
    EXPECT_FALSE(hasConeIntoX(forbidden, params.faceConeDeg));
    // ... unless the believed scene has the knife touching the holder: the contact hidden in this look is kept
    // (ExecutorParams::believedContacts, scenario 4 seed 635); an id the reasoning has no obstacle for changes nothing
    approachDirection(2, p, camera, off, &half, nullptr, nullptr, {}, &forbidden, {1});
    EXPECT_TRUE(hasConeIntoX(forbidden, params.faceConeDeg));
    approachDirection(2, p, camera, off, &half, nullptr, nullptr, {}, &forbidden, {7});
    EXPECT_FALSE(hasConeIntoX(forbidden, params.faceConeDeg));
    off.believedContacts = false;
    approachDirection(2, p, camera, off, &half, nullptr, nullptr, {}, &forbidden, {1});
    EXPECT_FALSE(hasConeIntoX(forbidden, params.faceConeDeg));
    // resting on the holder's top (the contact over its footprint) is no side contact
    p.objects[2].points = patch(cv::Vec3d(0.02, 0, 0.1015), X, 0.024, Y, 0.024);
    p.objects[2].centroid = centroidOf(p.objects[2].points);
    p.unmatched.clear();
    approachDirection(2, p, camera, params, &half, nullptr, nullptr, {}, &forbidden);
    EXPECT_FALSE(hasConeIntoX(forbidden, params.faceConeDeg));
    EXPECT_THROW(approachDirection(0, p, camera, params, &half, nullptr, nullptr), cv::Exception);
    EXPECT_THROW(approachDirection(3, p, camera, params, &half, nullptr, nullptr), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
