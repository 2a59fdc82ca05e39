// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/arm_messages.hpp"

#include "robovision/json_writer.hpp"

#include <opencv2/core/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rv {
namespace ros_bridge {

using rv::arm::PrimitiveCommand;
using rv::arm::PrimitiveResult;

namespace {

const int kMaxCommands = 100;

void writeVec(rv::JsonWriter& j, const char* key, const cv::Vec3d& v) {
    j.key(key).beginArray();
    for (int i = 0; i < 3; ++i) j.value(v[i], 6);
    j.endArray();
}

/** A JSON text parsed by cv::FileStorage; errors name @p what. */
class JsonReader {
public:
    JsonReader(const std::string& json, const char* what) : what_(what) {
        if (json.find_first_not_of(" \t\r\n") == std::string::npos) fail("", "the text is empty");
        try {
            fs_.open(json, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
        } catch (const cv::Exception& e) {
            fail("", "not valid JSON (" + e.err + ")");
        }
        if (!fs_.isOpened() || !fs_.root().isMap()) fail("", "not a JSON object");
    }
    cv::FileNode root() const { return fs_.root(); }

    cv::FileNode require(const cv::FileNode& n, const std::string& key, const std::string& path) const {
        const cv::FileNode v = n[key];
        if (v.empty() || v.isNone()) fail(path + key, "missing");
        return v;
    }
    int integer(const cv::FileNode& n, const std::string& key, int lo, int hi, const std::string& path = "") const {
        const cv::FileNode v = require(n, key, path);
        if (!v.isInt()) fail(path + key, "not an integer");
        const int i = (int)v;
        if (i < lo || i > hi) fail(path + key, cv::format("%d is outside [%d, %d]", i, lo, hi));
        return i;
    }
    std::string text(const cv::FileNode& n, const std::string& key, const std::string& path = "") const {
        const cv::FileNode v = require(n, key, path);
        if (!v.isString()) fail(path + key, "not a string");
        return (std::string)v;
    }
    bool flag(const cv::FileNode& n, const std::string& key, const std::string& path) const {
        // cv::FileStorage reads JSON true / false as the integers 1 / 0
        const cv::FileNode v = require(n, key, path);
        if (!v.isInt() || ((int)v != 0 && (int)v != 1)) fail(path + key, "not true or false");
        return (int)v == 1;
    }
    cv::Vec3d vec3(const cv::FileNode& n, const std::string& key, const std::string& path) const {
        const cv::FileNode v = require(n, key, path);
        if (!v.isSeq() || v.size() != 3) fail(path + key, "not a list of three numbers");
        cv::Vec3d out;
        for (int i = 0; i < 3; ++i) {
            if (!v[i].isReal() && !v[i].isInt()) fail(path + key, "not a list of three numbers");
            out[i] = (double)v[i];
            if (!std::isfinite(out[i])) fail(path + key, "holds a non-finite number");
        }
        return out;
    }
    cv::FileNode list(const std::string& key, int maxSize) const {
        const cv::FileNode v = require(root(), key, "");
        if (!v.isSeq()) fail(key, "not a list");
        if ((int)v.size() > maxSize) fail(key, cv::format("%d entries, at most %d", (int)v.size(), maxSize));
        return v;
    }
    [[noreturn]] void fail(const std::string& key, const std::string& why) const {
        CV_Error(cv::Error::StsBadArg, std::string(what_) + (key.empty() ? "" : " '" + key + "'") + ": " + why);
    }

private:
    const char* what_;
    cv::FileStorage fs_;
};

PrimitiveCommand::Kind primitiveKind(const std::string& name, const JsonReader& in, const std::string& key) {
    for (int k = PrimitiveCommand::GRASP; k <= PrimitiveCommand::CUT; ++k)
        if (rv::arm::primitiveName((PrimitiveCommand::Kind)k) == name) return (PrimitiveCommand::Kind)k;
    in.fail(key, "'" + name + "' is not a primitive (grasp, lift, move, place, push, pour, cut)");
}

geometry_msgs::Quaternion quaternionMsg(const cv::Quatd& q) {
    const cv::Quatd u = q.w < 0 ? -q : q;  // q and -q are the same rotation: w >= 0 gives equal messages
    geometry_msgs::Quaternion m;
    m.x = u.x;
    m.y = u.y;
    m.z = u.z;
    m.w = u.w;
    return m;
}

/** Shortest rotation taking the x axis onto the unit vector d. */
cv::Quatd xAxisOnto(const cv::Vec3d& d) {
    const cv::Vec3d x(1, 0, 0), axis = x.cross(d);
    const double s = cv::norm(axis), c = x.dot(d);
    if (s < 1e-12) return c > 0 ? cv::Quatd(1, 0, 0, 0) : cv::Quatd(0, 0, 0, 1);  // none, or a half turn about z
    return cv::Quatd::createFromAngleAxis(std::atan2(s, c), axis / s);
}

geometry_msgs::Point pointOf(const cv::Vec3d& v) {
    geometry_msgs::Point p;
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    return p;
}

visualization_msgs::Marker marker(const ros::Time& stamp, const std::string& frameId, const char* ns, int id, int type,
                                  const cv::Scalar& rgba) {
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = frameId;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = 1;
    m.color.r = (float)rgba[0];
    m.color.g = (float)rgba[1];
    m.color.b = (float)rgba[2];
    m.color.a = (float)rgba[3];
    return m;
}

/** Two unit vectors orthogonal to the unit @p axis and to each other. */
void basisAround(const cv::Vec3d& axis, cv::Vec3d& u, cv::Vec3d& v) {
    const cv::Vec3d helper = std::abs(axis[2]) < 0.9 ? cv::Vec3d(0, 0, 1) : cv::Vec3d(1, 0, 0);
    u = cv::normalize(axis.cross(helper));
    v = axis.cross(u);
}

}  // namespace

std::string commandsToJson(const ArmCommandBatch& batch) {
    rv::JsonWriter j;
    j.beginObject().key("step").value(batch.step).key("action").value(batch.action).key("commands").beginArray();
    for (const PrimitiveCommand& c : batch.commands) {
        j.beginObject().key("primitive").value(rv::arm::primitiveName(c.kind));
        j.key("object").value(c.object).key("other").value(c.other);
        writeVec(j, "at", c.at);
        writeVec(j, "target", c.target);
        writeVec(j, "direction", c.direction);
        j.endObject();
    }
    j.endArray().endObject();
    return j.str();
}

ArmCommandBatch commandsFromJson(const std::string& json) {
    const JsonReader in(json, "commands message");
    ArmCommandBatch b;
    b.step = in.integer(in.root(), "step", 1, 1000000);
    b.action = in.text(in.root(), "action");
    const cv::FileNode list = in.list("commands", kMaxCommands);
    for (int i = 0; i < (int)list.size(); ++i) {
        const std::string path = cv::format("commands[%d].", i);
        const cv::FileNode n = list[i];
        if (!n.isMap()) in.fail(cv::format("commands[%d]", i), "not an object");
        PrimitiveCommand c;
        c.kind = primitiveKind(in.text(n, "primitive", path), in, path + "primitive");
        c.object = in.text(n, "object", path);
        c.other = in.text(n, "other", path);
        c.at = in.vec3(n, "at", path);
        c.target = in.vec3(n, "target", path);
        c.direction = in.vec3(n, "direction", path);
        b.commands.push_back(c);
    }
    return b;
}

std::string resultsToJson(const ArmResultBatch& batch) {
    rv::JsonWriter j;
    j.beginObject().key("step").value(batch.step);
    j.key("stamp_sec").value((long long)batch.finished.sec).key("stamp_nsec").value((long long)batch.finished.nsec);
    j.key("results").beginArray();
    for (const PrimitiveResult& r : batch.results)
        j.beginObject()
            .key("ok")
            .value(r.ok)
            .key("collision")
            .value(r.collision)
            .key("reason")
            .value(r.reason)
            .endObject();
    j.endArray().endObject();
    return j.str();
}

ArmResultBatch resultsFromJson(const std::string& json) {
    const JsonReader in(json, "execution results message");
    ArmResultBatch b;
    b.step = in.integer(in.root(), "step", 1, 1000000);
    b.finished.sec = (uint32_t)in.integer(in.root(), "stamp_sec", 0, INT32_MAX);
    b.finished.nsec = (uint32_t)in.integer(in.root(), "stamp_nsec", 0, 999999999);
    const cv::FileNode list = in.list("results", kMaxCommands);
    for (int i = 0; i < (int)list.size(); ++i) {
        const std::string path = cv::format("results[%d].", i);
        const cv::FileNode n = list[i];
        if (!n.isMap()) in.fail(cv::format("results[%d]", i), "not an object");
        PrimitiveResult r;
        r.ok = in.flag(n, "ok", path);
        r.collision = in.flag(n, "collision", path);
        r.reason = in.text(n, "reason", path);
        if (r.ok == !r.reason.empty())
            in.fail(path + "reason", r.ok ? "an ok result has no reason" : "a failed result needs a reason");
        b.results.push_back(r);
    }
    return b;
}

geometry_msgs::PoseStamped toCommandTargetMsg(const PrimitiveCommand& c, const ros::Time& stamp,
                                              const std::string& frameId) {
    const double n = cv::norm(c.direction);
    if (!(std::isfinite(n) && n > 1e-12))
        CV_Error(cv::Error::StsBadArg,
                 "toCommandTargetMsg: the direction of " + rv::arm::formatCommand(c) + " is zero or not finite");
    const bool toTarget =
        c.kind == PrimitiveCommand::MOVE || c.kind == PrimitiveCommand::PLACE || c.kind == PrimitiveCommand::CUT;
    geometry_msgs::PoseStamped m;
    m.header.stamp = stamp;
    m.header.frame_id = frameId;
    m.pose.position = pointOf(toTarget ? c.target : c.at);
    m.pose.orientation = quaternionMsg(xAxisOnto(c.direction / n));
    return m;
}

std::vector<std::string> objectPoseNames(const rv::arm::Perception& seen) {
    std::vector<std::string> names;
    for (int i = 1; i < seen.scene.size() && i < (int)seen.objects.size(); ++i)
        if (seen.objects[i].seen) names.push_back(seen.scene.name(i));
    return names;
}

geometry_msgs::PoseArray toObjectPosesMsg(const rv::arm::Perception& seen, const ros::Time& stamp,
                                          const std::string& frameId) {
    geometry_msgs::PoseArray m;
    m.header.stamp = stamp;
    m.header.frame_id = frameId;
    for (int i = 1; i < seen.scene.size() && i < (int)seen.objects.size(); ++i) {
        if (!seen.objects[i].seen) continue;
        geometry_msgs::Pose p;
        p.position = pointOf(seen.objects[i].centroid);
        p.orientation.w = 1;
        m.poses.push_back(p);
    }
    return m;
}

visualization_msgs::MarkerArray toForbiddenDirectionMarkers(const rv::arm::StepCommands& step, const ros::Time& stamp,
                                                            const std::string& frameId) {
    const double length = 0.08, maxHalfAngle = 80 * CV_PI / 180;
    const int segments = 16;
    visualization_msgs::MarkerArray out;
    visualization_msgs::Marker clear = marker(stamp, frameId, "", 0, visualization_msgs::Marker::CUBE, cv::Scalar());
    clear.action = visualization_msgs::Marker::DELETEALL;
    out.markers.push_back(clear);
    const cv::Vec3d apex = step.approachAt;
    for (size_t k = 0; k < step.forbidden.size(); ++k) {
        const cv::secperc::DirectionCone& cone = step.forbidden[k];
        visualization_msgs::Marker m =
            marker(stamp, frameId, "forbidden", (int)k, visualization_msgs::Marker::TRIANGLE_LIST,
                   cv::Scalar(0.9, 0.1, 0.1, 0.35));
        cv::Vec3d u, v;
        const cv::Vec3d axis = cv::normalize(cone.axis);
        basisAround(axis, u, v);
        const double radius = length * std::tan(std::min(cone.halfAngle, maxHalfAngle));
        for (int s = 0; s < segments; ++s) {
            const double a0 = 2 * CV_PI * s / segments, a1 = 2 * CV_PI * (s + 1) / segments;
            const cv::Vec3d base = apex + length * axis;
            m.points.push_back(pointOf(apex));
            m.points.push_back(pointOf(base + radius * (std::cos(a0) * u + std::sin(a0) * v)));
            m.points.push_back(pointOf(base + radius * (std::cos(a1) * u + std::sin(a1) * v)));
        }
        out.markers.push_back(m);
    }
    if (cv::norm(step.approach) > 0) {
        visualization_msgs::Marker a =
            marker(stamp, frameId, "approach", 0, visualization_msgs::Marker::ARROW, cv::Scalar(0.1, 0.8, 0.1, 1.0));
        a.scale.x = 0.008;  // shaft diameter
        a.scale.y = 0.016;  // head diameter
        a.scale.z = 0.02;   // head length
        a.points.push_back(pointOf(apex + 0.15 * cv::normalize(step.approach)));
        a.points.push_back(pointOf(apex));
        out.markers.push_back(a);
    }
    return out;
}

cv::secperc::RenderView viewOfTransform(const geometry_msgs::Transform& t) {
    const cv::Vec3d p(t.translation.x, t.translation.y, t.translation.z);
    const cv::Quatd q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
    const double n = q.norm();
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
        CV_Error(cv::Error::StsBadArg, "camera transform: the translation is not finite");
    if (!(std::isfinite(n) && n > 1e-9))
        CV_Error(cv::Error::StsBadArg, "camera transform: the rotation quaternion is zero or not finite");
    cv::secperc::RenderView view;
    view.rotation = (q / n).toRotMat3x3();
    view.position = p;
    return view;
}

geometry_msgs::Transform transformOfView(const cv::secperc::RenderView& view) {
    geometry_msgs::Transform t;
    t.translation.x = view.position[0];
    t.translation.y = view.position[1];
    t.translation.z = view.position[2];
    t.rotation = quaternionMsg(cv::Quatd::createFromRotMat(view.rotation));
    return t;
}

}  // namespace ros_bridge
}  // namespace rv
