// The per-frame perception pipeline: support plane -> segments -> tracks -> touching relations -> SEM/SEC.
#ifndef OPENCV_SECPERC_PIPELINE_HPP
#define OPENCV_SECPERC_PIPELINE_HPP

#include "opencv2/secperc/chain_builder.hpp"
#include "opencv2/secperc/frame_io.hpp"
#include "opencv2/secperc/object_split.hpp"
#include "opencv2/secperc/occlusion_join.hpp"
#include "opencv2/secperc/relations.hpp"
#include "opencv2/secperc/segmentation.hpp"
#include "opencv2/secperc/support_plane.hpp"
#include "opencv2/secperc/tracker.hpp"
#include <map>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of every step of SecPerception. */
struct CV_EXPORTS PerceptionParams {
    SupportPlaneParams plane;                        //!< support plane
    SegmentationParams segmentation;                 //!< supervoxels + LCCP
    TrackerParams tracker;                           //!< persistent ids
    bool splitMerged = true;                         //!< split segments holding two objects of the last frame
    ObjectSplitParams split;                         //!< how (splitMergedObjects)
    TouchingParams touching;                         //!< touching threshold, hysteresis, minimum duration
    double maxHeight = 0.6;                          //!< points higher above the support are not objects (background)
    cv::Vec3b handColour = cv::Vec3b(90, 120, 230);  //!< BGR of the hand / gripper (secperc_sim's default)
    double handChroma = 0.035;                       //!< a segment whose mean chromaticity is this close is the hand;
                                                     //!< <= 0: no hand detection
    double joinChroma = 0.02;  //!< two segments of chromaticity this close that both border the hand's capsule and
                               //!< are closer than its diameter are one object cut by the gripper; <= 0: never
    double joinBorder = 0.01;  //!< "border the capsule": a point within this distance of its surface, metres
    bool joinOccluded = true;  //!< two segments of chromaticity within joinChroma seen on both sides of the hand,
                               //!< in front of them, are one object behind it (occludedNeighbours)
    OcclusionJoinParams occlusionJoin;  //!< how (occludedNeighbours)
    double splitShare = 0.5;       //!< a new segment of which at least this share was one object of the last frame,
                                   //!< while that object is still seen, separated from it and inherits its relations
                                   //!< (touching it until then); > 1: never
    bool rejudgeSeparated = true;  //!< after an object separates from another, in the first minDuration + settleFrames
                                   //!< frames that see both: while the hand touches both, the part beyond the onset
                                   //!< threshold (no hysteresis) while the other part is closer and within the
                                   //!< release threshold never touched it, back to the start of that contact (it
                                   //!< was the joined segment's; push_apart: the gripper 1.1 cm beside primary)
    bool parentAtHand = true;      //!< a new segment within joinBorder of the hand's capsule that separated from no
                                   //!< object (splitShare) is a part of the one object the hand touches (push_apart:
                                   //!< main's sliver beside the gripper, no object the frame before: under minPoints)
    bool ownerUntilConfirmed = true;  //!< a new track that separated from no object in its first frame may still
                                      //!< separate from one (splitShare) in the frames before its confirmation
                                      //!< (push_apart: main's far piece joined across the gripper to its sliver)
    int supportContactPoints = 10;    //!< an object's gap to the support is that of its this-many-th lowest point: a
                                      //!< few stray pixels (a sliver of the object below, given to it by the split)
                                      //!< do not make it touch the support (put_on_top: flush stacked boxes)
    double handRadius = 0.02;         //!< the hand is a capsule of this radius (secperc_sim's gripper): its touching is
                                      //!< measured to the capsule fitted to its points (fitCapsule), which also holds
                                      //!< the side the camera does not see; <= 0: to the seen points only
    int settleFrames = 2;  //!< a relation change of two objects (not the hand) whose run starts within this many
                           //!< frames of the later one's first frame is dated to that first frame: an object's
                           //!< first frames are not settled (take_down: main and its base are one segment for
                           //!< a frame or two, touching the table, before the base splits off); an object
                           //!< first seen within this many frames of the first frame is dated to it; 0: never
};

/** Wall-clock milliseconds of the steps of one frame. */
struct CV_EXPORTS StepTiming {
    double plane = 0;         //!< fitSupportPlane()
    double segmentation = 0;  //!< segmentObjects()
    double tracking = 0;      //!< segment statistics + ObjectTracker
    double relations = 0;     //!< distances, filters, SEM
    double total = 0;         //!< the whole process() call
};

/** What process() returns for one frame. */
struct CV_EXPORTS FrameResult {
    cv::Mat segments;              //!< CV_32SC1 LCCP segment labels of this frame (0 = none)
    cv::Mat objects;               //!< CV_32SC1 1 + object id per pixel (1 = the support), 0 = none
    sec::SemanticEventMatrix sem;  //!< accepted relations after this frame (may still be re-dated)
    StepTiming timing;             //!< per-step wall-clock time
};

/** RGB-D frames in, a Semantic Event Chain out (thesis 3.2.2 on real sensor data).

Object 0 is the support ("table"), the hand ("hand") gets an id when first seen, every other object an id
when its track is confirmed ("object_1", ...); objects are A before they appear and after they stay lost. */
class CV_EXPORTS SecPerception {
public:
    /** A pipeline with the given parameters. */
    explicit SecPerception(const PerceptionParams& params = PerceptionParams());
    /** Processes the next frame (organized, with colour). CV_Error(StsBadArg) naming the frame's parameter on
        bad input (checkOrganizedFrame(), all-NaN cloud, no support plane). */
    FrameResult process(const RgbdFrame& frame);
    /** The chain so far (keyframes are final once minDuration frames have passed). */
    sec::SemanticEventChain chain() const { return builder_.chain(); }
    /** Frame indices of chain()'s keyframes. */
    std::vector<int> keyframes() const { return builder_.keyframes(); }
    /** Object names in id order. */
    const std::vector<std::string>& objectNames() const { return builder_.names(); }
    /** Id of the hand, -1 until it is seen. */
    int hand() const { return hand_; }
    /** Ids of the supports ({0}). */
    std::vector<int> supports() const { return {0}; }
    /** The current relations as a cv::sec scene (the hand left out unless @p withHand). */
    sec::Scene scene(bool withHand = false) const;
    /** Frames processed. */
    int frames() const { return frame_; }

private:
    void inherit(int child, int parent);
    int touchedByHand() const;
    void rejudgeHand(const std::vector<cv::Vec2d>& handDistance);
    void retractIfApart(int part, int other, const std::vector<cv::Vec2d>& handDistance);
    PerceptionParams params_;
    ObjectTracker tracker_;
    SecBuilder builder_;
    std::map<std::pair<int, int>, RelationFilter> filters_;
    std::map<int, int> objectOfTrack_;
    cv::Mat previousObjects_;                     // FrameResult::objects of the last frame
    std::map<int, cv::Vec3f> objectChroma_;       // last seen chromaticity of every tracked object
    std::map<int, int> parentOfTrack_;            // unconfirmed track key -> the object it separated from, or -1
    std::map<std::pair<int, int>, int> rejudge_;  // (parent, child) whose touching of the hand is judged again ->
                                                  // frames seeing both left to judge it
    int hand_ = -1, handMissed_ = 0, handBorn_ = 0, frame_ = 0;
};

//! @}

}  // namespace secperc
}  // namespace cv

#endif
