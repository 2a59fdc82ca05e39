// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "absolute_pose.hpp"
#include "so3.hpp"

#include <Eigen/Core>
#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/absolute_pose/AbsolutePoseSacProblem.hpp>

namespace cv {
namespace omnivio {
namespace detail {

namespace {

using SacProblem = opengv::sac_problems::absolute_pose::AbsolutePoseSacProblem;

void checkInput(const std::vector<Vec3d>& bearings, const std::vector<Vec3d>& points, double thresholdRad,
                double sigmaRad, int maxIterations) {
    const char* caller = "estimateAbsolutePose";
    if (bearings.size() != points.size())
        CV_Error_(Error::StsBadArg,
                  ("%s: bearings has %zu entries, points %zu", caller, bearings.size(), points.size()));
    if (bearings.size() < 4)
        CV_Error_(Error::StsBadArg, ("%s: needs >= 4 correspondences, got %zu", caller, bearings.size()));
    if (!(thresholdRad > 0 && thresholdRad < CV_PI / 2))
        CV_Error_(Error::StsBadArg, ("%s: thresholdRad must be in (0, pi/2), got %g", caller, thresholdRad));
    if (!(sigmaRad > 0 && std::isfinite(sigmaRad)))
        CV_Error_(Error::StsBadArg, ("%s: sigmaRad must be finite and > 0, got %g", caller, sigmaRad));
    if (maxIterations < 1)
        CV_Error_(Error::StsBadArg, ("%s: maxIterations must be >= 1, got %d", caller, maxIterations));
    for (size_t i = 0; i < bearings.size(); ++i) {
        const double n = cv::norm(bearings[i]);
        if (!std::isfinite(n) || std::abs(n - 1) > 1e-6)
            CV_Error_(Error::StsBadArg, ("%s: bearings[%zu] is not a finite unit vector (norm %g)", caller, i, n));
        if (!std::isfinite(cv::norm(points[i])))
            CV_Error_(Error::StsBadArg, ("%s: points[%zu] is not finite", caller, i));
    }
}

/** The information of the inliers' bearings about the pose (rotation right perturbation, then the centre):
    J = P_f / |X_C| [ [X_C]x, -R^T ] with P_f the projector orthogonal to the bearing f. */
Matx66d poseInformation(const AbsolutePose& pose, const std::vector<Vec3d>& points) {
    Matx66d info = Matx66d::zeros();
    for (size_t i = 0; i < points.size(); ++i) {
        if (!pose.inliers[i]) continue;
        const Vec3d X_C = pose.R_WC.t() * (points[i] - pose.c_W);
        const double depth = cv::norm(X_C);
        if (!(depth > 1e-9)) continue;
        const Vec3d f = X_C * (1.0 / depth);
        const Matx33d P = (Matx33d::eye() - f * f.t()) * (1.0 / depth);
        const Matx33d Jr = P * skew(X_C), Jc = P * (-1.0 * pose.R_WC.t());
        Matx<double, 3, 6> J;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                J(r, c) = Jr(r, c);
                J(r, 3 + c) = Jc(r, c);
            }
        info += J.t() * J;
    }
    return info;
}

}  // namespace

bool estimateAbsolutePose(const std::vector<Vec3d>& bearings, const std::vector<Vec3d>& points, double thresholdRad,
                          double sigmaRad, int maxIterations, AbsolutePose& result) {
    checkInput(bearings, points, thresholdRad, sigmaRad, maxIterations);
    opengv::bearingVectors_t b(bearings.size());
    opengv::points_t X(points.size());
    for (size_t i = 0; i < bearings.size(); ++i) {
        b[i] = Eigen::Vector3d(bearings[i][0], bearings[i][1], bearings[i][2]);
        X[i] = Eigen::Vector3d(points[i][0], points[i][1], points[i][2]);
    }
    opengv::absolute_pose::CentralAbsoluteAdapter adapter(b, X);
    opengv::sac::Ransac<SacProblem> ransac;
    ransac.sac_model_ = std::make_shared<SacProblem>(adapter, SacProblem::KNEIP, /*randomSeed=*/false);
    ransac.threshold_ = 1.0 - std::cos(thresholdRad);
    ransac.max_iterations_ = maxIterations;
    result = AbsolutePose();
    result.inliers.assign(bearings.size(), 0);
    if (!ransac.computeModel() || ransac.inliers_.size() < 4) return false;
    adapter.sett(ransac.model_coefficients_.col(3));
    adapter.setR(ransac.model_coefficients_.block<3, 3>(0, 0));
    const opengv::transformation_t T = opengv::absolute_pose::optimize_nonlinear(adapter, ransac.inliers_);
    std::vector<int> inliers;
    ransac.sac_model_->selectWithinDistance(T, ransac.threshold_, inliers);
    for (int i : inliers) result.inliers[i] = 1;
    result.inlierCount = (int)inliers.size();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) result.R_WC(r, c) = T(r, c);
        result.c_W[r] = T(r, 3);
    }
    if (result.inlierCount < 4 || !std::isfinite(cv::norm(result.c_W))) return false;
    const Matx66d info = poseInformation(result, points);
    bool invertible = false;
    const Matx66d cov = info.inv(DECOMP_CHOLESKY, &invertible);
    if (!invertible) return false;  // degenerate geometry (all points on one ray, ...)
    result.covariance = cov * (sigmaRad * sigmaRad);
    return true;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
