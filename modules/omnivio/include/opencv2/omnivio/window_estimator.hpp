// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_WINDOW_ESTIMATOR_HPP
#define OPENCV_OMNIVIO_WINDOW_ESTIMATOR_HPP

#include "opencv2/omnicam/camera_model.hpp"
#include <memory>
#include <vector>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief The two motion-and-depth formulations of thesis 2.2.3 ("Computing the feature correspondence"). */
enum class MotionMethod {
    INVERSE,  //!< image-space reprojection error summed over the last L steps (the thesis' inverse estimation)
    FORWARD   //!< world-space error weighted by 1/d (the forward estimation): a bearing (chordal) error
};

/** @brief Parses "inverse" or "forward" (StsBadArg naming the value otherwise). */
CV_EXPORTS MotionMethod parseMotionMethod(const std::string& name);
/** @brief The name parseMotionMethod() reads. */
CV_EXPORTS std::string motionMethodName(MotionMethod method);

/** @brief How WindowEstimator treats the anchor observation (WindowFeature::obs[0]) of a feature whose anchor frame
has left the window (WindowFeature::kAnchorOutside; OmniVoOptions::keepAnchors). */
enum class AnchorRay {
    /** The thesis' N + 6 parameterisation: the anchor ray is exact, the point moves only along it (its inverse
    depth). An error of the old anchor frame's pose or of the anchor pixel stays in the point for the track's life. */
    EXACT,
    /** The anchor ray as a measurement on the solves that free the window poses (refine(), or solve() with
    refineWindowPoses): after such a solve the point of every inlier feature with an outside anchor is refined in
    3-D over all its observations, the anchor pixel included, with the solved poses fixed (Gauss-Newton on a 2-D
    perturbation of the anchor ray and the inverse depth, pixel errors with Huber weights for both methods,
    pointIterations steps; a feature that does not project or whose step fails is left as it was). obs[0].bearing
    and inverseDepth take the refined ray and depth; obs[0].pixel keeps the measurement. Together with the pose
    refinement this is a block-coordinate step of the window's full bundle adjustment. */
    MEASURED_ON_REFINE,
    /** The same point step after every solve (also the N + 6 ones). */
    MEASURED
};

/** @brief Options of WindowEstimator. */
struct CV_EXPORTS WindowEstimatorOptions {
    MotionMethod method = MotionMethod::INVERSE;  //!< formulation
    int windowLength = 10;    //!< L: frames in the window including the current one, [2, kMaxWindow]
    int minObservations = 3;  //!< a feature enters the motion problem after this many frames (thesis: 3)
    double pixelSigma = 0.5;  //!< feature noise (px) used for weights and the covariance
    double huberPx = 1.5;     //!< Huber loss threshold (px; the forward method converts it to radians)
    double outlierPx = 3.0;   //!< observations with a larger error after the solve are marked outliers
    int maxIterations = 6;    //!< Levenberg-Marquardt iterations per frame
    /** @brief false: the thesis' N + 6 problem, only the current pose and the depths are free. true: all poses of
    the window but the two oldest (which fix the gauge, scale included) are refined too, a sliding-window bundle
    adjustment with one depth per feature; it drifts less for a few times the cost. */
    bool refineWindowPoses = false;
    /** @brief How the anchor observation of a feature whose anchor frame has left the window is treated (see
    AnchorRay). MEASURED_ON_REFINE with OmniVoOptions::refineKeyframeInterval = 1 brings the urban canyon's final
    displacement under 1 % (modules/omnivio/README.md, Results). */
    AnchorRay anchorRay = AnchorRay::MEASURED_ON_REFINE;
    int pointIterations = 2;  //!< Gauss-Newton steps of the point refinement (AnchorRay::MEASURED*), [1, 20]
    /** @brief Levenberg-Marquardt iterations of the solves that free the window poses (refine(), or solve() with
    refineWindowPoses); 0 = maxIterations. Those solves start from poses the N + 6 solves already fitted, so one
    or two steps get most of the gain; the cap bounds their cost (the 99th percentile per frame). Default 1: the
    same accuracy as 2 at a lower 99th percentile of the time per frame (doc/experiments.md). [0, 100]. */
    int refineIterations = 1;
    /** @brief Throws StsBadArg naming the first bad field. */
    void validate() const;
};

/** @brief Largest window length. */
static const int kMaxWindow = 16;

/** @brief A frame of the window: camera-to-world pose. */
struct CV_EXPORTS WindowFrame {
    double t = 0;                //!< timestamp (s)
    Matx33d R = Matx33d::eye();  //!< camera-to-world rotation
    Vec3d c;                     //!< camera centre in the world
};

/** @brief One observation of a feature in a window frame. */
struct CV_EXPORTS WindowObservation {
    int frame = 0;  //!< index into the frames given to WindowEstimator::solve
    Point2f pixel;  //!< measured pixel
    Vec3d bearing;  //!< its unit bearing (camera frame)
};

