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

}  // namespace
}  // namespace opencv_test
