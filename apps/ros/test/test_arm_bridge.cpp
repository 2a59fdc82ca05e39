// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Unit tests of the arm part of the bridge (no ROS master needed): RGB-D frames <-> PointCloud2 / images /
// CameraInfo, RgbdSync, the arm's JSON commands and results, command targets, markers, the camera transform.
#include "rv_ros/arm_messages.hpp"
#include "rv_ros/cloud_conversion.hpp"
#include "rv_ros/image_conversion.hpp"
#include "rv_ros/rgbd_conversion.hpp"
#include "rv_ros/rgbd_sync.hpp"

#include "opencv2/ts.hpp"
#include "robovision/test/cv_error.hpp"
#include <opencv2/core/quaternion.hpp>
#include <opencv2/secperc/tabletop.hpp>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>

namespace opencv_test {
namespace {

using namespace rv::ros_bridge;
using rv::arm::PrimitiveCommand;
using rv::arm::PrimitiveResult;
using rv::test::cvErrorMessage;

const float kNaNf = std::nanf("");

/** A 3 x 4 frame with distinct points and colours, two pixels without depth. */
cv::secperc::RgbdFrame smallFrame() {
    cv::secperc::RgbdFrame f;
    f.points.create(3, 4, CV_32FC3);
    f.colour.create(3, 4, CV_8UC3);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            f.points.at<Vec3f>(r, c) = Vec3f(0.1f * c, -0.2f * r, 1.0f + 0.01f * (r * 4 + c));
            f.colour.at<Vec3b>(r, c) = Vec3b((uchar)(10 * c), (uchar)(20 * r), (uchar)(200 + r + c));
        }
    f.points.at<Vec3f>(1, 2) = Vec3f(kNaNf, kNaNf, kNaNf);
    f.points.at<Vec3f>(2, 0) = Vec3f(kNaNf, kNaNf, kNaNf);
    return f;
}

void expectSameFrame(const cv::secperc::RgbdFrame& a, const cv::secperc::RgbdFrame& b) {
    ASSERT_EQ(a.points.size(), b.points.size());
    for (int r = 0; r < a.points.rows; ++r)
        for (int c = 0; c < a.points.cols; ++c) {
            const Vec3f p = a.points.at<Vec3f>(r, c), q = b.points.at<Vec3f>(r, c);
            if (std::isnan(p[0])) {
                EXPECT_TRUE(std::isnan(q[0]) && std::isnan(q[1]) && std::isnan(q[2])) << r << "," << c;
            } else {
                EXPECT_EQ(p, q) << r << "," << c;
            }
        }
    EXPECT_EQ(0, cvtest::norm(a.colour, b.colour, NORM_INF));
}

TEST(RosBridge_RgbdCloud, organized_cloud_round_trip_keeps_points_colours_and_labels) {
    const cv::secperc::RgbdFrame f = smallFrame();
    Mat labels(3, 4, CV_32SC1);
    for (int i = 0; i < 12; ++i) labels.at<int>(i / 4, i % 4) = i % 5;
    const sensor_msgs::PointCloud2 msg = toRgbdCloudMsg(f, labels, ros::Time(5, 7), "cam");
    EXPECT_EQ(3u, msg.height);
    EXPECT_EQ(4u, msg.width);
    EXPECT_EQ(20u, msg.point_step);
    EXPECT_FALSE(msg.is_dense);
    EXPECT_EQ("cam", msg.header.frame_id);
    ASSERT_EQ(5u, msg.fields.size());
    EXPECT_EQ("rgb", msg.fields[3].name);
    EXPECT_EQ("label", msg.fields[4].name);
    // PCL's packing: the rgb float holds 0x00RRGGBB, little-endian bytes b g r 0
    const uint8_t* p = &msg.data[1 * msg.row_step + 3 * msg.point_step];
    EXPECT_EQ(f.colour.at<Vec3b>(1, 3), Vec3b(p[12], p[13], p[14]));
    EXPECT_EQ(0, p[15]);
    expectSameFrame(f, fromRgbdCloudMsg(msg));
    EXPECT_EQ(0, cvtest::norm(labels, labelsOfCloudMsg(msg), NORM_INF));
    // without labels: no label field
    const sensor_msgs::PointCloud2 plain = toRgbdCloudMsg(f, Mat(), ros::Time(1), "cam");
    EXPECT_EQ(4u, plain.fields.size());
    EXPECT_THROW(labelsOfCloudMsg(plain), cv::Exception);
}

TEST(RosBridge_RgbdCloud, a_pcl_style_padded_layout_with_uint32_rgba_is_read) {
    // x y z at 0 4 8, padding, rgba as uint32 at 16, point_step 32, rows padded by 8 bytes
    sensor_msgs::PointCloud2 m;
    m.height = 2;
    m.width = 2;
    m.point_step = 32;
    m.row_step = 2 * 32 + 8;
    m.fields = {floatPointField("x", 0), floatPointField("y", 4), floatPointField("z", 8)};
    sensor_msgs::PointField rgba;
    rgba.name = "rgba";
    rgba.offset = 16;
    rgba.datatype = sensor_msgs::PointField::UINT32;
    rgba.count = 1;
    m.fields.push_back(rgba);
    m.data.assign(m.row_step * m.height, 0xEE);
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            uint8_t* p = &m.data[r * m.row_step + c * m.point_step];
            const float xyz[3] = {(float)c, (float)r, r == 1 && c == 1 ? INFINITY : 2.0f};
            std::memcpy(p, xyz, sizeof(xyz));
            const uint32_t argb = 0xFF000000u | (uint32_t)(50 + r) << 16 | (uint32_t)(60 + c) << 8 | 70u;
            std::memcpy(p + 16, &argb, 4);
        }
    const cv::secperc::RgbdFrame f = fromRgbdCloudMsg(m);
    EXPECT_EQ(Vec3f(1, 0, 2), f.points.at<Vec3f>(0, 1));
    EXPECT_TRUE(std::isnan(f.points.at<Vec3f>(1, 1)[2]));    // not finite -> no measurement
    EXPECT_EQ(Vec3b(70, 61, 51), f.colour.at<Vec3b>(1, 1));  // b g r
}

