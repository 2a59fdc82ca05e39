// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNISIM_SYNTHETIC_SCENE_HPP
#define OPENCV_OMNISIM_SYNTHETIC_SCENE_HPP

#include "opencv2/omnisim/flight.hpp"

namespace cv {
namespace omnisim {

//! @addtogroup omnisim
//! @{

/** @brief Procedural surface textures (multi-octave value noise; cells with random shades so no pattern repeats). */
enum class Texture {
    NOISE,     //!< multi-octave value noise, strong contrast (plaster with stains and posters)
    BRICKS,    //!< running-bond bricks, every brick its own shade, mortar lines
    FACADE,    //!< building facade: plaster with windows of random shade on a jittered grid
    ASPHALT,   //!< street: coarse and fine noise
    WOOD,      //!< floor planks of random shade with grain
    CONSTANT,  //!< uniform brightness (for tests)
    CHECKER    //!< calibration target: checkerboard of SceneBox::checkerSize squares with a one-square white border
};

/** @brief An axis-aligned textured box; inside = true makes it a room seen from within. */
struct CV_EXPORTS SceneBox {
    Vec3d lo, hi;                      //!< corners (metres), lo < hi on every axis
    Texture texture = Texture::NOISE;  //!< texture of all faces
    float brightness = 0.5f;           //!< mean brightness in [0, 1]
    float contrast = 0.4f;             //!< texture contrast
    unsigned seed = 0;                 //!< texture seed
    bool inside = false;               //!< room: rays start inside and hit the far walls
    double checkerSize = 0.05;         //!< square size of Texture::CHECKER (metres), squares start at lo

    /** @brief A box with the given corners and texture (checkerSize keeps its default). */
    static SceneBox make(const Vec3d& lo, const Vec3d& hi, Texture texture, float brightness, float contrast,
                         unsigned seed = 0, bool inside = false);
};

/** @brief Boxes to trace for one viewpoint, nearest first, with their distances from it. */
struct CV_EXPORTS BoxCandidates {
    std::vector<int> index;        //!< box indices sorted by distance
    std::vector<double> distance;  //!< distance from the viewpoint to each box (0 inside it)
};

/** @brief A scene of textured boxes (and a sky for outdoor scenes) that rays can be traced against. */
class CV_EXPORTS SyntheticScene {
public:
    /** @brief The scene of a flight: urban_canyon (street canyon of facades and brick buildings over asphalt,
    closed at both ends, sky), indoor (furnished room around the 3 m circle), office_eight (office with a
    pillar in each lobe of the figure-of-eight, desks and shelves; fast_yaw flies in the same office), urban_loop
    (a grid of city blocks, Flight::urbanLoopBlockSize() between street centrelines, each block four facade or
    brick buildings of 8-35 m set back 6.5-8 m from the centrelines, asphalt, sky). seed changes textures and
    layout. */
    static SyntheticScene create(SceneType scene, uint64 seed = 0);

    /** @brief Adds a box; throws StsBadArg if lo >= hi on an axis or the brightness is outside [0, 1]. */
    void addBox(const SceneBox& box);
    /** @brief The boxes. */
    const std::vector<SceneBox>& boxes() const { return boxes_; }
    /** @brief Whether rays that hit nothing see the sky (outdoor) or black. */
    bool hasSky = false;

    /** @brief Traces a ray: nearest hit distance and surface brightness in [0, 1] (sky if nothing hit).
    @param origin ray origin (world).
    @param dir unit direction (world).
    @param candidates boxes to test, from boxesNear(origin, ...); the search stops at the first box farther
           than the nearest hit so far.
    @param distance output hit distance (infinity for the sky).
    @return brightness of the hit surface. */
    float trace(const Vec3d& origin, const Vec3d& dir, const BoxCandidates& candidates, double& distance) const;

    /** @brief The boxes within range metres of a point (rooms always), nearest first. */
    BoxCandidates boxesNear(const Vec3d& point, double range) const;

    /** @brief Brightness of the surface through a 3-D point (face of a box within 1e-6 m), without shading
    by the face orientation; throws StsBadArg if the point is on no face. For tests of rendered frames. */
    float textureAt(const Vec3d& point) const;

    /** @brief Shading factor of a face orientation (axis 0..2, sign of the outward normal). */
    static float faceShade(int axis, int sign);

private:
    std::vector<SceneBox> boxes_;
    float surface(const SceneBox& box, int axis, const Vec3d& point) const;
};

//! @}

}  // namespace omnisim
}  // namespace cv

#endif
