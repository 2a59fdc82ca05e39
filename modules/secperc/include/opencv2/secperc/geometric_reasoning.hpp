// Geometric reasoning (thesis 3.2.3, Fig. 3.8): in which directions object A can move without touching B.
#ifndef OPENCV_SECPERC_GEOMETRIC_REASONING_HPP
#define OPENCV_SECPERC_GEOMETRIC_REASONING_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Which algorithm reasonDirections() runs. */
enum ReasoningMode {
    /** 3.2.3 as written: histogram of all voxel-pair distances, the voxels of A below its first maximum,
        their normals (PCL, oriented to the viewpoint), k-means (cv::kmeans) of the normals, and a forbidden
        half-sphere (90 degree cone) around every cluster centre. */
    REASON_THESIS = 0,
    /** Default: the forbidden directions are those of the vectors b - a between voxels of A and B closer
        than `reach` (the directions in which A's points would run into B's, i.e. the swept-collision set),
        found with a k-d tree, clustered by spherical k-means with a fixed seed, each cluster a cone wide
        enough for all its members plus `marginDeg`; a touching pair also forbids the half-sphere (plus `marginDeg`)
        around its contact normal, the direction in which the touching voxels of A penetrate those of B least (the
        touching face's normal); addSupport() forbids "down". No normals: no wrong-side normals from single views. */
    REASON_IMPROVED = 1
};

/** Parameters of reasonDirections(). */
struct CV_EXPORTS ReasoningParams {
    ReasoningMode mode = REASON_IMPROVED;      //!< algorithm
    double voxel = 0.006;                      //!< voxel grid size for both objects, metres
    int k = 8;                                 //!< clusters (thesis: k ~ 8)
    int histogramBins = 24;                    //!< THESIS: bins of the distance histogram
    int normalNeighbours = 10;                 //!< THESIS: neighbours for a normal
    double reach = 0.3;                        //!< IMPROVED: A moving this far must not touch B (the gripper's travel)
    double marginDeg = 14.0;                   //!< IMPROVED: cone widening for unseen surface, degrees
    double contactDistance = 0.012;            //!< IMPROVED: closer than this the pair is touching
    int maxVoxels = 400;                       //!< IMPROVED: voxels per object at most (the grid is coarsened)
    uint64 seed = 1;                           //!< IMPROVED: spherical k-means seed
    double hiddenDepth = 0.03;                 //!< IMPROVED: objects are taken to be solid this far behind their seen
                                               //!< surface along the viewing ray (single views miss the back); 0 = off
    cv::Vec3d viewpoint = cv::Vec3d(0, 0, 0);  //!< the camera centre in the points' frame: THESIS flips
                                               //!< normals towards it, IMPROVED extends along its rays
};

/** A cone of directions: all unit d with angle(d, axis) <= halfAngle. */
struct CV_EXPORTS DirectionCone {
    cv::Vec3d axis;        //!< unit axis
    double halfAngle = 0;  //!< radians
    /** True if @p d (any length) lies inside. */
    bool contains(const cv::Vec3d& d) const;
};

/** Forbidden directions of A with respect to one or more objects: a union of cones. */
class CV_EXPORTS DirectionSet {
public:
    std::vector<DirectionCone> forbidden;  //!< the union of these cones is forbidden

    /** True if direction @p d is in no forbidden cone. */
    bool isFree(const cv::Vec3d& d) const;
    /** Adds "down" (the half-sphere around @p down): A stands on a support. */
    void addSupport(const cv::Vec3d& down);
    /** Adds every cone of @p other (A against several objects). */
    void merge(const DirectionSet& other);
    /** Centre of the largest free cone (the approach / retreat direction), its half-angle in @p halfAngle;
        evaluated on @p samples sphere directions (zero vector and halfAngle 0 if nothing is free). */
    cv::Vec3d largestFreeCone(double* halfAngle = nullptr, int samples = 4000) const;
    /** Free solid angle in steradians (4 pi = all free), on @p samples sphere directions. */
    double freeSolidAngle(int samples = 4000) const;
};

/** @p n unit directions spread evenly over the sphere (Fibonacci lattice; deterministic). */
CV_EXPORTS std::vector<cv::Vec3d> sphereDirections(int n);

/** The forbidden directions of object A (points @p a) with respect to object B (points @p b), both in the
same metric frame. CV_Error(StsBadArg) naming `a` or `b` if a set is empty or has no finite point, and
naming the parameter if a parameter is out of range. */
CV_EXPORTS DirectionSet reasonDirections(const std::vector<cv::Vec3f>& a, const std::vector<cv::Vec3f>& b,
                                         const ReasoningParams& params = ReasoningParams());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
