// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_FEATURE_TRACKER_HPP
#define OPENCV_OMNIVIO_FEATURE_TRACKER_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnivio {

namespace detail {
class AffinePatchRefiner;
}

//! @addtogroup omnivio
//! @{

/** @brief Limits of FeatureTrackerOptions (issue #17): past one, validate() throws StsBadArg naming the field
and the limit (the tracker allocates per feature and per grid cell, OpenCV's flow per window pixel). */
static const int kMaxFeatures = 65536;  //!< largest maxFeatures
static const int kMaxGridCells = 256;   //!< largest gridCols and gridRows (each)
static const int kMaxLkWindow = 255;    //!< largest side of lkWindow

/** @brief Options of FeatureTracker (thesis 2.2.3 "Feature Set": FAST corners, pyramidal Lucas-Kanade flow). */
struct CV_EXPORTS FeatureTrackerOptions {
    int maxFeatures = 160;   //!< target number of live tracks, [1, kMaxFeatures]
    int gridCols = 8;        //!< bucket columns over the bounding box of the valid (eroded) mask, [1, kMaxGridCells]
    int gridRows = 8;        //!< bucket rows over the bounding box of the valid (eroded) mask, [1, kMaxGridCells]
    int fastThreshold = 12;  //!< FAST-9 threshold in [1, 255]; empty buckets retry once with half of it
    int minDistance = 12;    //!< pixels; new corners at least this far from live tracks and each other (>= 0)
    double replenishRatio = 0.7;  //!< detect again when live tracks < replenishRatio * maxFeatures; in (0, 1]
    /** Pixels, in [0, minDistance]; after the flow, a track closer than this to an older (longer) track is dropped,
    0 disables. Why: tracks of points near the focus of expansion or contraction, or far away, hardly move, never
    die and slowly gather there while the budget stays spent; on the rendered urban canyon flight all 112 live tracks
    had converged into one 15 x 40 px spot at the canyon's end (50-200 m away) after 20 s, so no replenishment
    happened and the translation lost its constraints. Dropping the crowded ones frees the budget for new corners
    spread over the buckets. */
    int crowdDistance = 8;
    Size lkWindow = Size(21, 21);  //!< Lucas-Kanade window (each side in [3, kMaxLkWindow])
    int pyramidLevels = 3;         //!< pyramid levels above full resolution (OpenCV's maxLevel), in [0, 8]
    /** Backward flow of the forward-backward check. -1: full check, the same pyramid as the forward flow and
    started at the forward result. 0..8 (default 0): cheaper check, started at the track's origin and searching
    only that many levels above full resolution; it lets more wrong matches through after big jumps (the
    maxPatchError check then catches most of them). Default 0 since the affine refinement: about half the cost of
    the flow stage with the same track accuracy (the measurements: doc/experiments.md). */
    int backwardLevels = 0;
    /** Forward flow. -1: search the whole pyramid from the old position. 0..8 (default 0): start at the position
    predicted with the track's last flow (constant velocity) and search only that many levels above full
    resolution; tracks that fail any check are searched again over the whole pyramid. Cheaper for smooth
    motion. */
    int predictionLevels = 0;
    int lkMaxIterations = 20;              //!< Lucas-Kanade iterations per level (> 0)
    double lkEpsilon = 0.01;               //!< Lucas-Kanade stop when the update is below this (pixels, > 0)
    double maxForwardBackwardError = 0.5;  //!< pixels; tracks whose backward flow misses their start are dropped (> 0)
    /** Mean absolute grey difference (per pixel, 0..255) between the Lucas-Kanade windows of the previous and
    the current frame above which a track is dropped (> 0; a large value such as 256 disables the check).
    Wrong but forward-backward consistent matches after a big jump have 20 or more on random texture,
    correct ones about the noise level (< 3 on the tests' textures). */
    double maxPatchError = 12;
    int borderMargin = 8;  //!< pixels kept from the mask border: the mask is eroded once by this (>= 0)
    /** Affine refinement of every track at full resolution against a reference template (inverse-compositional
    Lucas-Kanade with an affine warp and a brightness offset, Baker & Matthews 2004), started from the pyramidal
    flow. The template is the (2 h + 1)^2 patch around the track in its anchor frame (the frame it was detected
    in, or the last re-anchoring), so the position error no longer adds up frame by frame, and the affine warp
    follows the rotation and scale of the omni image's flow that bias the translation-only flow. h = this value;
    0 disables the refinement; otherwise in [2, 20]. */
    int refineHalfWindow = 10;
    /** Gauss-Newton iterations of the refinement per frame (> 0). On the rendered flights the sharp-edged
    textures make the last 0.01 px creep: 10 iterations (6.3 used on average indoors) were no more accurate than
    4 and cost 1.7x the time. */
    int refineMaxIterations = 4;
    /** Re-anchor the template (take it again from the current frame) when a singular value of the affine warp
    leaves [1 / (1 + x), 1 + x]: the patch has been scaled or sheared too much (x > 0). */
    double refineMaxDeformation = 0.4;
    /** Damping of the four deformation parameters of the affine warp (>= 0), relative to the patch's own gradient
    energy: patches with a single edge or corner cannot observe all of them, and undamped they wander and drag the
    position along. 0 = plain Gauss-Newton. */
    double refineDeformationPrior = 1.0;
    /** Mean absolute grey residual (0..255) of the aligned template above which the refinement is not trusted:
    the track keeps the pyramidal flow's position and re-anchors there (> 0). */
    double refineMaxError = 10;
    /** Pixels; a refinement that moves the track farther than this from the pyramidal flow's position is not
    trusted (the track keeps the flow's position and re-anchors there; > 0). */
    double refineMaxShift = 1.0;

