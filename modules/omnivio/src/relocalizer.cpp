// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "relocalizer.hpp"

#include <opencv2/features2d.hpp>

namespace cv {
namespace omnivio {
namespace detail {

namespace {

const int kOrbFeatures = 2000;     // ORB corners per image (a 320 x 320 omni image has ~1000 at the default)
const int kOrbFastThreshold = 10;  // near the tracker's FAST threshold, so that most map pixels have an ORB corner
const int kOrbPatch = 31;
const float kMapKeypointPx = 3.0f;  // an ORB corner of the map image this close to a map pixel describes its point
const float kGateFraction = 0.15f;  // matches within this fraction of the image width of the prediction
const int kMaxHamming = 64;         // of 256 bits
const double kRatio = 0.8;          // best / second best Hamming distance within the gate

/** Index of the keypoint nearest to px within maxDistance, or -1. */
int nearestKeypoint(const std::vector<KeyPoint>& keypoints, const Point2f& px, float maxDistance) {
    int best = -1;
    float bestD2 = maxDistance * maxDistance;
    for (size_t k = 0; k < keypoints.size(); ++k) {
        const Point2f d = keypoints[k].pt - px;
        const float d2 = d.dot(d);
        if (d2 <= bestD2) {
            bestD2 = d2;
            best = (int)k;
        }
    }
    return best;
}

}  // namespace

Relocalizer::Relocalizer(const CameraModel& camera, double thresholdRad, double sigmaRad, int minInliers,
                         int iterations)
    : camera_(camera),
      thresholdRad_(thresholdRad),
      sigmaRad_(sigmaRad),
      minInliers_(minInliers),
      iterations_(iterations),
      orb_(ORB::create(kOrbFeatures, 1.2f, 8, kOrbPatch, 0, 2, ORB::HARRIS_SCORE, kOrbPatch, kOrbFastThreshold)) {
    if (!(thresholdRad > 0 && thresholdRad < CV_PI / 2))
        CV_Error_(Error::StsBadArg, ("Relocalizer: thresholdRad must be in (0, pi/2), got %g", thresholdRad));
    if (!(sigmaRad > 0 && std::isfinite(sigmaRad)))
        CV_Error_(Error::StsBadArg, ("Relocalizer: sigmaRad must be finite and > 0, got %g", sigmaRad));
    if (minInliers < 6) CV_Error_(Error::StsBadArg, ("Relocalizer: minInliers must be >= 6, got %d", minInliers));
    if (iterations < 1) CV_Error_(Error::StsBadArg, ("Relocalizer: iterations must be >= 1, got %d", iterations));
}

const Mat& Relocalizer::grey(const Mat& image, Mat& buffer) const {
    if (image.empty() || image.size() != camera_.imageSize() || (image.type() != CV_8UC1 && image.type() != CV_8UC3))
        CV_Error_(Error::StsBadArg, ("Relocalizer: image must be CV_8UC1 or CV_8UC3 of the camera's size %dx%d",
                                     camera_.imageSize().width, camera_.imageSize().height));
    if (image.type() == CV_8UC1) return image;
    cvtColor(image, buffer, COLOR_BGR2GRAY);
    return buffer;
}

void Relocalizer::remember(double t, const Mat& image, const std::vector<Point2f>& pixels,
                           const std::vector<Vec3d>& points) {
    if (pixels.size() != points.size())
        CV_Error_(Error::StsBadArg,
                  ("Relocalizer::remember: pixels has %zu entries, points %zu", pixels.size(), points.size()));
    mapTime_ = t;
    // ORB's own corners (multi-scale, oriented by the detector) stand for the map pixels they are nearest to:
    // descriptors computed at the tracker's level-0 pixels matched fewer (tuning seed 22 after its blackout: 4-9
    // matches per frame against 8-12).
    orb_->detectAndCompute(grey(image, currentGrey_), noArray(), keypoints_, descriptors_);
    points_.clear();
    mapDescriptors_.create((int)pixels.size(), descriptors_.cols > 0 ? descriptors_.cols : 32, CV_8U);
    for (size_t i = 0; i < pixels.size(); ++i) {
        const int k = nearestKeypoint(keypoints_, pixels[i], kMapKeypointPx);
        if (k < 0) continue;
        descriptors_.row(k).copyTo(mapDescriptors_.row((int)points_.size()));
        points_.push_back(points[i]);
    }
}

/** The map points with an image at the predicted pose (visible_) and their predicted pixels (to_). */
void Relocalizer::predictPixels(const StampedPose& predicted) {
    const Matx33d R_CW = predicted.rotation().t();
    const Rect inside(Point(), camera_.imageSize());
    visible_.clear();
    to_.clear();
    for (size_t i = 0; i < points_.size(); ++i) {
        Point2d px;
        if (!camera_.project(R_CW * (points_[i] - predicted.position), px) || !inside.contains(Point(px))) continue;
        visible_.push_back((int)i);
        to_.push_back(Point2f(px));
    }
}

/** Each visible map point's descriptor against the image's ORB corners within the gate around its prediction:
    the best if it is close enough and clearly better than the second; the bearings and points of the matches. */
void Relocalizer::matchByDescriptor(const Mat& image) {
    bearings_.clear();
    matchedPoints_.clear();
    if (visible_.empty()) return;
    orb_->detectAndCompute(image, noArray(), keypoints_, descriptors_);
    const float gate = kGateFraction * camera_.imageSize().width;
    for (size_t v = 0; v < visible_.size(); ++v) {
        const Mat wanted = mapDescriptors_.row(visible_[v]);
        int best = -1;
        double bestDistance = 1e9, secondDistance = 1e9;
        for (size_t k = 0; k < keypoints_.size(); ++k) {
            const Point2f d = keypoints_[k].pt - to_[v];
            if (d.dot(d) > gate * gate) continue;
            const double h = cv::norm(wanted, descriptors_.row((int)k), NORM_HAMMING);
            if (h < bestDistance) {
                secondDistance = bestDistance;
                bestDistance = h;
                best = (int)k;
            } else if (h < secondDistance) {
                secondDistance = h;
            }
        }
        Vec3d b;
        if (best < 0 || bestDistance > kMaxHamming || bestDistance > kRatio * secondDistance ||
            !camera_.unproject(Point2d(keypoints_[best].pt), b))
            continue;
        bearings_.push_back(b);
        matchedPoints_.push_back(points_[visible_[v]]);
    }
}

bool Relocalizer::relocalize(const Mat& image, const StampedPose& predicted, Relocalization& out) {
    out = Relocalization();
    const Mat& g = grey(image, currentGrey_);
    if (!hasMap()) return false;
    predictPixels(predicted);
    out.predicted = (int)visible_.size();
    matchByDescriptor(g);
    out.matched = (int)bearings_.size();
    if (out.matched < std::max(minInliers_, 4)) return false;
    if (!estimateAbsolutePose(bearings_, matchedPoints_, thresholdRad_, sigmaRad_, iterations_, out.pose)) return false;
    if (out.pose.inlierCount < minInliers_ || 2 * out.pose.inlierCount < out.matched) return false;
    return true;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
