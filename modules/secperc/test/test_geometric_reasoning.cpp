// Geometric reasoning: the Fig. 3.8 two-box example in thesis mode, the improved mode against the swept
// collision ground truth, the direction set's geometry and bad inputs.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

/** World-frame points of every object of a rendered view (from the renderer's labels). */
std::vector<std::vector<cv::Vec3f>> objectPoints(const TabletopScene& s, const RenderView& view, uint64 seed) {
    return worldPointsByLabel(renderFrame(s.primitives(), view, DepthNoise(), seed), view, (int)s.objects.size());
}

TEST(Secperc_DirectionSet, support_forbids_the_lower_half_sphere) {
    DirectionSet s;
    EXPECT_TRUE(s.isFree(cv::Vec3d(0, 0, -1)));
    EXPECT_NEAR(s.freeSolidAngle(), 4 * CV_PI, 1e-9);
    s.addSupport(cv::Vec3d(0, 0, -2));
    EXPECT_FALSE(s.isFree(cv::Vec3d(0.1, 0, -1)));
    EXPECT_TRUE(s.isFree(cv::Vec3d(0.1, 0, 1)));
    EXPECT_NEAR(s.freeSolidAngle(20000), 2 * CV_PI, 0.01);
    double half = 0;
    cv::Vec3d c = s.largestFreeCone(&half, 20000);
    EXPECT_GT(c[2], 0.999);
    EXPECT_NEAR(half, CV_PI / 2, 0.02);
}

TEST(Secperc_GeometricReasoning, fig_3_8_two_boxes_thesis_mode) {
    TabletopScene s = makeTabletopScene("two_boxes");  // green at x = -0.05, blue at x = +0.05, 4 cm gap
    RenderView view = RenderView::lookAt(cv::Vec3d(0, -0.8, 0.6), cv::Vec3d(0, 0, 0.03));
    std::vector<std::vector<cv::Vec3f>> pts = objectPoints(s, view, 3);
    ReasoningParams p;
    p.mode = REASON_THESIS;
    p.viewpoint = view.position;
    DirectionSet set = reasonDirections(pts[s.find("green_cube")], pts[s.find("blue_cube")], p);
    ASSERT_FALSE(set.forbidden.empty());
    EXPECT_LE((int)set.forbidden.size(), 8);
    for (const DirectionCone& c : set.forbidden) EXPECT_NEAR(c.halfAngle, CV_PI / 2, 1e-12);  // half-spheres
    EXPECT_FALSE(set.isFree(cv::Vec3d(1, 0, 0)));                                             // towards the blue cube
    EXPECT_LE(set.largestFreeCone()[0], 0.0);  // the approach direction does not point at it
}

TEST(Secperc_GeometricReasoning, improved_mode_calls_no_colliding_direction_free) {
    std::vector<cv::Vec3d> dirs = sphereDirections(1500);
    for (const char* name : {"two_boxes", "side_by_side", "stacked"}) {
        SCOPED_TRACE(name);
        TabletopScene s = makeTabletopScene(name);
        RenderView view = RenderView::lookAt(cv::Vec3d(0.1, -0.8, 0.6), cv::Vec3d(0, 0, 0.03));
        std::vector<std::vector<cv::Vec3f>> pts = objectPoints(s, view, 4);
        int a = 2, b = 1;  // the second object against the first (the top box against the bottom one)
        ReasoningParams params;
        params.viewpoint = view.position;
        DirectionSet set = reasonDirections(pts[a], pts[b], params);
        std::vector<bool> truth = sweptFreeDirections(s.objects[a].solid, s.objects[b].solid, dirs, 0.3);
        int calledFree = 0, wrong = 0;
        for (size_t i = 0; i < dirs.size(); ++i)
            if (set.isFree(dirs[i])) {
                ++calledFree;
                wrong += !truth[i];
            }
        EXPECT_GT(calledFree, 0);
        EXPECT_EQ(wrong, 0) << "of " << calledFree << " free";
        cv::Vec3d centre = set.largestFreeCone();
        std::vector<bool> centreFree = sweptFreeDirections(s.objects[a].solid, s.objects[b].solid, {centre}, 0.3);
        EXPECT_TRUE(centreFree[0]);
    }
}

