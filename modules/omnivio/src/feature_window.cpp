// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "feature_window.hpp"

namespace cv {
namespace omnivio {
namespace detail {

void FeatureWindow::reset(int maxFeatures, int windowLength, bool keepAnchors) {
    capacity_ = maxFeatures;
    windowLength_ = windowLength;
    keepAnchors_ = keepAnchors;
    frames.clear();
    frames.reserve(windowLength + 1);
    features.clear();
    features.reserve(maxFeatures);
    next_.clear();
    next_.reserve(maxFeatures);
    angles_.reserve(maxFeatures);
}

void FeatureWindow::popNewestFrame() {
    CV_Assert(!frames.empty());
    const int k = (int)frames.size() - 1;
    size_t out = 0;
    for (size_t i = 0; i < features.size(); ++i) {
        WindowFeature& f = features[i];
        if (f.count > 0 && f.obs[f.count - 1].frame == k) --f.count;
        if (f.count == 0 || (f.count == 1 && f.obs[0].frame == WindowFeature::kAnchorOutside)) continue;
        if (out != i) features[out] = f;
        ++out;
    }
    features.resize(out);
    frames.pop_back();
}

void FeatureWindow::dropOldestFrame() {
    CV_Assert(!frames.empty());
    size_t out = 0;
    for (size_t i = 0; i < features.size(); ++i) {
        WindowFeature& f = features[i];
        if (keepAnchors_ && f.obs[0].frame == 0) {
            f.anchorFrame = frames[0];
            f.obs[0].frame = WindowFeature::kAnchorOutside;
        } else if (f.count > 1 && f.obs[0].frame == WindowFeature::kAnchorOutside && f.obs[1].frame == 0) {
            for (int k = 2; k < f.count; ++k) f.obs[k - 1] = f.obs[k];
            --f.count;
        }
        if (f.obs[0].frame == WindowFeature::kAnchorOutside && f.count < 2) continue;  // seen nowhere in the window
        if (f.obs[0].frame == 0) {
            if (f.count < 2) continue;
            if (f.inverseDepth > 0) {
                // Keep the 3-D point: its depth along the next observation's ray.
                const Vec3d X = point(f);
                const WindowFrame& n = frames[f.obs[1].frame];
                const double d = (n.R * f.obs[1].bearing).dot(X - n.c);
                f.inverseDepth = d > 1e-6 ? 1.0 / d : 0.0;
            }
            for (int k = 1; k < f.count; ++k) f.obs[k - 1] = f.obs[k];
            --f.count;
        }
        for (int k = 0; k < f.count; ++k)
            if (f.obs[k].frame != WindowFeature::kAnchorOutside) --f.obs[k].frame;
        if (out != i) features[out] = f;
        ++out;
    }
    features.resize(out);
    frames.erase(frames.begin());
}

void FeatureWindow::removeOutliers(std::vector<int64>& ids) {
    ids.clear();
    size_t out = 0;
    for (size_t i = 0; i < features.size(); ++i) {
        if (features[i].outlier) {
            ids.push_back(features[i].id);
            continue;
        }
        if (out != i) features[out] = features[i];
        ++out;
    }
    features.resize(out);
}

double FeatureWindow::medianParallax(int i, int j) {
    angles_.clear();
    const Matx33d& Ri = frames[i].R;
    const Matx33d& Rj = frames[j].R;
    for (const WindowFeature& f : features) {
        const Vec3d* bi = nullptr;
        const Vec3d* bj = nullptr;
        for (int k = 0; k < f.count; ++k) {
            if (f.obs[k].frame == i) bi = &f.obs[k].bearing;
            if (f.obs[k].frame == j) bj = &f.obs[k].bearing;
        }
        if (!bi || !bj) continue;
        const double c = (Ri * *bi).dot(Rj * *bj);
        angles_.push_back(std::acos(std::min(1.0, std::max(-1.0, c))));
    }
    if (angles_.empty()) return 0;
    std::nth_element(angles_.begin(), angles_.begin() + angles_.size() / 2, angles_.end());
    return angles_[angles_.size() / 2];
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv
