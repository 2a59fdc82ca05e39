// Synthetic tabletop scenes: named objects made of one primitive each, a table and a gripper capsule.
#ifndef OPENCV_SECPERC_TABLETOP_HPP
#define OPENCV_SECPERC_TABLETOP_HPP

#include "opencv2/secperc/renderer.hpp"
#include <opencv2/sec/scene.hpp>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** One object of a synthetic scene. */
struct CV_EXPORTS SceneObject {
    std::string name;      //!< unique name (the cv::sec object name)
    Primitive solid;       //!< its shape and pose
    bool support = false;  //!< a support (the table), always below the others
    bool hand = false;     //!< the gripper capsule
};

/** A synthetic tabletop scene: the table top is the plane z = 0, world z up. */
struct CV_EXPORTS TabletopScene {
    std::vector<SceneObject> objects;  //!< objects in id order (their index is the cv::sec id)

    /** Index of the object called @p name, or -1. */
    int find(const std::string& name) const;
    /** Index of the hand, or -1. */
    int hand() const;
    /** The solids in object order (the renderer's label of object i is i + 1). */
    std::vector<Primitive> primitives() const;
    /** The relations a perfect observer would report: T where two visible solids are closer than
        @p contactTolerance metres (primitiveDistance()), A where one is invisible, N otherwise. */
    sec::SemanticEventMatrix relations(double contactTolerance = 0.004) const;
    /** The cv::sec scene (objects, supports, relations()); the hand is left out when @p withHand is false,
        so that `sec plan` sees only the objects (as in the data/sec scene files). */
    sec::Scene toSecScene(bool withHand = false, double contactTolerance = 0.004) const;
};

/** Names accepted by makeTabletopScene(). */
CV_EXPORTS std::vector<std::string> tabletopSceneNames();
/** A named scene: "side_by_side" (two touching boxes), "stacked" (a box on a box), "two_boxes" (Fig. 3.8:
two cubes 4 cm apart), "scene1", "scene2", "scene3" (copies of data/sec/affordance_scene*.yml, Fig. 3.13,
objects as primitives with the same touching relations). Every scene has the table first and a hand
parked above it last, so ids agree with and without the hand. CV_Error(StsBadArg) naming @p name if unknown. */
CV_EXPORTS TabletopScene makeTabletopScene(const std::string& name);
/** Random clutter: @p objects boxes, cylinders and spheres on the table, some stacked, some side by side,
the others at least 4 cm apart; the same @p seed gives the same scene. */
CV_EXPORTS TabletopScene randomTabletopScene(int objects, uint64 seed);

/** The 10 front-facing views of 3.3.1: cameras on an arc in front of the table (0.9-1.2 m away, 30-50
degrees above it), looking at the table centre; view @p index in [0, 10). */
CV_EXPORTS RenderView frontView(int index, const PinholeCamera& camera = PinholeCamera::kinect());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
