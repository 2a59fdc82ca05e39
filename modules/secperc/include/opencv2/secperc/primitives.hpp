// Solid primitives of the synthetic tabletop scenes: ray intersection, distance, surface samples.
#ifndef OPENCV_SECPERC_PRIMITIVES_HPP
#define OPENCV_SECPERC_PRIMITIVES_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Shape of a primitive, in its local frame (centre at the origin, axis along local z). */
enum PrimitiveShape {
    SHAPE_BOX = 0,       //!< half extents size = (hx, hy, hz)
    SHAPE_CYLINDER = 1,  //!< radius size[0], half height size[2], axis z
    SHAPE_SPHERE = 2,    //!< radius size[0]
    SHAPE_CAPSULE = 3    //!< radius size[0], half length of the axis segment size[2] (the gripper / hand)
};

/** A rigid solid primitive placed in the world (world: z up, the table top at z = 0 in the scenes). */
struct CV_EXPORTS Primitive {
    PrimitiveShape shape = SHAPE_BOX;              //!< which solid
    cv::Vec3d size = cv::Vec3d(0.05, 0.05, 0.05);  //!< see PrimitiveShape
    cv::Matx33d rotation = cv::Matx33d::eye();     //!< local to world rotation
    cv::Vec3d centre = cv::Vec3d(0, 0, 0);         //!< world position of the local origin
    cv::Vec3b colour = cv::Vec3b(128, 128, 128);   //!< BGR base colour
    bool visible = true;                           //!< false: not in the scene (absent, e.g. before it appears)

    /** Smallest ray parameter t > tMin with origin + t * dir on the surface, or a negative number if the
        ray misses; @p normal receives the outward world normal at the hit. @p dir must be unit length. */
    double intersect(const cv::Vec3d& origin, const cv::Vec3d& dir, double tMin, cv::Vec3d& normal) const;
    /** Signed distance from the world point @p p to the surface (negative inside). */
    double signedDistance(const cv::Vec3d& p) const;
    /** About @p count points spread over the surface (deterministic), world frame. */
    std::vector<cv::Vec3d> surfaceSamples(int count) const;
    /** Lowest and highest world z of the solid. */
    cv::Vec2d zRange() const;
};

/** Smallest distance between the surfaces of two primitives (0 when they touch or overlap), from
surface samples of each evaluated against the other's exact signed distance; @p samples per primitive. */
CV_EXPORTS double primitiveDistance(const Primitive& a, const Primitive& b, int samples = 1500);

/** Ground truth of geometric reasoning by a swept collision test: for every direction of @p directions,
false if moving @p a along it by up to @p reach metres makes it touch or enter @p b (rays from surface
samples of a along d into b, and of b along -d into a), true if the motion is free. */
CV_EXPORTS std::vector<bool> sweptFreeDirections(const Primitive& a, const Primitive& b,
                                                 const std::vector<cv::Vec3d>& directions, double reach,
                                                 int samples = 400);

//! @}

}  // namespace secperc
}  // namespace cv

#endif
