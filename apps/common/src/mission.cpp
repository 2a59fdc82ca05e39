// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "robovision/apps/mission.hpp"

#include <sstream>

namespace rv {
namespace apps {

namespace {

const double kHuge = 1e6;  // coordinates beyond a thousand kilometres are typos, whatever the bounds say

std::string boxText(const WorldBounds& b) {
    std::ostringstream s;
    s << "[" << b.lo[0] << ", " << b.hi[0] << "] x [" << b.lo[1] << ", " << b.hi[1] << "] x [" << b.lo[2] << ", "
      << b.hi[2] << "]";
    return s.str();
}

Waypoint readWaypoint(const ConfigReader& w, const Waypoint& defaults, const WorldBounds& bounds) {
    Waypoint p = defaults;
    p.position = cv::Vec3d(w.real("x", -kHuge, kHuge), w.real("y", -kHuge, kHuge), w.real("z", -kHuge, kHuge));
    p.yawDeg = w.realOr("yaw", 0.0, -360.0, 360.0);
    p.hoverSeconds = w.realOr("hover", defaults.hoverSeconds, 0.0, 3600.0);
    p.tolerance = w.realOr("tolerance", defaults.tolerance, 1e-3, 10.0);
    if (!bounds.contains(p.position)) {
        std::ostringstream s;
        s << "unreachable: (" << p.position[0] << ", " << p.position[1] << ", " << p.position[2]
          << ") is outside the world bounds " << boxText(bounds);
        w.fail("x", s.str());
    }
    return p;
}

}  // namespace

bool WorldBounds::contains(const cv::Vec3d& p) const {
    for (int i = 0; i < 3; ++i)
        if (!(p[i] >= lo[i] && p[i] <= hi[i])) return false;
    return true;
}

WorldBounds WorldBounds::read(const ConfigReader& section) {
    WorldBounds b;
    b.lo = section.vec3("min", -kHuge, kHuge);
    b.hi = section.vec3("max", -kHuge, kHuge);
    for (int i = 0; i < 3; ++i)
        if (!(b.lo[i] < b.hi[i])) section.fail("max", "must exceed min on every axis, got " + boxText(b));
    return b;
}

Mission loadMission(const std::string& file, const WorldBounds& bounds) {
    const ConfigReader cfg = ConfigReader::open(file);
    Mission m;
    m.name = cfg.textOr("name", "");
    m.speed = cfg.realOr("speed", 0.0, 0.0, 20.0);
    Waypoint defaults;
    defaults.hoverSeconds = cfg.realOr("hover", 0.0, 0.0, 3600.0);
    defaults.tolerance = cfg.realOr("tolerance", 0.1, 1e-3, 10.0);
    const cv::FileNode list = cfg.node()["waypoints"];
    if (list.empty()) cfg.fail("waypoints", "missing (a mission needs at least one waypoint)");
    if (!list.isSeq()) cfg.fail("waypoints", "expected a list of waypoints");
    if (list.size() == 0) cfg.fail("waypoints", "empty (a mission needs at least one waypoint)");
    for (int i = 0; i < (int)list.size(); ++i)
        m.waypoints.push_back(readWaypoint(cfg.element("waypoints", i), defaults, bounds));
    return m;
}

}  // namespace apps
}  // namespace rv