    /** @brief Throws cv::Exception (StsBadArg) naming the first field with a bad value. */
    void validate() const;
};

/** @brief One live track. */
struct CV_EXPORTS TrackedFeature {
    int64 id = -1;  //!< unique and increasing over the tracker's life; never reused (not even after reset())
    Point2f pixel;  //!< position in the current frame (u, v) = (column, row)
    int age = 0;    //!< number of frames the feature was observed in (1 = detected in this frame)
};

/** @brief What happened to the tracks in the last call of FeatureTracker::track(). */
struct CV_EXPORTS TrackerFrameStats {
    int tracked = 0;              //!< tracks carried over from the previous frame
    int lostFlow = 0;             //!< tracks the forward or backward Lucas-Kanade flow failed on
    int lostForwardBackward = 0;  //!< tracks whose backward flow missed the start by > maxForwardBackwardError
    int lostPatchError = 0;       //!< tracks whose windows differ by more than maxPatchError after the flow
    int lostMask = 0;             //!< tracks that left the (eroded) valid mask
    int lostCrowded = 0;          //!< tracks dropped closer than crowdDistance to an older track
    int detected = 0;             //!< new corners added in this frame
    double detectMs = 0;          //!< wall time of the detection (FAST, bucketing, distance checks)
    double flowMs = 0;            //!< wall time of the pyramid, forward and backward flow, checks and refinement
    int refined = 0;              //!< tracks whose position the affine refinement set
    int reanchored = 0;           //!< tracks whose template was taken again (deformed warp or untrusted refinement)
    int refineIterations = 0;     //!< Gauss-Newton iterations of the affine refinement, summed over the tracks
    double refineMs = 0;          //!< wall time of the affine refinement and anchoring (part of flowMs and detectMs)
};

/** @brief FAST + pyramidal Lucas-Kanade tracker on the raw omnidirectional image (thesis 2.2.3, "Feature Set").

The first frame (and any frame after reset() or after all tracks were lost with too few left) is searched
for FAST-9 corners, bucketed over a gridCols x gridRows grid on the bounding box of the valid mask so the
corners spread over the mirror area (about maxFeatures / valid cells per bucket; buckets left empty retry
once with half the threshold; buckets with texture left over may fill the rest). New corners keep
minDistance from live tracks and from each other and lie inside the mask eroded by borderMargin.

Later frames track every feature with cv::calcOpticalFlowPyrLK from the previous frame and back again; a
track is kept if both flows converge, the backward flow returns within maxForwardBackwardError of the start
and the new position is inside the eroded mask; the windows must also look alike (maxPatchError), which
catches the few consistent but wrong matches left after a big jump. The pyramid (with derivatives) of each frame is built once
with cv::buildOpticalFlowPyramid and kept as the previous pyramid of the next call. When fewer than
replenishRatio * maxFeatures tracks are left, new corners fill up to maxFeatures. Tracks that converge (closer
than crowdDistance to a longer track) are dropped every frame so the budget does not gather at one spot.

Each kept track is then refined at full resolution (refineHalfWindow > 0, the default): an inverse-compositional
affine Lucas-Kanade alignment (Baker & Matthews 2004) of the track's reference template, the patch around it in the
frame it was detected in, started at the pyramidal flow's position. It removes the drift of chained flow and the
bias of a translational window under the omni image's rotating flow field (the measurements against the
renderer's depth ground truth: doc/experiments.md and modules/omnivio/README.md). The template is taken again
(re-anchored) when the warp's scale or shear passes refineMaxDeformation or the alignment is not trusted
(refineMaxError, refineMaxShift); then the track keeps the pyramidal flow's position for that frame.

All buffers are members and reused, so memory stays flat over long runs. Not thread-safe.
*/
class CV_EXPORTS FeatureTracker {
public:
    /** @brief Creates a tracker.
    @param options validated with FeatureTrackerOptions::validate().
    @param mask optional CV_8UC1 valid-pixel mask (non-zero = valid, e.g. OmniRenderer::mask() or
           omnicam::CameraModel::validMask()); it fixes the image size. Empty: the whole image is valid (the image
           border still counts as the mask border). Throws StsBadArg for another type or if nothing is
           left after the erosion by borderMargin. */
    explicit FeatureTracker(const FeatureTrackerOptions& options = FeatureTrackerOptions(), const Mat& mask = Mat());

