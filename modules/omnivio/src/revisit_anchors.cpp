// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "revisit_anchors.hpp"
#include "option_check.hpp"
#include "so3.hpp"

namespace cv {
namespace omnivio {

void RevisitOptions::validate() const {
    const detail::OptionCheck check("RevisitOptions");
    check(maxAnchors >= 1 && maxAnchors <= 1000, "maxAnchors", maxAnchors, "in [1, 1000]");
    check.positive("anchorSpacing", anchorSpacing);
    check.positive("anchorMaxPositionSigma", anchorMaxPositionSigma);
    check.positive("anchorMaxRotationSigma", anchorMaxRotationSigma);
    check(anchorMinPoints >= 6, "anchorMinPoints", anchorMinPoints, ">= 6");
    check.positive("anchorWindowSeconds", anchorWindowSeconds);
    check.positive("nearDistance", nearDistance);
    check(nearAngleDeg > 0 && nearAngleDeg <= 180, "nearAngleDeg", nearAngleDeg, "in (0, 180]");
    check(minAnchorAgeSeconds >= 0 && std::isfinite(minAnchorAgeSeconds), "minAnchorAgeSeconds", minAnchorAgeSeconds,
          ">= 0");
    check(attemptInterval >= 1, "attemptInterval", attemptInterval, ">= 1");
    check(minInliers >= 6, "minInliers", minInliers, ">= 6");
    check.positive("covarianceScale", covarianceScale);
    check.positive("chi2Gate", chi2Gate);
}

namespace detail {

using omnieval::StampedPose;

namespace {

double rotationAngle(const Matx33d& A, const Matx33d& B) {
    Vec3d w;
    Rodrigues(A.t() * B, w);
    return cv::norm(w);
}

double largestSigma(const Matx66d& P, int first) {
    return std::sqrt(std::max(P(first, first), std::max(P(first + 1, first + 1), P(first + 2, first + 2))));
}

}  // namespace

Matx66d anchorCovarianceAt(const StampedPose& anchor, const Matx66d& anchorCovariance, const StampedPose& current) {
    // d(theta_current) = R_CW R_WA d(theta_anchor); d(c_current) = d(c_anchor) - [c_current - c_anchor]x R_WA d(theta).
    const Matx33d R_WA = anchor.rotation();
    const Matx33d toCurrent = current.rotation().t() * R_WA;
    const Matx33d lever = -skew(current.position - anchor.position) * R_WA;
    Matx66d J = Matx66d::zeros();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            J(i, j) = toCurrent(i, j);
            J(3 + i, j) = lever(i, j);
            J(3 + i, 3 + j) = i == j ? 1 : 0;
        }
    return J * anchorCovariance * J.t();
}

double poseNis(const StampedPose& predicted, const Matx66d& predictedCovariance, const Matx33d& R_WC, const Vec3d& c_W,
               const Matx66d& covariance) {
    Vec3d w;
    Rodrigues(predicted.rotation().t() * R_WC, w);
    const Vec3d dc = c_W - predicted.position;
    const Vec6d r(w[0], w[1], w[2], dc[0], dc[1], dc[2]);
    Matx66d Sinv;
    if (!(invert(predictedCovariance + covariance, Sinv, DECOMP_CHOLESKY) > 0))
        CV_Error(Error::StsBadArg, "poseNis: predictedCovariance + covariance is not positive definite");
    return (r.t() * Sinv * r)(0);
}

RevisitAnchors::RevisitAnchors(const CameraModel& camera, const RevisitOptions& options, double thresholdRad,
                               double sigmaRad, int iterations)
    : camera_(camera), options_(options), thresholdRad_(thresholdRad), sigmaRad_(sigmaRad), iterations_(iterations) {
    if (!options.enabled) return;  // unused: OmniVoOptions::validate() checks the options only when enabled
    options.validate();
    Relocalizer(camera, thresholdRad, sigmaRad, options.minInliers, iterations);  // its checks, before any anchor
}

bool RevisitAnchors::wantsAnchor(const StampedPose& camera, const Matx66d& covariance) const {
    if ((int)anchors_.size() >= options_.maxAnchors) return false;
    if (!anchors_.empty() && camera.t - anchors_[0].camera.t > options_.anchorWindowSeconds) return false;
    if (largestSigma(covariance, 3) > options_.anchorMaxPositionSigma) return false;
    if (largestSigma(covariance, 0) > options_.anchorMaxRotationSigma) return false;
    for (const Anchor& a : anchors_)
        if (cv::norm(a.camera.position - camera.position) < options_.anchorSpacing) return false;
    return true;
}

bool RevisitAnchors::addAnchor(const Mat& image, const StampedPose& camera, const Matx66d& covariance,
                               const std::vector<Point2f>& pixels, const std::vector<Vec3d>& points) {
    std::unique_ptr<Relocalizer> map(
        new Relocalizer(camera_, thresholdRad_, sigmaRad_, options_.minInliers, iterations_));
    map->remember(camera.t, image, pixels, points);
    if ((int)map->mapSize() < options_.anchorMinPoints) return false;
    anchors_.push_back(Anchor{camera, covariance, std::move(map)});
    stats_.anchors = (int)anchors_.size();
    return true;
}

int RevisitAnchors::nearAnchor(const StampedPose& predicted) const {
    const double maxAngle = options_.nearAngleDeg * CV_PI / 180;
    int best = -1;
    double bestDistance = options_.nearDistance;
    for (size_t i = 0; i < anchors_.size(); ++i) {
        const Anchor& a = anchors_[i];
        const double d = cv::norm(a.camera.position - predicted.position);
        if (predicted.t - a.camera.t < options_.minAnchorAgeSeconds || d > bestDistance) continue;
        if (rotationAngle(a.camera.rotation(), predicted.rotation()) > maxAngle) continue;
        best = (int)i;
        bestDistance = d;
    }
    return best;
}

bool RevisitAnchors::attemptDue(int64 frame) {
    if (frame - lastAttempt_ < options_.attemptInterval) return false;
    lastAttempt_ = frame;
    ++stats_.attempts;
    return true;
}

bool RevisitAnchors::relocalize(int anchor, const Mat& image, const StampedPose& predicted, RevisitMeasurement& out) {
    const Anchor& a = anchors_.at(anchor);
    Relocalization found;
    out = RevisitMeasurement();
    if (!a.map->relocalize(image, predicted, found)) return false;
    ++stats_.posed;
    out.anchor = anchor;
    out.R_WC = found.pose.R_WC;
    out.c_W = found.pose.c_W;
    out.inliers = found.pose.inlierCount;
    out.matched = found.matched;
    const StampedPose measured = StampedPose::fromRotation(predicted.t, out.c_W, out.R_WC);
    out.covariance =
        found.pose.covariance * options_.covarianceScale + anchorCovarianceAt(a.camera, a.covariance, measured);
    return true;
}

void RevisitAnchors::count(double nis, bool fused) {
    stats_.lastNis = nis;
    if (fused)
        ++stats_.accepted;
    else
        ++stats_.rejected;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
