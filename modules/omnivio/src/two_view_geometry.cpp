// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Two-view geometry on bearings: robust relative pose (OpenGV 5-point RANSAC) and midpoint triangulation.
#include "precomp.hpp"
#include "opencv2/omnivio/two_view_geometry.hpp"

#include <Eigen/Core>
#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/relative_pose/CentralRelativePoseSacProblem.hpp>

namespace cv {
namespace omnivio {

namespace {

void checkBearings(const std::vector<Vec3d>& b, const char* name, const char* caller) {
    for (size_t i = 0; i < b.size(); ++i) {
        const double n = norm(b[i]);
        if (!std::isfinite(n) || std::abs(n - 1) > 1e-6)
            CV_Error_(Error::StsBadArg, ("%s: %s[%zu] is not a finite unit vector (norm %g)", caller, name, i, n));
    }
}

opengv::bearingVectors_t toOpengv(const std::vector<Vec3d>& b) {
    opengv::bearingVectors_t out(b.size());
    for (size_t i = 0; i < b.size(); ++i) out[i] = Eigen::Vector3d(b[i][0], b[i][1], b[i][2]);
    return out;
}

}  // namespace

namespace {

void checkCorrespondences(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2, double thresholdRad,
                          const char* caller) {
    if (bearings1.size() != bearings2.size())
        CV_Error_(Error::StsBadArg,
                  ("%s: bearings1 has %zu entries, bearings2 %zu", caller, bearings1.size(), bearings2.size()));
    if (bearings1.size() < 8)
        CV_Error_(Error::StsBadArg, ("%s: needs >= 8 correspondences, got %zu", caller, bearings1.size()));
    if (!(thresholdRad > 0 && thresholdRad < CV_PI / 2))
        CV_Error_(Error::StsBadArg, ("%s: thresholdRad must be in (0, pi/2), got %g", caller, thresholdRad));
    checkBearings(bearings1, "bearings1", caller);
    checkBearings(bearings2, "bearings2", caller);
}

using SacProblem = opengv::sac_problems::relative_pose::CentralRelativePoseSacProblem;

/** Refines the model T on the given inliers (if there are >= 8), re-classifies all correspondences and writes
    the result. */
bool refineAndClassify(opengv::relative_pose::CentralRelativeAdapter& adapter, SacProblem& problem,
                       opengv::transformation_t T, const std::vector<int>& inliersIn, double threshold, size_t count,
                       RelativePose& result) {
    if ((int)inliersIn.size() >= 8) {
        adapter.sett12(T.col(3));
        adapter.setR12(T.block<3, 3>(0, 0));
        T = opengv::relative_pose::optimize_nonlinear(adapter, inliersIn);
    }
    std::vector<int> inliers;
    problem.selectWithinDistance(T, threshold, inliers);
    result.inliers.assign(count, 0);
    for (int i : inliers) result.inliers[i] = 1;
    result.inlierCount = (int)inliers.size();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) result.R_12(r, c) = T(r, c);
    const Eigen::Vector3d t = T.col(3).normalized();
    result.t_12 = Vec3d(t[0], t[1], t[2]);
    return result.inlierCount >= 8;
}

}  // namespace

bool estimateRelativePose(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2, double thresholdRad,
                          int maxIterations, RelativePose& result, bool refine) {
    checkCorrespondences(bearings1, bearings2, thresholdRad, "estimateRelativePose");
    if (maxIterations < 1)
        CV_Error_(Error::StsBadArg, ("estimateRelativePose: maxIterations must be >= 1, got %d", maxIterations));

    const opengv::bearingVectors_t b1 = toOpengv(bearings1), b2 = toOpengv(bearings2);
    opengv::relative_pose::CentralRelativeAdapter adapter(b1, b2);
    opengv::sac::Ransac<SacProblem> ransac;
    ransac.sac_model_ = std::make_shared<SacProblem>(adapter, SacProblem::STEWENIUS, /*randomSeed=*/false);
    ransac.threshold_ = 1.0 - std::cos(thresholdRad);
    ransac.max_iterations_ = maxIterations;
    const bool found = ransac.computeModel();

    result.inliers.assign(bearings1.size(), 0);
    result.inlierCount = 0;
    if (!found) return false;
    // Without the refinement: no inlier set is refined on (fewer than 8), the RANSAC model is re-classified as is.
    const std::vector<int> none;
    return refineAndClassify(adapter, *ransac.sac_model_, ransac.model_coefficients_, refine ? ransac.inliers_ : none,
                             ransac.threshold_, bearings1.size(), result);
}

bool refineRelativePose(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2, double thresholdRad,
                        RelativePose& result) {
    checkCorrespondences(bearings1, bearings2, thresholdRad, "refineRelativePose");
    if (result.inliers.size() != bearings1.size())
        CV_Error_(Error::StsBadArg, ("refineRelativePose: result.inliers has %zu flags for %zu correspondences",
                                     result.inliers.size(), bearings1.size()));
    const opengv::bearingVectors_t b1 = toOpengv(bearings1), b2 = toOpengv(bearings2);
    opengv::relative_pose::CentralRelativeAdapter adapter(b1, b2);
    SacProblem problem(adapter, SacProblem::STEWENIUS, /*randomSeed=*/false);
    opengv::transformation_t T;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) T(r, c) = result.R_12(r, c);
        T(r, 3) = result.t_12[r];
    }
    std::vector<int> inliers;
    for (size_t i = 0; i < result.inliers.size(); ++i)
        if (result.inliers[i]) inliers.push_back((int)i);
    return refineAndClassify(adapter, problem, T, inliers, 1.0 - std::cos(thresholdRad), bearings1.size(), result);
}

