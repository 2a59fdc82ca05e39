// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// FAST corners + pyramidal Lucas-Kanade tracks on the raw omni image (thesis 2.2.3, "Feature Set").
#include "precomp.hpp"
#include "opencv2/omnivio/feature_tracker.hpp"
#include "affine_patch_refiner.hpp"
#include "option_check.hpp"
#include <opencv2/features2d.hpp>
#include <opencv2/video/tracking.hpp>

namespace cv {
namespace omnivio {

namespace {

double millisecondsSince(int64 start) { return 1000.0 * double(getTickCount() - start) / getTickFrequency(); }

bool insideMask(const Mat& mask, const Point2f& p) {
    if (!(p.x >= 0 && p.y >= 0)) return false;  // also rejects NaN
    const int x = cvRound(p.x), y = cvRound(p.y);
    return x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) != 0;
}

}  // namespace

void FeatureTrackerOptions::validate() const {
    const detail::OptionCheck requireOption("FeatureTrackerOptions");
    requireOption(maxFeatures > 0 && maxFeatures <= kMaxFeatures, "maxFeatures", maxFeatures,
                  "in [1, kMaxFeatures=65536]");
    requireOption(gridCols > 0 && gridCols <= kMaxGridCells, "gridCols", gridCols, "in [1, kMaxGridCells=256]");
    requireOption(gridRows > 0 && gridRows <= kMaxGridCells, "gridRows", gridRows, "in [1, kMaxGridCells=256]");
    requireOption(fastThreshold >= 1 && fastThreshold <= 255, "fastThreshold", fastThreshold, "in [1, 255]");
    requireOption(minDistance >= 0, "minDistance", minDistance, ">= 0");
    requireOption(replenishRatio > 0 && replenishRatio <= 1, "replenishRatio", replenishRatio, "in (0, 1]");
    requireOption(crowdDistance >= 0 && crowdDistance <= minDistance, "crowdDistance", crowdDistance,
                  "in [0, minDistance]");
    requireOption(lkWindow.width >= 3 && lkWindow.width <= kMaxLkWindow, "lkWindow.width", lkWindow.width,
                  "in [3, kMaxLkWindow=255]");
    requireOption(lkWindow.height >= 3 && lkWindow.height <= kMaxLkWindow, "lkWindow.height", lkWindow.height,
                  "in [3, kMaxLkWindow=255]");
    requireOption(pyramidLevels >= 0 && pyramidLevels <= 8, "pyramidLevels", pyramidLevels, "in [0, 8]");
    requireOption(backwardLevels >= -1 && backwardLevels <= 8, "backwardLevels", backwardLevels, "in [-1, 8]");
    requireOption(predictionLevels >= -1 && predictionLevels <= 8, "predictionLevels", predictionLevels, "in [-1, 8]");
    requireOption(lkMaxIterations > 0, "lkMaxIterations", lkMaxIterations, "> 0");
    requireOption(lkEpsilon > 0 && std::isfinite(lkEpsilon), "lkEpsilon", lkEpsilon, "finite and > 0");
    requireOption(maxForwardBackwardError > 0 && std::isfinite(maxForwardBackwardError), "maxForwardBackwardError",
                  maxForwardBackwardError, "finite and > 0");
    requireOption(maxPatchError > 0 && !std::isnan(maxPatchError), "maxPatchError", maxPatchError, "> 0");
    requireOption(borderMargin >= 0, "borderMargin", borderMargin, ">= 0");
    requireOption(refineHalfWindow == 0 || (refineHalfWindow >= 2 && refineHalfWindow <= 20), "refineHalfWindow",
                  refineHalfWindow, "0 (off) or in [2, 20]");
    requireOption(refineMaxIterations > 0, "refineMaxIterations", refineMaxIterations, "> 0");
    requireOption(refineMaxDeformation > 0 && std::isfinite(refineMaxDeformation), "refineMaxDeformation",
                  refineMaxDeformation, "finite and > 0");
    requireOption(refineMaxError > 0 && std::isfinite(refineMaxError), "refineMaxError", refineMaxError,
                  "finite and > 0");
    requireOption(refineDeformationPrior >= 0 && std::isfinite(refineDeformationPrior), "refineDeformationPrior",
                  refineDeformationPrior, "finite and >= 0");
    requireOption(refineMaxShift > 0 && std::isfinite(refineMaxShift), "refineMaxShift", refineMaxShift,
                  "finite and > 0");
}

FeatureTracker::FeatureTracker(const FeatureTrackerOptions& options, const Mat& mask) : options_(options) {
    options_.validate();
    if (!mask.empty()) {
        if (mask.type() != CV_8UC1)
            CV_Error_(Error::StsBadArg,
                      ("FeatureTracker: mask must be CV_8UC1, got %s", typeToString(mask.type()).c_str()));
        setMask(mask);
    }
    features_.reserve(options_.maxFeatures);
    velocity_.reserve(options_.maxFeatures);
    passIndex_.reserve(options_.maxFeatures);
    acceptedPoints_.reserve(options_.maxFeatures);
    pointNext_.reserve(options_.maxFeatures);
    slot_.reserve(options_.maxFeatures);
    if (options_.refineHalfWindow > 0) {
        detail::AffinePatchRefiner::Params p;
        p.halfWindow = options_.refineHalfWindow;
        p.maxIterations = options_.refineMaxIterations;
        p.maxDeformation = float(options_.refineMaxDeformation);
        p.maxError = float(options_.refineMaxError);
        p.maxShift = float(options_.refineMaxShift);
        p.deformationPrior = options_.refineDeformationPrior;
        refiner_ = makePtr<detail::AffinePatchRefiner>();
        refiner_->configure(p, options_.maxFeatures);
    }
}

void FeatureTracker::setMask(const Mat& mask) {
    // The image border counts as mask border too (constant 0 outside), so corners keep borderMargin from it.
    const int m = options_.borderMargin;
    Mat eroded;
    if (m > 0) {
        const Mat disk = getStructuringElement(MORPH_ELLIPSE, Size(2 * m + 1, 2 * m + 1));
        erode(mask != 0, eroded, disk, Point(-1, -1), 1, BORDER_CONSTANT, Scalar(0));
    } else {
        eroded = mask != 0;
    }
    const Rect area = boundingRect(eroded);
    if (area.empty())
        CV_Error_(Error::StsBadArg, ("FeatureTracker: no valid mask pixel is left after eroding the %dx%d mask by "
                                     "borderMargin = %d px",
                                     mask.cols, mask.rows, m));
    size_ = mask.size();  // only now: a rejected mask or first frame leaves the tracker unconfigured
    eroded_ = eroded;
    validMask_ = mask != 0;
    area_ = area;
    const int buckets = options_.gridCols * options_.gridRows;
    bucketValid_.assign(buckets, 0);
    bucketCount_.assign(buckets, 0);
    int valid = 0;
    for (int b = 0; b < buckets; ++b) {
        const Rect cell = bucketRect(b);
        const bool has = !cell.empty() && countNonZero(eroded_(cell)) > 0;
        bucketValid_[b] = has;
        valid += has;
    }
    bucketQuota_ = (options_.maxFeatures + std::max(valid, 1) - 1) / std::max(valid, 1);

    distanceCell_ = std::max(options_.minDistance, 1);
    distanceGridSize_ =
        Size((size_.width + distanceCell_ - 1) / distanceCell_, (size_.height + distanceCell_ - 1) / distanceCell_);
    cellHead_.assign(size_t(distanceGridSize_.area()), -1);
}

Rect FeatureTracker::bucketRect(int bucket) const {
    const int r = bucket / options_.gridCols, c = bucket % options_.gridCols;
    const int x0 = area_.x + c * area_.width / options_.gridCols;
    const int x1 = area_.x + (c + 1) * area_.width / options_.gridCols;
    const int y0 = area_.y + r * area_.height / options_.gridRows;
    const int y1 = area_.y + (r + 1) * area_.height / options_.gridRows;
    return Rect(x0, y0, x1 - x0, y1 - y0);
}

int FeatureTracker::bucketOf(const Point2f& pixel) const {
    CV_Assert(!area_.empty());
    const int c = int((pixel.x - area_.x) * options_.gridCols / area_.width);
    const int r = int((pixel.y - area_.y) * options_.gridRows / area_.height);
    return std::min(std::max(r, 0), options_.gridRows - 1) * options_.gridCols +
           std::min(std::max(c, 0), options_.gridCols - 1);
}

void FeatureTracker::convertInput(const Mat& image) {
    if (image.empty()) CV_Error(Error::StsBadArg, "FeatureTracker::track: image is empty");
    if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
        CV_Error_(Error::StsUnsupportedFormat, ("FeatureTracker::track: image must be CV_8UC1 or CV_8UC3, got %s",
                                                typeToString(image.type()).c_str()));
    if (size_.empty()) {
        setMask(Mat(image.size(), CV_8UC1, Scalar(255)));
    } else if (image.size() != size_) {
        CV_Error_(Error::StsBadSize, ("FeatureTracker::track: image is %dx%d, expected %dx%d (mask or first frame)",
                                      image.cols, image.rows, size_.width, size_.height));
    }
    if (image.type() == CV_8UC3) {
        cvtColor(image, converted_, COLOR_BGR2GRAY);
        gray_ = converted_;
    } else {
        gray_ = image;  // no copy: used in this call only (the kept pyramid copies its level 0)
    }
}

const std::vector<TrackedFeature>& FeatureTracker::track(const Mat& image) {
    convertInput(image);
    stats_ = TrackerFrameStats();
    const int64 flowStart = getTickCount();
    // Level 0 is copied (tryReuseInputImage = false) so the kept pyramid never aliases gray_ or the caller's image.
    buildOpticalFlowPyramid(gray_, currPyramid_, options_.lkWindow, options_.pyramidLevels, true, BORDER_REFLECT_101,
                            BORDER_CONSTANT, false);
    if (hasPrevious_ && !features_.empty()) {
        trackIntoCurrent();
        dropCrowdedTracks();
    }
    stats_.flowMs = millisecondsSince(flowStart);

    if (features_.size() < options_.replenishRatio * options_.maxFeatures) {
        const int64 detectStart = getTickCount();
        detect();
        stats_.detectMs = millisecondsSince(detectStart);
    }
    std::swap(prevPyramid_, currPyramid_);  // the next build reuses the old previous buffers
    hasPrevious_ = true;
    gray_.release();  // drop the reference to the caller's image
    return features_;
}

void FeatureTracker::trackIntoCurrent() {
    const int n = int(features_.size());
    verdict_.assign(n, LOST_FLOW);
    newPixel_.resize(n);
    passIndex_.resize(n);
    for (int i = 0; i < n; ++i) passIndex_[i] = i;
    const bool predict = options_.predictionLevels >= 0;
    flowPass(predict);
    if (predict) {
        // Tracks the short predicted search lost get the full search (a jerk, a dropped frame, a new track).
        passIndex_.clear();
        for (int i = 0; i < n; ++i)
            if (verdict_[i] != TRACK_OK) passIndex_.push_back(i);
        if (!passIndex_.empty()) flowPass(false);
    }
    int kept = 0;
    for (int i = 0; i < n; ++i) {
        if (verdict_[i] != TRACK_OK && refiner_) refiner_->release(slot_[i]);
        switch (verdict_[i]) {
            case LOST_FLOW:
                ++stats_.lostFlow;
                continue;
            case LOST_FORWARD_BACKWARD:
                ++stats_.lostForwardBackward;
                continue;
            case LOST_PATCH:
                ++stats_.lostPatchError;
                continue;
            case LOST_MASK:
                ++stats_.lostMask;
                continue;
            default:
                break;
        }
        const Point2f old = features_[i].pixel;
        features_[kept] = features_[i];
        slot_[kept] = slot_[i];
        features_[kept].pixel = newPixel_[i];
        ++features_[kept].age;
        refineTrack(kept);
        velocity_[kept] = features_[kept].pixel - old;
        ++kept;
    }
    for (int i = kept; i < n; ++i) slot_[i] = -1;  // moved or released above
    features_.resize(kept);                        // order (increasing id) is kept
    velocity_.resize(kept);
    slot_.resize(kept);
    stats_.tracked = kept;
}

void FeatureTracker::flowPass(bool predicted) {
    const size_t m = passIndex_.size();
    prevPoints_.resize(m);
    nextPoints_.resize(m);
    for (size_t j = 0; j < m; ++j) {
        prevPoints_[j] = features_[passIndex_[j]].pixel;
        nextPoints_[j] = prevPoints_[j] + velocity_[passIndex_[j]];  // initial guess, used if predicted
    }
    const TermCriteria criteria(TermCriteria::COUNT | TermCriteria::EPS, options_.lkMaxIterations, options_.lkEpsilon);
    const int forwardLevels =
        predicted ? std::min(options_.predictionLevels, options_.pyramidLevels) : options_.pyramidLevels;
    calcOpticalFlowPyrLK(prevPyramid_, currPyramid_, prevPoints_, nextPoints_, status_, flowError_, options_.lkWindow,
                         forwardLevels, criteria, predicted ? OPTFLOW_USE_INITIAL_FLOW : 0);
    if (options_.backwardLevels < 0) {
        // Full check: the backward search starts where the forward one ended (no initial flow). Started at the
        // true origin it tends to settle back there and passes more wrong matches (Kalal et al., FB error).
        calcOpticalFlowPyrLK(currPyramid_, prevPyramid_, nextPoints_, backPoints_, backStatus_, backError_,
                             options_.lkWindow, options_.pyramidLevels, criteria);
    } else {
        // Cheap check: start at the origin, search only the finest backwardLevels levels.
        backPoints_.assign(prevPoints_.begin(), prevPoints_.end());
        calcOpticalFlowPyrLK(currPyramid_, prevPyramid_, nextPoints_, backPoints_, backStatus_, backError_,
                             options_.lkWindow, std::min(options_.backwardLevels, options_.pyramidLevels), criteria,
                             OPTFLOW_USE_INITIAL_FLOW);
    }
    const float maxFb2 = float(options_.maxForwardBackwardError * options_.maxForwardBackwardError);
    for (size_t j = 0; j < m; ++j) {
        const Point2f d = backPoints_[j] - prevPoints_[j];
        uchar& verdict = verdict_[passIndex_[j]];
        if (!status_[j] || !backStatus_[j])
            verdict = LOST_FLOW;
        else if (!(d.dot(d) <= maxFb2))
            verdict = LOST_FORWARD_BACKWARD;
        else if (!(flowError_[j] <= options_.maxPatchError))
            verdict = LOST_PATCH;
        else if (!insideMask(eroded_, nextPoints_[j]))
            verdict = LOST_MASK;
        else
            verdict = TRACK_OK;
        newPixel_[passIndex_[j]] = nextPoints_[j];
    }
}

void FeatureTracker::refineTrack(int i) {
    const int slot = slot_[i];
    if (!refiner_ || slot < 0) return;
    const int64 start = getTickCount();
    Point2f p = features_[i].pixel;
    const bool wasAnchored = refiner_->anchored(slot);
    detail::AffinePatchRefiner::Outcome outcome = refiner_->refine(slot, gray_, p, stats_.refineIterations);
    if (outcome != detail::AffinePatchRefiner::FAILED && !insideMask(eroded_, p))
        outcome = detail::AffinePatchRefiner::FAILED;  // keep the flow's position, which passed the mask check
    if (outcome != detail::AffinePatchRefiner::FAILED) {
        features_[i].pixel = p;
        ++stats_.refined;
    }
    if (outcome != detail::AffinePatchRefiner::REFINED) {
        stats_.reanchored += wasAnchored;
        refiner_->anchor(slot, gray_, validMask_, features_[i].pixel);
    }
    stats_.refineMs += millisecondsSince(start);
}

void FeatureTracker::anchorTrack(int i) {
    if (!refiner_) return;
    const int64 start = getTickCount();
    slot_[i] = refiner_->acquire();
    if (slot_[i] >= 0) refiner_->anchor(slot_[i], gray_, validMask_, features_[i].pixel);
    stats_.refineMs += millisecondsSince(start);
}

void FeatureTracker::clearDistanceGrid() {
    std::fill(cellHead_.begin(), cellHead_.end(), -1);
    acceptedPoints_.clear();
    pointNext_.clear();
}

void FeatureTracker::dropCrowdedTracks() {
    const int n = int(features_.size());
    if (options_.crowdDistance == 0 || n < 2) return;
    // Longest tracks first (ties: older id): they carry the most parallax and the estimator's depths.
    ageOrder_.resize(n);
    for (int i = 0; i < n; ++i) ageOrder_[i] = i;
    std::stable_sort(ageOrder_.begin(), ageOrder_.end(),
                     [this](int a, int b) { return features_[a].age > features_[b].age; });
    clearDistanceGrid();
    verdict_.assign(n, LOST_CROWDED);
    for (int i : ageOrder_) {
        if (!farFromOthers(features_[i].pixel, options_.crowdDistance)) continue;
        insertIntoDistanceGrid(features_[i].pixel);
        verdict_[i] = TRACK_OK;
    }
    int kept = 0;
    for (int i = 0; i < n; ++i) {
        if (verdict_[i] != TRACK_OK) {
            if (refiner_) refiner_->release(slot_[i]);
            continue;
        }
        features_[kept] = features_[i];
        velocity_[kept] = velocity_[i];
        slot_[kept++] = slot_[i];
    }
    stats_.lostCrowded = n - kept;
    stats_.tracked = kept;
    features_.resize(kept);  // order (increasing id) is kept
    velocity_.resize(kept);
    slot_.resize(kept);
}

void FeatureTracker::indexLiveTracks() {
    clearDistanceGrid();
    std::fill(bucketCount_.begin(), bucketCount_.end(), 0);
    for (const TrackedFeature& f : features_) {
        insertIntoDistanceGrid(f.pixel);
        ++bucketCount_[bucketOf(f.pixel)];
    }
}

void FeatureTracker::insertIntoDistanceGrid(const Point2f& p) {
    const int cx = std::min(std::max(int(p.x) / distanceCell_, 0), distanceGridSize_.width - 1);
    const int cy = std::min(std::max(int(p.y) / distanceCell_, 0), distanceGridSize_.height - 1);
    int& head = cellHead_[cy * distanceGridSize_.width + cx];
    pointNext_.push_back(head);
    head = int(acceptedPoints_.size());
    acceptedPoints_.push_back(p);
}

bool FeatureTracker::farFromOthers(const Point2f& p, int distance) const {
    if (distance == 0) return true;
    const float min2 = float(distance) * float(distance);
    const int cx = int(p.x) / distanceCell_, cy = int(p.y) / distanceCell_;
    // Cells are minDistance >= distance wide, so every point closer than distance is in the 3x3 cells around p.
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, distanceGridSize_.height - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, distanceGridSize_.width - 1); ++x)
            for (int k = cellHead_[y * distanceGridSize_.width + x]; k >= 0; k = pointNext_[k]) {
                const Point2f d = acceptedPoints_[k] - p;
                if (d.dot(d) < min2) return false;
            }
    return true;
}

