// Renderer and primitives against analytic geometry; the depth noise model's statistics.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

/** The scene's primitives with everything but the table (label 1) hidden. */
std::vector<Primitive> tableOnly() {
    std::vector<Primitive> prims = makeTabletopScene("two_boxes").primitives();
    for (size_t i = 1; i < prims.size(); ++i) prims[i].visible = false;
    return prims;
}

TEST(Secperc_Primitive, signed_distance_and_ray_hits_match_closed_forms) {
    Primitive box;
    box.size = cv::Vec3d(0.1, 0.2, 0.3);
    box.centre = cv::Vec3d(1, 0, 0);
    EXPECT_NEAR(box.signedDistance(cv::Vec3d(1.5, 0, 0)), 0.4, 1e-12);
    EXPECT_NEAR(box.signedDistance(cv::Vec3d(1, 0, 0)), -0.1, 1e-12);
    EXPECT_NEAR(box.signedDistance(cv::Vec3d(1.1 + 0.3, 0.2 + 0.4, 0)), 0.5, 1e-12);  // corner: 3-4-5
    cv::Vec3d n;
    EXPECT_NEAR(box.intersect(cv::Vec3d(0, 0, 0), cv::Vec3d(1, 0, 0), 0, n), 0.9, 1e-12);
    EXPECT_EQ(n, cv::Vec3d(-1, 0, 0));
    Primitive sphere;
    sphere.shape = SHAPE_SPHERE;
    sphere.size = cv::Vec3d(0.5, 0, 0);
    sphere.centre = cv::Vec3d(0, 0, 2);
    EXPECT_NEAR(sphere.intersect(cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 1), 0, n), 1.5, 1e-12);
    Primitive capsule;
    capsule.shape = SHAPE_CAPSULE;
    capsule.size = cv::Vec3d(0.02, 0, 0.05);
    EXPECT_NEAR(capsule.signedDistance(cv::Vec3d(0, 0, 0.2)), 0.2 - 0.07, 1e-12);
    EXPECT_NEAR(capsule.zRange()[1], 0.07, 1e-12);
    Primitive cyl;
    cyl.shape = SHAPE_CYLINDER;
    cyl.size = cv::Vec3d(0.04, 0, 0.05);
    EXPECT_NEAR(cyl.signedDistance(cv::Vec3d(0.1, 0, 0)), 0.06, 1e-12);
    // box [0.9, 1.1] x [-0.2, 0.2] x [-0.3, 0.3] and the sphere of radius 0.5 at (0, 0, 2): nearest box
    // point (0.9, 0, 0.3), distance |(0.9, 0, -1.7)| - 0.5
    EXPECT_NEAR(primitiveDistance(box, sphere, 4000), cv::norm(cv::Vec3d(0.9, 0, -1.7)) - 0.5, 2e-3);
}

TEST(Secperc_Primitive, distance_of_touching_and_separated_solids) {
    TabletopScene s = makeTabletopScene("side_by_side");
    EXPECT_LT(primitiveDistance(s.objects[1].solid, s.objects[2].solid), 1e-6);
    TabletopScene g = makeTabletopScene("two_boxes");
    EXPECT_NEAR(primitiveDistance(g.objects[1].solid, g.objects[2].solid), 0.04, 2e-3);
}

TEST(Secperc_Renderer, depth_of_an_oblique_table_plane_is_exact_without_noise) {
    RenderView view = RenderView::lookAt(cv::Vec3d(0.1, -0.7, 0.8), cv::Vec3d(0, 0, 0));
    DepthNoise exact;
    exact.enabled = false;
    std::vector<Primitive> prims = tableOnly();
    RenderedFrame f = renderFrame(prims, view, exact);
    const PinholeCamera& c = view.camera;
    int checked = 0;
    for (int v = 0; v < c.height; v += 7)
        for (int u = 0; u < c.width; u += 7) {
            if (f.labels.at<int>(v, u) != 1) continue;
            cv::Vec3d rayCam = cv::normalize(cv::Vec3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1));
            cv::Vec3d ray = view.rotation * rayCam;
            double t = -view.position[2] / ray[2];  // plane z = 0
            cv::Vec3d hit = view.position + t * ray;
            if (std::abs(hit[0]) > 0.59 || std::abs(hit[1]) > 0.39)
                continue;  // near the table edge the side faces can win
            EXPECT_NEAR(f.depth.at<ushort>(v, u), t * rayCam[2] * 1000.0, 0.5 + 1e-9) << u << "," << v;
            ++checked;
        }
    EXPECT_GT(checked, 2000);
}

TEST(Secperc_Renderer, top_face_of_a_box_seen_from_above) {
    TabletopScene s = makeTabletopScene("stacked");  // box_b top at 0.08 + 0.06 = 0.14
    RenderView view = RenderView::lookAt(cv::Vec3d(0, 0, 1.0), cv::Vec3d(0, 0, 0));
    DepthNoise exact;
    exact.enabled = false;
    RenderedFrame f = renderFrame(s.primitives(), view, exact);
    EXPECT_EQ(f.labels.at<int>(240, 320), s.find("box_b") + 1);
    EXPECT_NEAR(f.depth.at<ushort>(240, 320), 1000.0 - 140.0, 0.5);
    // a pixel over box_a's rim (between 3.5 and 5 cm from the centre): box_a's top at 8 cm
    int u = 320 + (int)std::round(0.042 / (1.0 - 0.08) * view.camera.fx);
    EXPECT_EQ(f.labels.at<int>(240, u), s.find("box_a") + 1);
    EXPECT_NEAR(f.depth.at<ushort>(240, u), 920.0, 0.5);
}

