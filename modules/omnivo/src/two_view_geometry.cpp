// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Two-view geometry on bearings: robust relative pose (OpenGV 5-point RANSAC) and midpoint triangulation.
#include "precomp.hpp"
#include "opencv2/omnivo/two_view_geometry.hpp"

#include <Eigen/Core>
#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/relative_pose/CentralRelativePoseSacProblem.hpp>

namespace cv {
namespace omnivo {

namespace {

void checkBearings(const std::vector<Vec3d>& b, const char* name) {
    for (size_t i = 0; i < b.size(); ++i) {
        const double n = norm(b[i]);
        if (!std::isfinite(n) || std::abs(n - 1) > 1e-6)
            CV_Error_(Error::StsBadArg, ("estimateRelativePose: %s[%zu] is not a finite unit vector (norm %g)",
                                         name, i, n));
    }
}

opengv::bearingVectors_t toOpengv(const std::vector<Vec3d>& b) {
    opengv::bearingVectors_t out(b.size());
    for (size_t i = 0; i < b.size(); ++i) out[i] = Eigen::Vector3d(b[i][0], b[i][1], b[i][2]);
    return out;
}

}  // namespace

bool estimateRelativePose(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2,
                          double thresholdRad, int maxIterations, RelativePose& result) {
    if (bearings1.size() != bearings2.size())
        CV_Error_(Error::StsBadArg, ("estimateRelativePose: bearings1 has %zu entries, bearings2 %zu",
                                     bearings1.size(), bearings2.size()));
    if (bearings1.size() < 8)
        CV_Error_(Error::StsBadArg, ("estimateRelativePose: needs >= 8 correspondences, got %zu", bearings1.size()));
    if (!(thresholdRad > 0 && thresholdRad < CV_PI / 2))
        CV_Error_(Error::StsBadArg, ("estimateRelativePose: thresholdRad must be in (0, pi/2), got %g", thresholdRad));
    if (maxIterations < 1)
        CV_Error_(Error::StsBadArg, ("estimateRelativePose: maxIterations must be >= 1, got %d", maxIterations));
    checkBearings(bearings1, "bearings1");
    checkBearings(bearings2, "bearings2");

    const opengv::bearingVectors_t b1 = toOpengv(bearings1), b2 = toOpengv(bearings2);
    opengv::relative_pose::CentralRelativeAdapter adapter(b1, b2);
    using Problem = opengv::sac_problems::relative_pose::CentralRelativePoseSacProblem;
    opengv::sac::Ransac<Problem> ransac;
    ransac.sac_model_ = std::make_shared<Problem>(adapter, Problem::STEWENIUS, /*randomSeed=*/false);
    ransac.threshold_ = 1.0 - std::cos(thresholdRad);
    ransac.max_iterations_ = maxIterations;
    const bool found = ransac.computeModel();

    result.inliers.assign(bearings1.size(), 0);
    result.inlierCount = 0;
    if (!found) return false;
    opengv::transformation_t T = ransac.model_coefficients_;
    if ((int)ransac.inliers_.size() >= 8) {
        // Refine on the inliers (Levenberg-Marquardt on the epipolar errors), then re-classify.
        adapter.sett12(T.col(3));
        adapter.setR12(T.block<3, 3>(0, 0));
        T = opengv::relative_pose::optimize_nonlinear(adapter, ransac.inliers_);
    }
    std::vector<int> inliers;
    ransac.sac_model_->selectWithinDistance(T, ransac.threshold_, inliers);
    for (int i : inliers) result.inliers[i] = 1;
    result.inlierCount = (int)inliers.size();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) result.R_12(r, c) = T(r, c);
    const Eigen::Vector3d t = T.col(3).normalized();
    result.t_12 = Vec3d(t[0], t[1], t[2]);
    return result.inlierCount >= 8;
}

bool triangulateMidpoint(const Vec3d& b1, const Vec3d& b2, const Matx33d& R_12, const Vec3d& t_12, double& depth1,
                         double& parallaxRad) {
    // Rays x = s b1 and x = t_12 + u R_12 b2; least-squares s, u of their closest points.
    const Vec3d r2 = R_12 * b2;
    const double a = b1.dot(b1), b = -b1.dot(r2), c = r2.dot(r2);
    const double d = b1.dot(t_12), e = -r2.dot(t_12);
    const double det = a * c - b * b;
    parallaxRad = std::acos(std::min(1.0, std::max(-1.0, b1.dot(r2) / std::sqrt(a * c))));
    if (det < 1e-12) return false;
    const double s = (d * c - b * e) / det, u = (a * e - b * d) / det;
    if (!(s > 0 && u > 0)) return false;
    const Vec3d mid = 0.5 * (s * b1 + t_12 + u * r2);
    depth1 = norm(mid);
    return std::isfinite(depth1);
}

}  // namespace omnivo
}  // namespace cv