    /** @brief Tracks the features into a new frame and replenishes them when thin.
    @param image CV_8UC1, or CV_8UC3 (BGR, converted to grey); the same size in every call and the size of
           the mask. Throws StsBadArg for an empty image, StsUnsupportedFormat for another type and
           StsBadSize for a size change or a size that does not match the mask.
    @return the live features, sorted by increasing id (valid until the next non-const call). */
    const std::vector<TrackedFeature>& track(const Mat& image);

    /** @brief Drops the features with these ids (e.g. outliers found by the geometry); ids not live are ignored. */
    void remove(const std::vector<int64>& ids);

    /** @brief Forgets all tracks and the previous frame; the next track() detects afresh. Ids keep increasing
    and the image size stays fixed. */
    void reset();

    /** @brief The live features, sorted by increasing id. */
    const std::vector<TrackedFeature>& features() const { return features_; }
    /** @brief Statistics of the last track() call (all zero before the first one). */
    const TrackerFrameStats& lastStats() const { return stats_; }
    /** @brief The options. */
    const FeatureTrackerOptions& options() const { return options_; }
    /** @brief The valid mask eroded by borderMargin (empty until the image size is known). */
    const Mat& erodedMask() const { return eroded_; }
    /** @brief The bucket grid area: bounding box of erodedMask() (empty until the image size is known). */
    Rect bucketArea() const { return area_; }
    /** @brief Bucket index (row * gridCols + column) of a pixel inside bucketArea(). */
    int bucketOf(const Point2f& pixel) const;

private:
    void setMask(const Mat& mask);
    void convertInput(const Mat& image);
    void trackIntoCurrent();
    void flowPass(bool predicted);
    void detect();
    void indexLiveTracks();
    Rect bucketRect(int bucket) const;
    void collectCorners(const Rect& roi, int threshold, std::vector<KeyPoint>& corners);
    static void sortByResponse(std::vector<KeyPoint>& corners);
    int acceptCorners(std::vector<KeyPoint>& corners, int need, bool useQuota, int onlyBucket);
    bool farFromOthers(const Point2f& p, int distance) const;
    void dropCrowdedTracks();
    void clearDistanceGrid();
    void refineTrack(int i);
    void anchorTrack(int i);
    void insertIntoDistanceGrid(const Point2f& p);

    FeatureTrackerOptions options_;
    Size size_;  // image size, fixed by the mask or the first frame
    Mat userMask_, eroded_;
    Mat validMask_;                   // mask != 0 (pixels the refinement templates may use)
    Rect area_;                       // bounding box of eroded_
    std::vector<uchar> bucketValid_;  // bucket has eroded-mask pixels
    int bucketQuota_ = 0;             // ceil(maxFeatures / valid buckets)
    std::vector<int> bucketCount_;

    Mat gray_;       // the current grey frame during track(): the caller's image or converted_
    Mat converted_;  // grey conversion of a colour frame (own buffer, reused)
    std::vector<Mat> prevPyramid_, currPyramid_;
    bool hasPrevious_ = false;
    std::vector<TrackedFeature> features_;
    std::vector<Point2f> velocity_;            // last flow of each feature (zero when new), parallel to features_
    Ptr<detail::AffinePatchRefiner> refiner_;  // empty when refineHalfWindow == 0
    std::vector<int> slot_;                    // refiner slot of each feature (-1: none), parallel to features_
    int64 nextId_ = 0;
    TrackerFrameStats stats_;

    // reused per-frame buffers
    std::vector<Point2f> prevPoints_, nextPoints_, backPoints_;
    std::vector<uchar> status_, backStatus_;
    std::vector<float> flowError_, backError_;
    enum Verdict : uchar { TRACK_OK, LOST_FLOW, LOST_FORWARD_BACKWARD, LOST_PATCH, LOST_MASK, LOST_CROWDED };
    std::vector<uchar> verdict_;     // per feature, this frame
    std::vector<Point2f> newPixel_;  // per feature, this frame
    std::vector<int> passIndex_;     // features searched in the current flow pass
    std::vector<int> ageOrder_;      // feature indices, longest track first (crowd check)
    std::vector<KeyPoint> corners_, bucketCorners_, fastScratch_;
    int distanceCell_ = 1;
    Size distanceGridSize_;
    std::vector<int> cellHead_, pointNext_;
    std::vector<Point2f> acceptedPoints_;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
