// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ScenePerceiver: one RGB-D frame -> cv::secperc perception -> the named cv::sec scene the planner needs.
#ifndef RV_ARM_PERCEIVER_HPP
#define RV_ARM_PERCEIVER_HPP

#include <opencv2/sec/scene.hpp>
#include <opencv2/secperc/frame_io.hpp>
#include <opencv2/secperc/pipeline.hpp>
#include <opencv2/secperc/renderer.hpp>

#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief An object the arm can recognise: its name, its colour (BGR) and its property words. This is the
arm's object knowledge (a recognition database), not the world's state: no pose, no relation. */
struct ObjectModel {
    std::string name;                     //!< cv::sec name
    cv::Vec3b colour;                     //!< BGR surface colour
    std::vector<std::string> properties;  //!< symbolic-layer words
};

/** @brief What the arm knows about one perceived object (world frame, metres). */
struct PerceivedObject {
    bool seen = false;  //!< a segment of this object's colour was found
    /** Its measured points (world frame). Not collected for the support (objects[0], always seen): the table is
        most of the frame and nothing uses its points (places on it come from the table's bounds); collecting them
        took about a third of perceive() outside the pipeline. */
    std::vector<cv::Vec3f> points;
    cv::Vec3d centroid;  //!< mean of the points
    cv::Vec3d top;       //!< mean of the points within 1 cm of its highest point
    double radius = 0;   //!< footprint radius around centroid (x, y) seen from above
    int pixels = 0;      //!< image pixels of its segments
    /** Unmatched segments only: the scene object it touches (pipeline SEM) whose model colour is nearest to its
        own, taken as a part of that object the colour model missed (a shaded face); -1 if it touches none. */
    int partOf = -1;
};

/** @brief One perceived frame: the named scene, the objects' geometry and the overlay labels. */
struct Perception {
    cv::sec::Scene scene;                  //!< names of the request in order, A for objects not seen
    std::vector<PerceivedObject> objects;  //!< per scene object
    /** Segments of at least minPixels pixels whose colour matched no requested model, one entry each (with
        PerceivedObject::partOf): something is there, so the arm treats them as obstacles (scenario 4 seed 317:
        the shaded top of the holder was one, the knife was lifted into it). */
    std::vector<PerceivedObject> unmatched;
    cv::Mat labels;                    //!< CV_32S: 1 + scene object id per pixel, 0 = none (hand, unknown)
    cv::sec::SemanticEventMatrix raw;  //!< the pipeline's own SEM (its ids, hand included)
    int unmatchedSegments = 0;         //!< perceived objects whose colour matched no requested model
    int occluded = 0;                  //!< objects not seen that kept their expected relations
    double milliseconds = 0;           //!< wall time of perceive()
    cv::secperc::StepTiming timing;    //!< wall time of the pipeline's steps (plane, segmentation, ...)
};