/** @brief A feature of the window: anchored in its first observation with an inverse depth (1 / distance from
the anchor camera centre along the anchor bearing). Fixed capacity, so the window never allocates per feature. */
struct CV_EXPORTS WindowFeature {
    int64 id = -1;                      //!< tracker id
    double inverseDepth = 0;            //!< rho > 0; 0 = not triangulated yet
    int count = 0;                      //!< valid entries of obs; obs[0] is the anchor
    WindowObservation obs[kMaxWindow];  //!< observations in increasing frame order
    bool outlier = false;               //!< set by solve() when the feature fails the outlier test
    /** @brief Pose of the anchor frame once it has left the window (then obs[0].frame == kAnchorOutside): the
    feature keeps its first observation and the (fixed) pose it was made in, so its point stays tied to that
    old frame instead of being handed on from frame to frame. */
    WindowFrame anchorFrame;
    /** @brief obs[0].frame of a feature whose anchor frame has left the window. */
    static constexpr int kAnchorOutside = -1;
};

/** @brief The anchor frame of a feature: a frame of the window or the one kept in the feature. */
inline const WindowFrame& anchorFrameOf(const std::vector<WindowFrame>& frames, const WindowFeature& f) {
    return f.obs[0].frame == WindowFeature::kAnchorOutside ? f.anchorFrame : frames[f.obs[0].frame];
}

/** @brief Result of one solve. */
struct CV_EXPORTS WindowSolution {
    bool success = false;     //!< enough constraints and the solver made a usable step
    int features = 0;         //!< features in the problem
    int residuals = 0;        //!< observations in the problem
    int outliers = 0;         //!< features marked as outliers
    int iterations = 0;       //!< solver iterations
    double initialRmsPx = 0;  //!< reprojection RMS before (pixels; also for the forward method)
    double finalRmsPx = 0;    //!< reprojection RMS after
    Matx66d covariance;       //!< covariance of the current pose: (rotation tangent [rad], centre) x 2
};

/** @brief Joint estimation of the current camera motion and the feature depths over a window of L frames (the
N + 6 problem of thesis 2.2.3), solved with Ceres (Schur complement on the depths, Huber loss).

The poses of all window frames but the last are fixed (estimated before); the last pose (the current frame)
and the inverse depth of every feature seen in >= minObservations frames are free (with refineWindowPoses, all
poses but the two oldest are free). A feature may be anchored in a frame that has left the window
(WindowFeature::anchorFrame, obs[0].frame == WindowFeature::kAnchorOutside): that pose is fixed like the other
earlier ones. Rotations are perturbed on
the right, R <- R Exp(dtheta); centres additively. The covariance of the current pose is (J^T J)^-1 with the
depths eliminated, J weighted by 1 / pixelSigma.
*/
class CV_EXPORTS WindowEstimator {
public:
    /** @brief The camera must outlive the estimator; options are validated. */
    WindowEstimator(const omnicam::CameraModel& camera,
                    const WindowEstimatorOptions& options = WindowEstimatorOptions());
    ~WindowEstimator();

    /** @brief Optimises frames.back() and the inverse depths of the usable features in place.
    Features with fewer than minObservations observations, with inverseDepth <= 0, or not seen in the last frame
    are left out. Throws StsBadArg for observation frame indices out of range or frames.size() > windowLength. */
    WindowSolution solve(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features);

    /** @brief The same problem with all poses but the two oldest free (a sliding-window bundle adjustment),
    whatever options().refineWindowPoses says: what solve() does with refineWindowPoses = true. For callers that
    refine only on some frames (OmniVoOptions::refineKeyframeInterval) and run the N + 6 solve() on the others. */
    WindowSolution refine(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features);

    /** @brief Same problem with the depths held fixed (resection of the last frame). */
    WindowSolution solvePose(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features);

    /** @brief Pixel error of one observation for the current poses and depth (for tests and diagnostics). */
    double pixelError(const std::vector<WindowFrame>& frames, const WindowFeature& feature, int observation) const;

    /** @brief Radians per pixel near the middle radius of the image (converts pixel thresholds for FORWARD). */
    double radiansPerPixel() const { return radPerPx_; }

    const WindowEstimatorOptions& options() const { return options_; }

private:
    struct Impl;
    const omnicam::CameraModel& camera_;
    WindowEstimatorOptions options_;
    double radPerPx_ = 0;
    std::unique_ptr<Impl> impl_;
    WindowSolution run(std::vector<WindowFrame>& frames, std::vector<WindowFeature>& features, bool freeDepths,
                       bool refinePoses);
    void refineAnchoredPoint(const std::vector<WindowFrame>& frames, WindowFeature& feature) const;
};

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