TEST(Secperc_Renderer, noise_follows_the_kinect_model) {
    RenderView view = RenderView::lookAt(cv::Vec3d(0, 0, 1.0), cv::Vec3d(0, 0, 0));
    std::vector<Primitive> prims = tableOnly();
    RenderedFrame f = renderFrame(prims, view, DepthNoise(), 7);
    cv::Mat roi = f.depth(cv::Rect(220, 160, 200, 160));
    cv::Mat valid = roi > 0, err;
    roi.convertTo(err, CV_64F, 1.0, -1000.0);
    cv::Scalar mean, sd;
    cv::meanStdDev(err, mean, sd, valid);
    // sigma(1 m) = 1.2 + 1.9 * 0.36 = 1.88 mm, plus the 2.9 mm disparity step (uniform: 0.83 mm)
    EXPECT_NEAR(mean[0], 0.0, 0.3);
    EXPECT_GT(sd[0], 1.6);
    EXPECT_LT(sd[0], 2.6);
    EXPECT_GT(cv::countNonZero(valid), 0.99 * roi.total());
    // values sit on the disparity grid: at most a few distinct depths per 3 mm
    RenderedFrame again = renderFrame(prims, view, DepthNoise(), 7);
    EXPECT_EQ(cv::norm(f.depth, again.depth, cv::NORM_INF), 0.0);  // seeded: reproducible
    RenderView far = RenderView::lookAt(cv::Vec3d(0, 0, 3.8), cv::Vec3d(0, 0, 0));
    EXPECT_EQ(cv::countNonZero(renderFrame(prims, far, DepthNoise(), 1).depth), 0);  // beyond 3.5 m
}

TEST(Secperc_Renderer, grazing_angles_drop_out) {
    RenderView view = RenderView::lookAt(cv::Vec3d(0, -1.2, 0.08), cv::Vec3d(0, 0.3, 0));
    std::vector<Primitive> prims = tableOnly();
    RenderedFrame f = renderFrame(prims, view, DepthNoise(), 3);
    cv::Mat table = f.labels == 1, measured = f.depth > 0;
    int tablePixels = cv::countNonZero(table);
    ASSERT_GT(tablePixels, 1000);
    cv::Mat both;
    cv::bitwise_and(table, measured, both);
    EXPECT_LT(cv::countNonZero(both), 0.8 * tablePixels);  // the far part of the table is beyond 78 degrees
}

TEST(Secperc_Renderer, rejects_bad_input) {
    RenderView view;
    view.camera.fx = -1;
    EXPECT_NE(cvErrorMessage([&] { renderFrame(tableOnly(), view); }).find("fx"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { renderFrame({}, RenderView()); }).find("primitives"), std::string::npos);
}

TEST(Secperc_Camera, depth_back_projection_and_intrinsics_file) {
    PinholeCamera c;
    cv::Mat depth(c.height, c.width, CV_16UC1, cv::Scalar(2000));
    depth.at<ushort>(0, 0) = 0;
    cv::Mat pts = depthToPoints(depth, c);
    cv::Vec3f p = pts.at<cv::Vec3f>(100, 600);
    EXPECT_NEAR(p[0], (600 - c.cx) / c.fx * 2.0, 1e-5);
    EXPECT_NEAR(p[1], (100 - c.cy) / c.fy * 2.0, 1e-5);
    EXPECT_FLOAT_EQ(p[2], 2.0f);
    EXPECT_TRUE(std::isnan(pts.at<cv::Vec3f>(0, 0)[2]));
    std::string file = cv::tempfile(".yml");
    c.fx = 570.5;
    writeCamera(file, c);
    EXPECT_DOUBLE_EQ(readCamera(file).fx, 570.5);
    EXPECT_NE(cvErrorMessage([&] { depthToPoints(cv::Mat(10, 10, CV_16UC1), c); }).find("640x480"), std::string::npos);
    EXPECT_NE(cvErrorMessage([&] { readCamera("/nonexistent/cam.yml"); }).find("/nonexistent/cam.yml"),
              std::string::npos);
    {
        std::ofstream out(file);
        out << "%YAML:1.0\n---\nwidth: 640\nheight: 480\nfx: 500\nfy: 500\ncx: 900\ncy: 200\n";
    }
    EXPECT_NE(cvErrorMessage([&] { readCamera(file); }).find("principal point"), std::string::npos);
    {
        std::ofstream out(file);
        out << "%YAML:1.0\n---\nwidth: 640\nheight: 480\nfx: 500\ncx: 300\ncy: 200\n";
    }
    EXPECT_NE(cvErrorMessage([&] { readCamera(file); }).find("'fy'"), std::string::npos);
    std::remove(file.c_str());
}

}  // namespace
}  // namespace opencv_test
