// Fixed-radius capsule fit to the seen points of the hand.
#include "precomp.hpp"
#include "opencv2/secperc/hand_model.hpp"

namespace cv {
namespace secperc {

double Capsule::distance(const cv::Vec3d& p) const {
    const cv::Vec3d ab = b - a;
    const double len2 = ab.dot(ab);
    const double t = len2 > 0 ? std::min(1.0, std::max(0.0, (p - a).dot(ab) / len2)) : 0.0;
    return cv::norm(p - (a + t * ab)) - radius;
}

namespace {

/** Mean and principal direction (unit) of the points. */
void principalAxis(const std::vector<cv::Vec3f>& points, cv::Vec3d& mean, cv::Vec3d& axis) {
    mean = cv::Vec3d(0, 0, 0);
    for (const cv::Vec3f& p : points) mean += cv::Vec3d(p);
    mean *= 1.0 / points.size();
    cv::Matx33d cov = cv::Matx33d::zeros();
    for (const cv::Vec3f& p : points) {
        const cv::Vec3d d = cv::Vec3d(p) - mean;
        cov += d * d.t();
    }
    cv::Mat values, vectors;
    cv::eigen(cv::Mat(cov), values, vectors);  // descending: row 0 is the principal direction
    axis = cv::Vec3d(vectors.at<double>(0, 0), vectors.at<double>(0, 1), vectors.at<double>(0, 2));
}

/** Two unit vectors spanning the plane across @p axis. */
void planeAcross(const cv::Vec3d& axis, cv::Vec3d& u, cv::Vec3d& v) {
    const cv::Vec3d helper = std::abs(axis[0]) < 0.9 ? cv::Vec3d(1, 0, 0) : cv::Vec3d(0, 1, 0);
    u = cv::normalize(axis.cross(helper));
    v = axis.cross(u);
}

}  // namespace

Capsule fitCapsule(const std::vector<cv::Vec3f>& points, double radius) {
    if (!(radius > 0) || !std::isfinite(radius))
        CV_Error(cv::Error::StsBadArg, cv::format("fitCapsule: radius must be positive and finite, got %g", radius));
    if (points.size() < 10)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("fitCapsule: points has %d points, at least 10 are needed", (int)points.size()));
    for (const cv::Vec3f& p : points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            CV_Error(cv::Error::StsBadArg, "fitCapsule: points holds a non-finite point");
    cv::Vec3d mean, axis, u, v;
    principalAxis(points, mean, axis);
    planeAcross(axis, u, v);
    // across the axis the seen points lie on an arc facing the camera; the mean of a half circle lies
    // 2r/pi in front of its centre, so start that far behind the mean along the viewing ray
    const cv::Vec3d ray = cv::normalize(mean);
    cv::Vec2d behind(ray.dot(u), ray.dot(v));
    const double across = cv::norm(behind);
    cv::Vec2d centre = across > 1e-9 ? behind * (2 * radius / CV_PI / across) : cv::Vec2d(0, 0);
    std::vector<cv::Vec2d> q(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const cv::Vec3d d = cv::Vec3d(points[i]) - mean;
        q[i] = cv::Vec2d(d.dot(u), d.dot(v));
    }
    // fixed-radius circle fit: the centre that best explains every point as centre + radius * its direction
    for (int it = 0; it < 30; ++it) {
        cv::Vec2d next(0, 0);
        for (const cv::Vec2d& p : q) {
            const cv::Vec2d d = p - centre;
            const double n = cv::norm(d);
            next += n > 1e-12 ? p - d * (radius / n) : p;
        }
        next *= 1.0 / q.size();
        const bool settled = cv::norm(next - centre) < 1e-7;
        centre = next;
        if (settled) break;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const cv::Vec3f& p : points) {
        const double t = (cv::Vec3d(p) - mean).dot(axis);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    // the caps: the axis ends a radius inside the extent (a short view collapses it to its middle)
    const double mid = 0.5 * (lo + hi), half = std::max(0.0, 0.5 * (hi - lo) - radius);
    const cv::Vec3d c = mean + centre[0] * u + centre[1] * v;
    Capsule cap;
    cap.a = c + (mid - half) * axis;
    cap.b = c + (mid + half) * axis;
    cap.radius = radius;
    return cap;
}

}  // namespace secperc
}  // namespace cv