/** @brief Runs cv::secperc::SecPerception on a single frame of a static scene (tracker confirmation and touching
duration set to one frame, a fresh pipeline per call, so nothing is carried between frames) and names the segments
by colour: a segment (of at least minPixels pixels) is the model of nearest chromaticity (b, g, r) / (b + g + r) within `chromaTolerance`;
several segments of one model are one object (an over-segmentation), its relations the union of theirs. A segment
whose mean colour matches no model may hold several objects (the segmentation merged the knife's lower half with
the holder's face behind it): with `pixelColours` it is named by the model that the own colours of more than half of
its pixels match (then its relations are that object's), and each of its pixels whose own colour matches an object
named in the frame goes to that object's points; the rest stay an unmatched segment. */
class ScenePerceiver {
public:
    /** @brief Perceiver for @p models (the first one must be the support, "table"); CV_Error(StsBadArg) if empty,
    if names repeat or if two models' chromaticities are closer than @p chromaTolerance. Segments smaller than
    @p minPixels are not matched (slivers at object borders have mixed colours: one of 150 pixels between the
    cucumber and the board matched the cucumber piece's colour in a tuning run). @p pixelColours: segments of no
    model's mean colour are named and split by their pixels' own colours (class comment); false: they stay
    unmatched as a whole (scenario 4 seeds 614 and 635: the holder, or its lower half, merged with the knife's lower
    half was such a segment, the holder seemed not to stand on the table or not to exist, and nothing was planned). */
    ScenePerceiver(const std::vector<ObjectModel>& models, const cv::secperc::PerceptionParams& params,
                   double chromaTolerance = 0.05, int minPixels = 200, bool pixelColours = true);
    /** @brief Perceives @p frame taken from @p view (its pose is the calibrated camera pose). The scene holds the
    objects @p names in that order (the first must be the support model; a name without a model, e.g. the second
    piece `cucumber_piece_2` of a repeated cut, is never seen); CV_Error(StsBadArg) on a bad frame. An object not
    seen in this frame is A, unless @p expected (a scene with the same names, e.g. the monitor's prediction) has it
    present: then it is taken as occluded and keeps its expected relations, as SecPerception keeps the relations of
    a present object it does not see in a frame (a board on a plate hides the plate). */
    Perception perceive(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view,
                        const std::vector<std::string>& names, const cv::sec::Scene* expected = nullptr) const;
    /** @brief The models. */
    const std::vector<ObjectModel>& models() const { return models_; }
    /** @brief Index of model @p name, -1 if none. */
    int model(const std::string& name) const;

private:
    /** The scene object (> 0) whose model chromaticity is nearest to @p colour's, within chromaTolerance; -1 if
        none. @p modelOf: scene object -> model (-1: none). */
    int nearestObject(const cv::Vec3d& colour, const std::vector<int>& modelOf) const;
    /** Names each @p mixed segment (matched by no mean colour) as the scene object the own colours of more than
        half of its @p pixels match (in @p sceneOf; unchanged if none has that many). */
    void nameByPixelMajority(const cv::Mat& objects, const cv::Mat& colour, const std::vector<int>& modelOf,
                             const std::vector<bool>& mixed, const std::vector<int>& pixels,
                             std::vector<int>& sceneOf) const;
    /** The scene object of nearest model colour among those pipeline segment @p id touches in @p sem; -1 if none. */
    int touchingOfNearestColour(int id, const std::vector<int>& sceneOf, const std::vector<int>& modelOf,
                                const std::vector<cv::Vec3d>& colours, const cv::sec::SemanticEventMatrix& sem) const;

    std::vector<ObjectModel> models_;
    cv::secperc::PerceptionParams params_;
    double chromaTolerance_;
    int minPixels_;
    bool pixelColours_;
};

/** @brief SecPerception's parameters as the arm uses them: the touching threshold is at least 20 mm. Tuned on the four
scenario worlds, random placements and views 0-9 with noise seeds 0-9 (one frame each): the scene was perceived
exactly in 33 of 40 frames with 15 mm, 39 with 20 mm, 34 with 25 mm (then apples on a 3 cm board touch the
table); secperc's 6 mm misses contacts of spheres lying on boards. In the arm's world objects that do not touch
are at least 3 cm apart: the world files keep 4 cm, the arm puts objects down with 3 cm clearance. */
cv::secperc::PerceptionParams armPerceptionParams();

/** @brief The fraction of @p frame's pixels whose depth is missing (non-finite z) while their four neighbours have
one: isolated dropouts (speckle), the mark of a degraded frame. Missing regions (grazing surfaces, out of range)
do not count, only pixels that drop out alone; a normal Kinect-noise frame has about 0.2 %, the heavy-noise fault
(25 % random dropouts) about 8 %. Border pixels are not counted. CV_Error(StsBadArg) on a bad frame. */
double dropoutSpeckle(const cv::secperc::RgbdFrame& frame);

/** @brief The chromaticity (b, g, r) / (b + g + r) of a BGR colour. */
cv::Vec3d chromaticity(const cv::Vec3d& bgr);

/** @brief The RGB-D frame of a rendering (points in the camera frame from the depth image). */
cv::secperc::RgbdFrame frameOf(const cv::secperc::RenderedFrame& rendered, const cv::secperc::PinholeCamera& camera);

}  // namespace arm
}  // namespace rv

#endif