namespace {

/** Kabsch rotation over the pairs whose angle is at most maxAngle (all if maxAngle < 0). */
Matx33d bestRotation(const std::vector<Vec3d>& b1, const std::vector<Vec3d>& b2, const std::vector<double>& angles,
                     double maxAngle) {
    Matx33d M = Matx33d::zeros();
    for (size_t i = 0; i < b1.size(); ++i)
        if (maxAngle < 0 || angles[i] <= maxAngle) M += b1[i] * b2[i].t();
    Matx33d U, Vt;
    Matx31d w;
    SVD::compute(M, w, U, Vt);
    Matx33d D = Matx33d::eye();
    D(2, 2) = determinant(U * Vt) < 0 ? -1 : 1;
    return U * D * Vt;
}

void anglesAfter(const Matx33d& R, const std::vector<Vec3d>& b1, const std::vector<Vec3d>& b2,
                 std::vector<double>& angles) {
    angles.resize(b1.size());
    for (size_t i = 0; i < b1.size(); ++i) angles[i] = std::acos(std::min(1.0, std::max(-1.0, b1[i].dot(R * b2[i]))));
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

}  // namespace

double rotationOnlyResidual(const std::vector<Vec3d>& bearings1, const std::vector<Vec3d>& bearings2,
                            Matx33d* rotation) {
    if (bearings1.size() != bearings2.size())
        CV_Error_(Error::StsBadArg, ("rotationOnlyResidual: bearings1 has %zu entries, bearings2 %zu", bearings1.size(),
                                     bearings2.size()));
    if (bearings1.size() < 3)
        CV_Error_(Error::StsBadArg, ("rotationOnlyResidual: needs >= 3 pairs, got %zu", bearings1.size()));
    checkBearings(bearings1, "bearings1", "rotationOnlyResidual");
    checkBearings(bearings2, "bearings2", "rotationOnlyResidual");
    std::vector<double> angles;
    Matx33d R = bestRotation(bearings1, bearings2, angles, -1);
    anglesAfter(R, bearings1, bearings2, angles);
    R = bestRotation(bearings1, bearings2, angles, median(angles));
    anglesAfter(R, bearings1, bearings2, angles);
    if (rotation) *rotation = R;
    return median(angles);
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

}  // namespace omnivio
}  // namespace cv