TEST(RosBridge_RgbdCloud, bad_clouds_are_rejected) {
    const sensor_msgs::PointCloud2 good = toRgbdCloudMsg(smallFrame(), Mat(), ros::Time(1), "cam");
    ASSERT_NO_THROW(fromRgbdCloudMsg(good));
    sensor_msgs::PointCloud2 m = good;
    m.height = 1;  // unorganized
    m.width = 12;
    m.row_step = 12 * m.point_step;
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.fields.pop_back();  // no rgb
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.fields[3].datatype = sensor_msgs::PointField::FLOAT64;  // 8 bytes from offset 12 leave the 16-byte point
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.fields[3].datatype = sensor_msgs::PointField::INT16;
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.is_bigendian = true;
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.data.resize(m.data.size() - 1);
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    m = good;
    m.width = 100000;
    EXPECT_THROW(fromRgbdCloudMsg(m), cv::Exception);
    cv::secperc::RgbdFrame noColour = smallFrame();
    noColour.colour.release();
    EXPECT_THROW(toRgbdCloudMsg(noColour, Mat(), ros::Time(1), "c"), cv::Exception);
    EXPECT_THROW(toRgbdCloudMsg(smallFrame(), Mat(2, 2, CV_32SC1), ros::Time(1), "c"), cv::Exception);
}