void FeatureTracker::collectCorners(const Rect& roi, int threshold, std::vector<KeyPoint>& corners) {
    // FAST skips 3 px at the border of its input: widen the region by 3 px so corners at its edge count.
    const Rect wide = Rect(roi.x - 3, roi.y - 3, roi.width + 6, roi.height + 6) & Rect(Point(0, 0), size_);
    FAST(gray_(wide), fastScratch_, threshold, true, FastFeatureDetector::TYPE_9_16);
    for (const KeyPoint& k : fastScratch_) {
        const Point2f p = k.pt + Point2f(float(wide.x), float(wide.y));
        if (!roi.contains(Point(cvRound(p.x), cvRound(p.y))) || !insideMask(eroded_, p)) continue;
        corners.push_back(k);
        corners.back().pt = p;
    }
}

void FeatureTracker::sortByResponse(std::vector<KeyPoint>& corners) {
    std::sort(corners.begin(), corners.end(),
              [](const KeyPoint& a, const KeyPoint& b) { return a.response > b.response; });
}

int FeatureTracker::acceptCorners(std::vector<KeyPoint>& corners, int need, bool useQuota, int onlyBucket) {
    int accepted = 0;
    for (KeyPoint& k : corners) {
        if (accepted == need) break;
        if (k.class_id == -2) continue;  // taken in an earlier pass
        const int b = bucketOf(k.pt);
        if ((useQuota && bucketCount_[b] >= bucketQuota_) || (onlyBucket >= 0 && b != onlyBucket)) continue;
        if (!farFromOthers(k.pt, options_.minDistance)) continue;
        k.class_id = -2;
        insertIntoDistanceGrid(k.pt);
        ++bucketCount_[b];
        TrackedFeature f;
        f.id = nextId_++;
        f.pixel = k.pt;
        f.age = 1;
        features_.push_back(f);
        velocity_.push_back(Point2f(0, 0));
        slot_.push_back(-1);
        anchorTrack(int(features_.size()) - 1);
        ++accepted;
    }
    return accepted;
}

