// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// rpg_trajectory_evaluation trajectory files ("t tx ty tz qx qy qz qw") and timestamp association.
#include "precomp.hpp"
#include <charconv>
#include <iomanip>

namespace cv {
namespace omnieval {

Matx33d StampedPose::rotation() const { return orientation.toRotMat3x3(); }

StampedPose StampedPose::fromRotation(double t, const Vec3d& position, const Matx33d& R) {
    // Project onto SO(3) first so slightly non-orthonormal input gives the nearest rotation.
    SVD svd(Mat(R), SVD::FULL_UV);
    Mat Rn = svd.u * svd.vt;
    if (determinant(Rn) < 0) Rn = -Rn;
    StampedPose p;
    p.t = t;
    p.position = position;
    p.orientation = Quatd::createFromRotMat(Rn).normalize();
    return p;
}

namespace {

/** The shortest decimal text that reads back to exactly @p v (std::to_chars, C++17). */
std::string shortest(double v) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace

Trajectory readTrajectory(const std::string& path) {
    Trajectory traj;
    detail::forEachDataLine(path, "readTrajectory", [&](int lineNo, std::string line) {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        std::vector<double> v;
        std::string token;
        while (ss >> token) v.push_back(detail::parseNumber(token, path, lineNo, (int)v.size() + 1));
        if (v.size() != 8)
            CV_Error_(Error::StsParseError, ("%s:%d: expected 8 columns 't tx ty tz qx qy qz qw', got %d", path.c_str(),
                                             lineNo, (int)v.size()));
        StampedPose p;
        p.t = v[0];
        p.position = Vec3d(v[1], v[2], v[3]);
        const Quatd q(v[7], v[4], v[5], v[6]);
        if (q.norm() < 1e-9)
            CV_Error_(Error::StsParseError, ("%s:%d: quaternion (qx qy qz qw) is zero", path.c_str(), lineNo));
        p.orientation = q.normalize();
        if (!traj.empty() && !(p.t > traj.back().t))
            CV_Error_(Error::StsParseError, ("%s:%d: timestamp %.9f does not increase (previous %.9f)", path.c_str(),
                                             lineNo, p.t, traj.back().t));
        traj.push_back(p);
    });
    if (traj.empty()) CV_Error_(Error::StsParseError, ("%s: no poses found", path.c_str()));
    return traj;
}

void writeTrajectory(const std::string& path, const Trajectory& traj, const std::string& header) {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeTrajectory: cannot write '%s'", path.c_str()));
    std::istringstream hs(header);
    std::string h;
    while (std::getline(hs, h)) out << "# " << h << "\n";
    out << "# timestamp tx ty tz qx qy qz qw\n";
    // Shortest text that reads back to the same double: fixed 6 decimals wrote poses less than 1 us apart with
    // equal timestamps, a file readTrajectory() then refused (found by fuzz/fuzz_omnieval_trajectory.cpp).
    for (const StampedPose& p : traj) {
        const Quatd& q = p.orientation;
        out << shortest(p.t) << ' ' << shortest(p.position[0]) << ' ' << shortest(p.position[1]) << ' '
            << shortest(p.position[2]) << ' ' << shortest(q.x) << ' ' << shortest(q.y) << ' ' << shortest(q.z) << ' '
            << shortest(q.w) << "\n";
    }
    if (!out) CV_Error_(Error::StsError, ("writeTrajectory: write to '%s' failed", path.c_str()));
}

double pathLength(const Trajectory& traj) {
    double length = 0;
    for (size_t i = 1; i < traj.size(); ++i) length += norm(traj[i].position - traj[i - 1].position);
    return length;
}

void associate(const Trajectory& gt, const Trajectory& est, double maxDt, Trajectory& gtMatched,
               Trajectory& estMatched) {
    if (!(maxDt > 0)) CV_Error_(Error::StsBadArg, ("associate: maxDt must be > 0, got %g", maxDt));
    gtMatched.clear();
    estMatched.clear();
    size_t last = SIZE_MAX;
    for (const StampedPose& e : est) {
        const auto it =
            std::lower_bound(gt.begin(), gt.end(), e.t, [](const StampedPose& p, double t) { return p.t < t; });
        size_t best = SIZE_MAX;
        double bestDt = maxDt;
        if (it != gt.end() && std::abs(it->t - e.t) <= bestDt) {
            best = it - gt.begin();
            bestDt = std::abs(it->t - e.t);
        }
        if (it != gt.begin() && std::abs((it - 1)->t - e.t) <= bestDt) best = (it - 1) - gt.begin();
        if (best == SIZE_MAX || best == last) continue;  // each ground-truth pose is used once
        last = best;
        gtMatched.push_back(gt[best]);
        estMatched.push_back(e);
    }
}

}  // namespace omnieval
}  // namespace cv
