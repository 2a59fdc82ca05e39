// Touching relations from nearest-neighbour distances: a depth-dependent threshold, hysteresis and a
// minimum duration, so that depth noise creates no spurious keyframes.
#ifndef OPENCV_SECPERC_RELATIONS_HPP
#define OPENCV_SECPERC_RELATIONS_HPP

#include <opencv2/core.hpp>
#include <opencv2/sec/scene.hpp>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of the touching decision. */
struct CV_EXPORTS TouchingParams {
    double sigmas = 3.0;         //!< threshold = max(minGap, sensorBand(z, sigmas)) at the contact depth z
    double minGap = 0.006;       //!< smallest threshold, metres (voxel-level gaps of segmented surfaces)
    double releaseFactor = 1.6;  //!< hysteresis: a T pair turns N only beyond releaseFactor * threshold
    int minDuration = 2;         //!< frames a new relation must persist before it is accepted
    int maxQueryPoints = 600;    //!< unused since distances became exact (kept for source compatibility)
};

/** The touching threshold at contact depth @p z (metres). */
CV_EXPORTS double touchingThreshold(double z, const TouchingParams& params = TouchingParams());

/** Exact smallest distance between two point sets (a cell grid over the points near the other set's
bounding box; the search margin grows until it holds the closest pair). @p depth receives the mean camera
depth of the closest pair. @p maxQueryPoints is checked (> 0) but no longer used: the distance is exact.
CV_Error(StsBadArg) naming the argument if a set is empty. */
CV_EXPORTS double segmentDistance(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b,
                                  double* depth = nullptr, int maxQueryPoints = 600);

/** Per-pair relation filter with hysteresis and a minimum duration (one per object pair).

update() takes the evidence of one frame and returns the accepted relation; when a change is accepted,
changeStart() is the first frame of the run that caused it (the keyframe), so timing is not delayed. */
class CV_EXPORTS RelationFilter {
public:
    /** Starts as @p initial (REL_ABSENT for objects that are not yet seen). */
    explicit RelationFilter(const TouchingParams& params = TouchingParams(), sec::Relation initial = sec::REL_ABSENT);
    /** Evidence at @p frame: both objects present with surface distance @p distance at depth @p depth. */
    sec::Relation observe(int frame, double distance, double depth);
    /** Evidence at @p frame: one of the objects is absent (A is accepted at once: the tracker delays it). */
    sec::Relation absent(int frame);
    /** The accepted relation. */
    sec::Relation relation() const { return stable_; }
    /** True if the last call accepted a change. */
    bool changed() const { return changed_; }
    /** First frame of the accepted change (valid when changed()). */
    int changeStart() const { return runStart_; }

private:
    sec::Relation feed(int frame, sec::Relation raw);
    TouchingParams params_;
    sec::Relation stable_, candidate_;
    int runStart_ = -1, runLength_ = 0;
    bool changed_ = false;
};

//! @}

}  // namespace secperc
}  // namespace cv

#endif
