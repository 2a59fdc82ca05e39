// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// NEES of the EKF against a simulator's truth (issue #19), in the filter's error-state convention.
#include "precomp.hpp"
#include "opencv2/omnivio/ekf_consistency.hpp"
#include "opencv2/omnieval/consistency.hpp"
#include "opencv2/omnieval/rotation.hpp"

namespace cv {
namespace omnivio {

namespace {

void requireFiniteVec(const Vec3d& v, const char* what) {
    if (!detail::isFinite(v)) CV_Error_(Error::StsBadArg, ("ekfNees: %s must be finite", what));
}

/** The NEES of the error e over the rows/columns `index` of P (the block of a 16x16 covariance). */
double blockNees(const Mat& e, const Matx<double, 16, 16>& P, const std::vector<int>& index, const char* what) {
    const int n = (int)index.size();
    Mat C(n, n, CV_64F);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) C.at<double>(r, c) = P(index[r], index[c]);
    try {
        return omnieval::normalizedSquaredError(e, C);
    } catch (const cv::Exception& ex) {
        CV_Error_(Error::StsBadArg, ("ekfNees: the %s block of covariance: %s", what, ex.err.c_str()));
    }
}

}  // namespace

EkfNees ekfNees(const ImuEkfState& estimate, const Matx<double, 16, 16>& covariance, const Vec3d& truePosition,
                const Matx33d& trueRotation, const Vec3d& trueVelocity) {
    requireFiniteVec(estimate.p, "estimate.p");
    requireFiniteVec(estimate.v, "estimate.v");
    requireFiniteVec(truePosition, "truePosition");
    requireFiniteVec(trueVelocity, "trueVelocity");
    const double ortho = cv::norm(trueRotation.t() * trueRotation - Matx33d::eye(), NORM_INF);
    if (!(ortho < 1e-6) || !(cv::determinant(trueRotation) > 0))
        CV_Error_(Error::StsBadArg, ("ekfNees: trueRotation must be a rotation (orthogonality error %g)", ortho));
    const double qn = std::sqrt(estimate.q.dot(estimate.q));
    if (!(std::isfinite(qn) && qn > 1e-9))
        CV_Error(Error::StsBadArg, "ekfNees: estimate.q must be a finite non-zero quaternion");
    const Matx33d R_est = (estimate.q * (1.0 / qn)).toRotMat3x3();
    const Vec3d dp = truePosition - estimate.p, dv = trueVelocity - estimate.v;
    const Vec3d dtheta = omnieval::logSO3(R_est.t() * trueRotation);
    Mat e(9, 1, CV_64F);
    for (int i = 0; i < 3; ++i) {
        e.at<double>(i) = dp[i];
        e.at<double>(3 + i) = dv[i];
        e.at<double>(6 + i) = dtheta[i];
    }
    EkfNees out;
    out.position = blockNees(e.rowRange(0, 3), covariance, {0, 1, 2}, "position");
    out.velocity = blockNees(e.rowRange(3, 6), covariance, {3, 4, 5}, "velocity");
    out.attitude = blockNees(e.rowRange(6, 9), covariance, {6, 7, 8}, "attitude");
    out.pose = blockNees(e, covariance, {0, 1, 2, 3, 4, 5, 6, 7, 8}, "pose");
    out.positionError = cv::norm(dp);
    out.velocityError = cv::norm(dv);
    out.attitudeError = cv::norm(dtheta);
    return out;
}

}  // namespace omnivio
}  // namespace cv
