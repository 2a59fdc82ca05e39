// Persistent object ids over frames; objects not (yet / any more) visible are absent.
#ifndef OPENCV_SECPERC_TRACKER_HPP
#define OPENCV_SECPERC_TRACKER_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** What the tracker knows of one segment of a frame. */
struct CV_EXPORTS SegmentObservation {
    cv::Vec3f centroid;  //!< mean point, metres
    cv::Vec3f chroma;    //!< mean (b, g, r) / (b + g + r)
    int pixels = 0;      //!< size
};

/** Parameters of ObjectTracker. */
struct CV_EXPORTS TrackerParams {
    double gate = 0.07;         //!< largest centroid motion between frames, metres
    double chromaWeight = 0.5;  //!< metres per unit of chromaticity difference in the matching cost
    int confirmFrames = 2;      //!< a new track becomes an object after this many frames in a row
    int lostFrames = 5;         //!< a confirmed object unseen for more frames is absent
};

/** Greedy nearest-neighbour tracker with gating: persistent ids, confirmation of new tracks, absence after
loss. Ids are assigned in order of confirmation (0, 1, ...); unconfirmed tracks have id -1. */
class CV_EXPORTS ObjectTracker {
public:
    /** Empty tracker. */
    explicit ObjectTracker(const TrackerParams& params = TrackerParams());
    /** Associates the segments of the next frame; returns the object id of every segment (-1 while its track
        is not confirmed). */
    std::vector<int> update(const std::vector<SegmentObservation>& segments);
    /** Number of confirmed objects so far. */
    int objects() const { return confirmed_; }
    /** True if object @p id is present (seen within the last lostFrames frames). */
    bool present(int id) const;
    /** True if object @p id was seen in the last frame. */
    bool seen(int id) const;
    /** Frame (0-based count of update() calls) in which object @p id's track began, -1 if unknown. */
    int firstFrame(int id) const;
    /** Per segment of the last update(): a key of its track, unique over the tracker's life and kept while the
        track lives (also before confirmation, when its id is -1). */
    const std::vector<int>& lastKeys() const { return keys_; }

private:
    struct Track {
        SegmentObservation last;
        int id = -1, run = 0, missed = 0, born = 0, key = 0;
    };
    TrackerParams params_;
    std::vector<Track> tracks_;
    std::vector<int> keys_;
    int confirmed_ = 0, nextKey_ = 0;
    int frame_ = 0;
};

//! @}

}  // namespace secperc
}  // namespace cv

#endif