TEST(RosBridge_RgbdImages, depth_colour_and_camera_info_round_trip_to_the_frame) {
    namespace enc = sensor_msgs::image_encodings;
    cv::secperc::PinholeCamera cam;
    cam.width = 8;
    cam.height = 6;
    cam.fx = 10;
    cam.fy = 11;
    cam.cx = 3.5;
    cam.cy = 2.5;
    Mat depthMm(6, 8, CV_16UC1), colour(6, 8, CV_8UC3);
    randu(depthMm, 500, 3000);
    depthMm.at<uint16_t>(2, 3) = 0;  // no measurement
    randu(colour, 0, 256);
    const Mat mm = fromDepthImageMsg(toImageMsgAs(depthMm, enc::TYPE_16UC1, ros::Time(2), "c"));
    EXPECT_EQ(0, cvtest::norm(depthMm, mm, NORM_INF));
    Mat depthM;
    depthMm.convertTo(depthM, CV_32F, 0.001);
    EXPECT_EQ(
        0, cvtest::norm(depthM, fromDepthImageMsg(toImageMsgAs(depthM, enc::TYPE_32FC1, ros::Time(2), "c")), NORM_INF));
    EXPECT_EQ(0,
              cvtest::norm(colour, fromColourImageMsg(toImageMsgAs(colour, enc::BGR8, ros::Time(2), "c")), NORM_INF));
    // rgb8: the bytes are r g b
    sensor_msgs::Image rgb = toImageMsgAs(colour, enc::BGR8, ros::Time(2), "c");
    rgb.encoding = enc::RGB8;
    const Mat swapped = fromColourImageMsg(rgb);
    EXPECT_EQ(Vec3b(colour.at<Vec3b>(1, 1)[2], colour.at<Vec3b>(1, 1)[1], colour.at<Vec3b>(1, 1)[0]),
              swapped.at<Vec3b>(1, 1));

    const cv::secperc::PinholeCamera back = fromCameraInfoMsg(toCameraInfoMsg(cam, ros::Time(2), "c"));
    EXPECT_EQ(cam.width, back.width);
    EXPECT_EQ(cam.height, back.height);
    EXPECT_EQ(cam.fx, back.fx);
    EXPECT_EQ(cam.fy, back.fy);
    EXPECT_EQ(cam.cx, back.cx);
    EXPECT_EQ(cam.cy, back.cy);

    // the frame: a pixel's point is the pinhole back-projection of its depth
    const cv::secperc::RgbdFrame f = rgbdFromImages(mm, colour, back);
    const double z = depthMm.at<uint16_t>(4, 6) * 0.001;
    const Vec3f p = f.points.at<Vec3f>(4, 6);
    EXPECT_NEAR((6 - cam.cx) * z / cam.fx, p[0], 1e-6);
    EXPECT_NEAR((4 - cam.cy) * z / cam.fy, p[1], 1e-6);
    EXPECT_NEAR(z, p[2], 1e-6);
    EXPECT_TRUE(std::isnan(f.points.at<Vec3f>(2, 3)[2]));
    EXPECT_THROW(rgbdFromImages(mm, Mat(5, 8, CV_8UC3), back), cv::Exception);
}

TEST(RosBridge_RgbdImages, bad_images_and_camera_infos_are_rejected) {
    namespace enc = sensor_msgs::image_encodings;
    const sensor_msgs::Image depth = toImageMsgAs(Mat(4, 6, CV_16UC1, Scalar(900)), enc::TYPE_16UC1, ros::Time(1), "c");
    sensor_msgs::Image m = depth;
    m.encoding = enc::MONO16;
    EXPECT_THROW(fromDepthImageMsg(m), cv::Exception);
    m = depth;
    m.step = 6;  // half a row of 16-bit pixels
    EXPECT_THROW(fromDepthImageMsg(m), cv::Exception);
    m = depth;
    m.is_bigendian = 1;
    EXPECT_THROW(fromDepthImageMsg(m), cv::Exception);
    m = depth;
    m.encoding = enc::MONO8;
    EXPECT_THROW(fromColourImageMsg(m), cv::Exception);
    EXPECT_THROW(toImageMsgAs(Mat(4, 6, CV_8UC1), enc::BGR8, ros::Time(1), "c"), cv::Exception);
    EXPECT_THROW(toImageMsgAs(Mat(4, 6, CV_8UC3), enc::RGB8, ros::Time(1), "c"), cv::Exception);

    const sensor_msgs::CameraInfo good = toCameraInfoMsg(cv::secperc::PinholeCamera::kinect(), ros::Time(1), "c");
    sensor_msgs::CameraInfo c = good;
    c.D[0] = 0.1;
    EXPECT_THROW(fromCameraInfoMsg(c), cv::Exception);
    c = good;
    c.K[0] = 0;
    EXPECT_THROW(fromCameraInfoMsg(c), cv::Exception);
    c = good;
    c.K[1] = 2;  // skew
    EXPECT_THROW(fromCameraInfoMsg(c), cv::Exception);
    c = good;
    c.width = 0;
    EXPECT_THROW(fromCameraInfoMsg(c), cv::Exception);
    c = good;
    c.binning_x = 2;
    EXPECT_THROW(fromCameraInfoMsg(c), cv::Exception);
}