TEST(Secperc_GeometricReasoning, swept_ground_truth_of_two_separated_cubes) {
    TabletopScene s = makeTabletopScene("two_boxes");
    const Primitive& green = s.objects[s.find("green_cube")].solid;
    const Primitive& blue = s.objects[s.find("blue_cube")].solid;
    std::vector<bool> f = sweptFreeDirections(
        green, blue,
        {cv::Vec3d(1, 0, 0), cv::Vec3d(-1, 0, 0), cv::Vec3d(0, 0, 1), cv::Vec3d(1, 0, 0.2), cv::Vec3d(1, 0, 2)}, 0.3);
    EXPECT_FALSE(f[0]);  // straight into the blue cube
    EXPECT_TRUE(f[1]);
    EXPECT_TRUE(f[2]);
    EXPECT_FALSE(f[3]);  // 11 degrees up still hits (the cube is 6 cm high, 4 cm away)
    EXPECT_TRUE(f[4]);   // 63 degrees up the bottom edge passes over it (56.3 degrees needed)
}

/** Surface samples of @p p as float points. */
std::vector<cv::Vec3f> samplesOf(const Primitive& p, int count) {
    std::vector<cv::Vec3f> out;
    for (const cv::Vec3d& q : p.surfaceSamples(count)) out.push_back(cv::Vec3f(q));
    return out;
}

TEST(Secperc_GeometricReasoning, touching_pair_forbids_the_half_sphere_into_the_touching_face) {
    // a knife (12 cm tall, from z = 5 cm) hanging in front of its holder (10 cm tall), touching the holder's
    // y = 0 face: the knife's upper half sticks out above the holder, so the touching voxels lie low on the knife
    Primitive knife, holder;
    knife.size = cv::Vec3d(0.012, 0.004, 0.06);
    knife.centre = cv::Vec3d(0, -0.004, 0.11);
    holder.size = cv::Vec3d(0.03, 0.03, 0.05);
    holder.centre = cv::Vec3d(0, 0.03, 0.05);
    ReasoningParams params;
    params.hiddenDepth = 0;  // complete surfaces
    const DirectionSet set = reasonDirections(samplesOf(knife, 3000), samplesOf(holder, 3000), params);
    int halfSpheres = 0;
    for (const DirectionCone& c : set.forbidden) {
        if (c.halfAngle < CV_PI / 2) continue;
        if (c.axis.dot(cv::Vec3d(0, 0, -1)) > 0.5) continue;  // the holder's top is below the upper half: "down"
        ++halfSpheres;
        // the touching face's normal, within the 6 mm voxels' tilt
        EXPECT_GT(c.axis.dot(cv::Vec3d(0, 1, 0)), std::cos(5 * CV_PI / 180)) << c.axis;
    }
    EXPECT_EQ(1, halfSpheres);
    // a lift that leans into the face by 6 degrees collides (the face is 10 cm high); leaning away 30 degrees is free
    EXPECT_FALSE(set.isFree(cv::Vec3d(0, std::sin(6 * CV_PI / 180), std::cos(6 * CV_PI / 180))));
    EXPECT_FALSE(set.isFree(cv::Vec3d(0.3, 0.1, 1)));
    EXPECT_TRUE(set.isFree(cv::Vec3d(0, -std::sin(30 * CV_PI / 180), std::cos(30 * CV_PI / 180))));
}

TEST(Secperc_GeometricReasoning, rejects_bad_input) {
    std::vector<cv::Vec3f> one{cv::Vec3f(0, 0, 1)};
    float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(cvErrorMessage([&] { reasonDirections({}, one); }).find("a is empty"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { reasonDirections(one, {cv::Vec3f(nan, nan, nan)}); }).find("b has no finite"),
              std::string::npos);
    ReasoningParams p;
    p.voxel = 0;
    EXPECT_NE(cvErrorMessage([&] { reasonDirections(one, one, p); }).find("params.voxel"), std::string::npos);
}

}  // namespace
}  // namespace opencv_test
