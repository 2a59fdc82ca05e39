// The hand's capsule fitted to its seen half, against the analytic capsule; the hidden contact it recovers.
#include "test_precomp.hpp"
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

/** The surface points of a capsule (axis @p c +- @p half * @p axis, radius @p r) that face the camera at the
    origin (for a convex solid exactly the visible ones), with uniform noise of +- @p noise metres. */
std::vector<cv::Vec3f> seenCapsule(const cv::Vec3d& c, const cv::Vec3d& axis, double half, double r, double noise) {
    const cv::Vec3d u = cv::normalize(axis.cross(cv::Vec3d(1, 0, 0))), v = axis.cross(u);
    cv::RNG rng(7);
    std::vector<cv::Vec3f> pts;
    for (double t = -half; t <= half; t += 0.002)
        for (int k = 0; k < 180; ++k) {
            const double a = k * CV_PI / 90;
            const cv::Vec3d n = std::cos(a) * u + std::sin(a) * v, p = c + t * axis + r * n;
            if (n.dot(p) >= 0) continue;  // faces away from the camera
            cv::Vec3d jitter = rv::uniformVec3(rng, -noise, noise);
            pts.push_back(cv::Vec3f(p + jitter));
        }
    return pts;
}

TEST(Secperc_HandModel, capsule_fit_recovers_the_axis_from_the_seen_half) {
    const cv::Vec3d centre(0.05, -0.03, 1.1), axis = cv::normalize(cv::Vec3d(0.1, 0.9, -0.4));
    const double half = 0.05, r = 0.02;
    Capsule cap = fitCapsule(seenCapsule(centre, axis, half, r, 0.001), r);
    // the seen points hold no caps: the fitted axis is shorter by the radius at each end
    const cv::Vec3d endA = centre - (half - r) * axis, endB = centre + (half - r) * axis;
    const bool flipped = cv::norm(cap.a - endA) > cv::norm(cap.a - endB);
    EXPECT_LT(cv::norm((flipped ? cap.b : cap.a) - endA), 0.003);
    EXPECT_LT(cv::norm((flipped ? cap.a : cap.b) - endB), 0.003);
    EXPECT_DOUBLE_EQ(cap.radius, r);
    // a point 1 cm behind the capsule (on the side the camera does not see) is 1 cm from its surface
    const cv::Vec3d back = cv::normalize(centre - centre.dot(axis) * axis);  // away from the camera, across
    EXPECT_NEAR(cap.distance(centre + (r + 0.01) * back), 0.01, 0.002);
    EXPECT_NEAR(cap.distance(centre), -r, 0.002);
}

TEST(Secperc_HandModel, capsule_distance_is_the_closed_form) {
    Capsule cap;
    cap.a = cv::Vec3d(0, 0, 0);
    cap.b = cv::Vec3d(0, 0, 1);
    cap.radius = 0.1;
    EXPECT_NEAR(cap.distance(cv::Vec3d(0.5, 0, 0.5)), 0.4, 1e-12);  // beside the segment
    EXPECT_NEAR(cap.distance(cv::Vec3d(0, 0, 1.3)), 0.2, 1e-12);    // beyond an end: the cap
    EXPECT_NEAR(cap.distance(cv::Vec3d(0, 0.05, 0.2)), -0.05, 1e-12);
}

TEST(Secperc_HandModel, rejects_bad_input) {
    std::vector<cv::Vec3f> few(5, cv::Vec3f(0, 0, 1));
    EXPECT_TRUE(throwsCvErrorNaming([&] { fitCapsule(few, 0.02); }, "points has 5 points"));
    std::vector<cv::Vec3f> pts = seenCapsule(cv::Vec3d(0, 0, 1), cv::Vec3d(0, 1, 0), 0.05, 0.02, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { fitCapsule(pts, 0); }, "radius"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { fitCapsule(pts, std::numeric_limits<double>::quiet_NaN()); }, "radius"));
    pts[3][1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(throwsCvErrorNaming([&] { fitCapsule(pts, 0.02); }, "non-finite"));
}

}  // namespace
}  // namespace opencv_test