TEST(RosBridge_RgbdSync, parts_of_one_stamp_are_joined_in_any_order) {
    RgbdSync sync(3);
    const Mat d(2, 2, CV_16UC1, Scalar(1)), c(2, 2, CV_8UC3, Scalar(2));
    const cv::secperc::PinholeCamera cam;
    EXPECT_TRUE(sync.addColour(200, c));
    EXPECT_TRUE(sync.addDepth(100, d));  // an older stamp, still incomplete
    EXPECT_TRUE(sync.addCamera(200, cam));
    EXPECT_FALSE(sync.ready());
    EXPECT_TRUE(sync.addDepth(200, d));
    ASSERT_TRUE(sync.ready());
    const RgbdParts p = sync.take();
    EXPECT_EQ(200u, p.stampNs);
    EXPECT_EQ(2, p.colour.at<Vec3b>(0, 0)[0]);
    EXPECT_FALSE(sync.ready());
    EXPECT_EQ(1u, sync.dropped());  // stamp 100 lost its colour and camera info: given up
    EXPECT_EQ(0u, sync.pending());
    EXPECT_FALSE(sync.addColour(150, c));  // older than the released frame
    EXPECT_TRUE(sync.addColour(300, c));
    EXPECT_FALSE(sync.addColour(300, c));  // the same part twice
    EXPECT_EQ(3u, sync.dropped());
    // bounded: a stalled topic does not make it grow
    for (uint64_t t = 400; t < 410; ++t) sync.addDepth(t, d);
    EXPECT_EQ(3u, sync.pending());
    EXPECT_THROW(RgbdSync(0), cv::Exception);
}

ArmCommandBatch sampleBatch() {
    ArmCommandBatch b;
    b.step = 2;
    b.action = "pick_and_place red_apple table";
    PrimitiveCommand g;
    g.kind = PrimitiveCommand::GRASP;
    g.at = Vec3d(-0.195, 0.03, 0.061234);
    g.target = g.at;
    g.direction = Vec3d(0, 0.6, 0.8);
    g.object = "red_apple";
    PrimitiveCommand p = g;
    p.kind = PrimitiveCommand::PLACE;
    p.target = Vec3d(0.1, -0.05, 0.02);
    p.other = "table";
    b.commands = {g, p};
    return b;
}

TEST(RosBridge_ArmCommands, commands_and_results_round_trip_through_json) {
    const ArmCommandBatch b = sampleBatch();
    const ArmCommandBatch back = commandsFromJson(commandsToJson(b));
    EXPECT_EQ(b.step, back.step);
    EXPECT_EQ(b.action, back.action);
    ASSERT_EQ(2u, back.commands.size());
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(b.commands[i].kind, back.commands[i].kind);
        EXPECT_EQ(b.commands[i].object, back.commands[i].object);
        EXPECT_EQ(b.commands[i].other, back.commands[i].other);
        EXPECT_LE(cv::norm(b.commands[i].at - back.commands[i].at), 1e-6);
        EXPECT_LE(cv::norm(b.commands[i].target - back.commands[i].target), 1e-6);
        EXPECT_LE(cv::norm(b.commands[i].direction - back.commands[i].direction), 1e-6);
    }
    ArmResultBatch r;
    r.step = 2;
    r.finished = ros::Time(1700000000, 123456789);
    r.results = {PrimitiveResult(), PrimitiveResult::failure("collision with \"plate\", at 3 cm", true)};
    const ArmResultBatch rb = resultsFromJson(resultsToJson(r));
    EXPECT_EQ(2, rb.step);
    EXPECT_EQ(r.finished, rb.finished);
    ASSERT_EQ(2u, rb.results.size());
    EXPECT_TRUE(rb.results[0].ok);
    EXPECT_FALSE(rb.results[0].collision);
    EXPECT_FALSE(rb.results[1].ok);
    EXPECT_TRUE(rb.results[1].collision);
    EXPECT_EQ(r.results[1].reason, rb.results[1].reason);
}