void FeatureTracker::detect() {
    const int before = int(features_.size());
    indexLiveTracks();
    int need = options_.maxFeatures - int(features_.size());
    const int buckets = options_.gridCols * options_.gridRows;
    corners_.clear();
    // One FAST call over the whole area, also when replenishing: searching only the buckets below quota was
    // slower in the perf test (call overhead and the 3 px pads of ~50 small regions).
    collectCorners(area_, options_.fastThreshold, corners_);
    sortByResponse(corners_);
    need -= acceptCorners(corners_, need, true, -1);

    // Buckets that still have nothing (weak texture) try once more with half the threshold.
    const int halfThreshold = std::max(options_.fastThreshold / 2, 1);
    for (int b = 0; b < buckets && need > 0; ++b) {
        if (!bucketValid_[b] || bucketCount_[b] > 0) continue;
        bucketCorners_.clear();
        collectCorners(bucketRect(b), halfThreshold, bucketCorners_);
        sortByResponse(bucketCorners_);
        need -= acceptCorners(bucketCorners_, std::min(need, bucketQuota_), true, b);
    }

    // Textureless buckets leave places free: fill them from the strongest remaining corners anywhere.
    if (need > 0) need -= acceptCorners(corners_, need, false, -1);
    stats_.detected = int(features_.size()) - before;
}

void FeatureTracker::remove(const std::vector<int64>& ids) {
    if (ids.empty() || features_.empty()) return;
    size_t kept = 0;
    for (size_t i = 0; i < features_.size(); ++i) {
        if (std::find(ids.begin(), ids.end(), features_[i].id) != ids.end()) {
            if (refiner_) refiner_->release(slot_[i]);
            continue;
        }
        velocity_[kept] = velocity_[i];
        slot_[kept] = slot_[i];
        features_[kept++] = features_[i];
    }
    features_.resize(kept);
    velocity_.resize(kept);
    slot_.resize(kept);
}

void FeatureTracker::reset() {
    features_.clear();
    velocity_.clear();
    slot_.clear();
    if (refiner_) refiner_->releaseAll();
    hasPrevious_ = false;
}

}  // namespace omnivio
}  // namespace cv