TEST(RosBridge_ArmCommands, bad_json_is_rejected_naming_the_key) {
    auto commands = [](const std::string& json) { return cvErrorMessage([&] { commandsFromJson(json); }); };
    EXPECT_EQ("", commands(commandsToJson(sampleBatch())));
    EXPECT_NE("", commands(""));
    EXPECT_NE("", commands("{\"step\": "));
    EXPECT_NE("", commands("[1, 2]"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "'step'", commands("{\"action\": \"a\", \"commands\": []}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "'step'", commands("{\"step\": 0, \"action\": \"a\", \"commands\": []}"));
    const std::string head = "{\"step\": 1, \"action\": \"a\", \"commands\": [{";
    const std::string rest = "\"object\": \"o\", \"other\": \"\", \"at\": [0, 0, 0], \"target\": [0, 0, 0]";
    EXPECT_EQ("", commands(head + "\"primitive\": \"grasp\", " + rest + ", \"direction\": [0, 0, 1]}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "commands[0].primitive",
                        commands(head + "\"primitive\": \"fly\", " + rest + ", \"direction\": [0, 0, 1]}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "commands[0].direction",
                        commands(head + "\"primitive\": \"grasp\", " + rest + ", \"direction\": [0, 1]}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "commands[0].direction",
                        commands(head + "\"primitive\": \"grasp\", " + rest + "}]}"));

    auto results = [](const std::string& json) { return cvErrorMessage([&] { resultsFromJson(json); }); };
    const std::string ok = "{\"step\": 1, \"stamp_sec\": 5, \"stamp_nsec\": 0, \"results\": [";
    EXPECT_EQ("", results(ok + "{\"ok\": true, \"collision\": false, \"reason\": \"\"}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "results[0].reason",
                        results(ok + "{\"ok\": true, \"collision\": false, \"reason\": \"why\"}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "results[0].reason",
                        results(ok + "{\"ok\": false, \"collision\": false, \"reason\": \"\"}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "results[0].ok",
                        results(ok + "{\"ok\": 3, \"collision\": false, \"reason\": \"\"}]}"));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "'stamp_nsec'",
                        results("{\"step\": 1, \"stamp_sec\": 5, \"stamp_nsec\": 2000000000, \"results\": []}"));
}

Vec3d rotateByMsg(const geometry_msgs::Quaternion& q, const Vec3d& v) {
    return cv::Quatd(q.w, q.x, q.y, q.z).toRotMat3x3() * v;
}

TEST(RosBridge_ArmCommands, targets_point_the_x_axis_along_the_direction) {
    ArmCommandBatch b = sampleBatch();
    for (const Vec3d& d : {Vec3d(0, 0.6, 0.8), Vec3d(-1, 0, 0), Vec3d(1, 0, 0), Vec3d(0.3, -0.2, -0.9)}) {
        b.commands[0].direction = 2.5 * d;
        const geometry_msgs::PoseStamped grasp = toCommandTargetMsg(b.commands[0], ros::Time(1), "table");
        EXPECT_LE(cv::norm(rotateByMsg(grasp.pose.orientation, Vec3d(1, 0, 0)) - cv::normalize(d)), 1e-9) << d;
        EXPECT_GE(grasp.pose.orientation.w, 0);
        EXPECT_EQ(b.commands[0].at[2], grasp.pose.position.z);  // a grasp goes to the object
    }
    const geometry_msgs::PoseStamped place = toCommandTargetMsg(b.commands[1], ros::Time(1), "table");
    EXPECT_EQ(b.commands[1].target[0], place.pose.position.x);  // a place goes to its target
    EXPECT_EQ("table", place.header.frame_id);
    b.commands[0].direction = Vec3d(0, 0, 0);
    EXPECT_THROW(toCommandTargetMsg(b.commands[0], ros::Time(1), "table"), cv::Exception);
}

TEST(RosBridge_ArmMarkers, forbidden_cones_lie_inside_their_angle_and_the_arrow_ends_at_the_object) {
    rv::arm::StepCommands step;
    step.approachAt = Vec3d(0.1, 0.2, 0.05);
    step.approach = Vec3d(0, 0, 2);
    cv::secperc::DirectionCone down, side;
    down.axis = Vec3d(0, 0, -1);
    down.halfAngle = CV_PI / 2;  // drawn at most 80 degrees wide
    side.axis = Vec3d(1, 1, 0) * (1 / std::sqrt(2.0));
    side.halfAngle = 0.3;
    step.forbidden = {down, side};
    const visualization_msgs::MarkerArray m = toForbiddenDirectionMarkers(step, ros::Time(3), "table");
    ASSERT_EQ(4u, m.markers.size());
    EXPECT_EQ(visualization_msgs::Marker::DELETEALL, m.markers[0].action);
    for (size_t k = 0; k < 2; ++k) {
        const visualization_msgs::Marker& cone = m.markers[k + 1];
        EXPECT_EQ(visualization_msgs::Marker::TRIANGLE_LIST, cone.type);
        EXPECT_EQ("forbidden", cone.ns);
        ASSERT_EQ(0u, cone.points.size() % 3);
        ASSERT_GT(cone.points.size(), 0u);
        const double limit = std::min(step.forbidden[k].halfAngle, 80 * CV_PI / 180);
        for (const geometry_msgs::Point& p : cone.points) {
            const Vec3d v = Vec3d(p.x, p.y, p.z) - step.approachAt;
            if (cv::norm(v) < 1e-12) continue;  // the apex
            const double angle = std::acos(std::min(1.0, v.dot(step.forbidden[k].axis) / cv::norm(v)));
            EXPECT_NEAR(limit, angle, 1e-9);  // the rim of the cone
        }
    }
    const visualization_msgs::Marker& arrow = m.markers[3];
    EXPECT_EQ(visualization_msgs::Marker::ARROW, arrow.type);
    ASSERT_EQ(2u, arrow.points.size());
    EXPECT_LE(cv::norm(Vec3d(arrow.points[1].x, arrow.points[1].y, arrow.points[1].z) - step.approachAt), 1e-12);
    EXPECT_GT(arrow.points[0].z, arrow.points[1].z);  // it comes from above: the approach is +z
}

TEST(RosBridge_ArmCamera, view_and_transform_round_trip) {
    for (int v : {0, 3, 9}) {
        const cv::secperc::RenderView view = cv::secperc::frontView(v);
        const cv::secperc::RenderView back = viewOfTransform(transformOfView(view));
        EXPECT_LE(cv::norm(Mat(view.rotation), Mat(back.rotation), NORM_INF), 1e-12) << v;
        EXPECT_LE(cv::norm(view.position - back.position), 1e-15) << v;
    }
    geometry_msgs::Transform t = transformOfView(cv::secperc::frontView(0));
    t.rotation.x = t.rotation.y = t.rotation.z = t.rotation.w = 0;
    EXPECT_THROW(viewOfTransform(t), cv::Exception);
    t = transformOfView(cv::secperc::frontView(0));
    t.translation.y = NAN;
    EXPECT_THROW(viewOfTransform(t), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
