// robovision.omnicam, robovision.omnieval, robovision.omnivio: the omni modules for NumPy users, with the names
// and the C++ forms OpenCV's generator wraps into cv2.omnicam / cv2.omnieval / cv2.omnivio (the CV_WRAP and
// CV_EXPORTS_AS markers of the headers): trajectories are (N, 8) arrays t x y z qx qy qz qw (the rpg trajectory
// columns), points (N, 3) arrays. Values come back as cv2 gives them: an empty Mat as None, a Vec3d as a tuple.
#include "bindings.hpp"
#include "numpy_mat.hpp"

#include <opencv2/omnicam.hpp>
#include <opencv2/omnieval.hpp>
#include <opencv2/omnivio.hpp>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace cv;

namespace robovision {
namespace python {

namespace {

/** An InputArray argument: the Mat over the array's memory (no copy while the array lives in keep). */
struct ArrayArg {
    py::array keep;
    Mat mat;
    ArrayArg(const py::array& array, const char* name) : mat(matFromArray(array, name, keep)) {}
};

/** What cv2 returns for a Mat: an array, or None for an empty Mat. */
py::object arrayOrNone(const Mat& m) { return m.empty() ? py::object(py::none()) : py::object(arrayFromMat(m)); }

py::tuple tupleOf(const Vec3d& v) { return py::make_tuple(v[0], v[1], v[2]); }

Vec3d vec3Of(const std::array<double, 3>& v) { return Vec3d(v[0], v[1], v[2]); }

Matx33d matx33Of(const py::array& a, const char* name) {
    const ArrayArg m(a, name);
    if (m.mat.total() * m.mat.channels() != 9) CV_Error_(Error::StsBadArg, ("%s must be a 3 x 3 array", name));
    Mat d;
    m.mat.reshape(1, 3).convertTo(d, CV_64F);
    return Matx33d(d);
}

void addOmnicam(py::module_& m) {
    py::class_<omnicam::CameraModel, std::shared_ptr<omnicam::CameraModel>>(
        m, "CameraModel", "A calibrated central camera (cv::omnicam::CameraModel).")
        .def("imageSize",
             [](const omnicam::CameraModel& c) { return py::make_tuple(c.imageSize().width, c.imageSize().height); })
        .def("name", &omnicam::CameraModel::name)
        .def("validMask", [](const omnicam::CameraModel& c) { return arrayFromMat(c.validMask()); })
        // The C++ array forms (projectPoints / unprojectPoints), as OpenCV's own bindings expose them: the same
        // (N, 2|3) float64 and (N, 1) uint8 arrays from cv2.omnicam and robovision.omnicam.
        .def(
            "project",
            [](const omnicam::CameraModel& c, const py::array& points) {
                py::array keep;
                Mat pixels, valid;
                c.projectPoints(matFromArray(points, "points", keep), pixels, valid);
                return py::make_tuple(arrayFromMat(pixels), arrayFromMat(valid));
            },
            py::arg("points"), "(N, 3) camera-frame points -> ((N, 2) pixels (u, v), (N, 1) uint8: 1 inside the model)")
        .def(
            "unproject",
            [](const omnicam::CameraModel& c, const py::array& pixels) {
                py::array keep;
                Mat bearings, valid;
                c.unprojectPoints(matFromArray(pixels, "pixels", keep), bearings, valid);
                return py::make_tuple(arrayFromMat(bearings), arrayFromMat(valid));
            },
            py::arg("pixels"), "(N, 2) pixels -> ((N, 3) unit bearings, (N, 1) uint8: 1 inside the calibrated area)");
    py::class_<omnicam::PolynomialCamera, omnicam::CameraModel, std::shared_ptr<omnicam::PolynomialCamera>>(
        m, "PolynomialCamera", "Scaramuzza's polynomial (OCamCalib) model (cv::omnicam::PolynomialCamera).")
        .def_static(
            "readOCamCalib",
            [](const std::string& path) {
                return std::shared_ptr<omnicam::PolynomialCamera>(omnicam::PolynomialCamera::loadOCamCalib(path));
            },
            py::arg("path"), "Reads an OCamCalib calib_results.txt.");
}

void addOmnievalTypes(py::module_& m) {
    using omnieval::RelativeError;
    using omnieval::Similarity;
    using omnieval::TrajectoryErrors;
    py::class_<Similarity>(m, "Similarity", "x -> scale R x + t (cv::omnieval::Similarity).")
        .def(py::init<>())
        .def_readwrite("scale", &Similarity::scale)
        .def_property(
            "R", [](const Similarity& s) { return arrayFromMat(Mat(s.R)); },
            [](Similarity& s, const py::array& R) { s.R = matx33Of(R, "R"); })
        .def_property(
            "t", [](const Similarity& s) { return tupleOf(s.t); },
            [](Similarity& s, const std::array<double, 3>& t) { s.t = vec3Of(t); });
    py::class_<RelativeError>(m, "RelativeError", "Relative error over one sub-trajectory length.")
        .def(py::init<>())
        .def_readwrite("fraction", &RelativeError::fraction)
        .def_readwrite("length_m", &RelativeError::length_m)
        .def_readwrite("pairs", &RelativeError::pairs)
        .def_readwrite("trans_rmse_m", &RelativeError::trans_rmse_m)
        .def_readwrite("trans_mean_m", &RelativeError::trans_mean_m)
        .def_readwrite("trans_mean_pct", &RelativeError::trans_mean_pct)
        .def_readwrite("rot_rmse_deg", &RelativeError::rot_rmse_deg);
    py::class_<TrajectoryErrors>(m, "TrajectoryErrors", "Errors of one estimate (cv::omnieval::TrajectoryErrors).")
        .def(py::init<>())
        .def_readwrite("transform", &TrajectoryErrors::transform)
        .def_readwrite("matched", &TrajectoryErrors::matched)
        .def_readwrite("ate_rmse_m", &TrajectoryErrors::ate_rmse_m)
        .def_readwrite("ate_rot_rmse_deg", &TrajectoryErrors::ate_rot_rmse_deg)
        .def_readwrite("final_displacement_m", &TrajectoryErrors::final_displacement_m)
        .def_readwrite("path_length_m", &TrajectoryErrors::path_length_m)
        .def_readwrite("scale_error", &TrajectoryErrors::scale_error)
        .def_property(
            "rpe", [](const TrajectoryErrors& e) { return py::tuple(py::cast(e.rpe)); },
            [](TrajectoryErrors& e, const std::vector<RelativeError>& rpe) { e.rpe = rpe; })
        .def_property(
            "times", [](const TrajectoryErrors& e) { return arrayOrNone(Mat(e.times, true)); },
            [](TrajectoryErrors& e, const std::vector<double>& times) { e.times = times; });
}

void addOmnieval(py::module_& m) {
    addOmnievalTypes(m);
    m.def(
        "readTrajectory",
        [](const std::string& path) {
            Mat t;
            omnieval::readTrajectoryArray(path, t);
            return arrayFromMat(t);
        },
        py::arg("path"), "rpg trajectory file -> (N, 8) array t x y z qx qy qz qw");
    m.def(
        "writeTrajectory",
        [](const std::string& path, const py::array& trajectory, const std::string& header) {
            omnieval::writeTrajectoryArray(path, ArrayArg(trajectory, "trajectory").mat, header);
        },
        py::arg("path"), py::arg("trajectory"), py::arg("header") = "");
    m.def(
        "pathLength", [](const py::array& t) { return omnieval::pathLengthArray(ArrayArg(t, "trajectory").mat); },
        py::arg("trajectory"));
    m.def(
        "alignPositions",
        [](const py::array& est, const py::array& gt, const std::string& alignment) {
            return omnieval::alignPositionsArray(ArrayArg(est, "est").mat, ArrayArg(gt, "gt").mat, alignment);
        },
        py::arg("est"), py::arg("gt"), py::arg("alignment") = "sim3",
        "Least-squares gt ~ S(est) of (N, 3) positions; alignment sim3|se3|posyaw|none");
    m.def(
        "evaluateTrajectory",
        [](const py::array& gt, const py::array& est, const std::string& alignment, double maxDt) {
            return omnieval::evaluateTrajectoryArray(ArrayArg(gt, "gt").mat, ArrayArg(est, "est").mat, alignment,
                                                     maxDt);
        },
        py::arg("gt"), py::arg("est"), py::arg("alignment") = "sim3", py::arg("maxDt") = 0.02,
        "ATE, final displacement, scale error, RPE of est against gt ((N, 8) arrays); alignment "
        "sim3|se3|posyaw|none");
    m.def(
        "matchedPositions",
        [](const omnieval::TrajectoryErrors& e) {
            Mat gt, est;
            omnieval::matchedPositions(e, gt, est);
            return py::make_tuple(arrayOrNone(gt), arrayOrNone(est));
        },
        py::arg("errors"), "-> ((M, 3) ground-truth positions, (M, 3) aligned estimated positions)");
    m.def("toJson", &omnieval::toJson, py::arg("errors"), py::arg("indent") = 0);
    m.def(
        "plotTrajectories",
        [](const std::vector<omnieval::TrajectoryErrors>& r, const std::vector<std::string>& labels,
           const std::array<int, 2>& size) {
            return arrayFromMat(omnieval::plotTrajectories(r, labels, Size(size[0], size[1])));
        },
        py::arg("results"), py::arg("labels"), py::arg("size") = std::array<int, 2>{1200, 600},
        "Top view and x, y, z errors over time as a BGR image");
    m.def(
        "plotErrorOverDistance",
        [](const std::vector<omnieval::TrajectoryErrors>& r, const std::vector<std::string>& labels,
           const std::array<int, 2>& size) {
            return arrayFromMat(omnieval::plotErrorOverDistance(r, labels, Size(size[0], size[1])));
        },
        py::arg("results"), py::arg("labels"), py::arg("size") = std::array<int, 2>{900, 450},
        "Position error over the distance travelled as a BGR image");
}

void addOmnivioTypes(py::module_& m) {
    using omnivio::VoFrameState;
    using omnivio::VoParams;
    py::class_<VoParams>(m, "VoParams", "The commonly set VO options (cv::omnivio::VoParams).")
        .def(py::init<>())
        .def_readwrite("method", &VoParams::method)
        .def_readwrite("windowLength", &VoParams::windowLength)
        .def_readwrite("maxFeatures", &VoParams::maxFeatures)
        .def_readwrite("keyframeParallaxDeg", &VoParams::keyframeParallaxDeg)
        .def_readwrite("initParallaxDeg", &VoParams::initParallaxDeg)
        .def_readwrite("refineKeyframeInterval", &VoParams::refineKeyframeInterval)
        .def_readwrite("keepAnchors", &VoParams::keepAnchors)
        .def_readwrite("minTracks", &VoParams::minTracks)
        .def_readwrite("maxFrameGap", &VoParams::maxFrameGap)
        .def_readwrite("useImu", &VoParams::useImu)
        .def_readwrite("imuNoise", &VoParams::imuNoise)
        .def_property(
            "cameraToImuRotation", [](const VoParams& p) { return arrayFromMat(Mat(p.cameraToImuRotation)); },
            [](VoParams& p, const py::array& R) { p.cameraToImuRotation = matx33Of(R, "cameraToImuRotation"); })
        .def_property(
            "cameraToImuTranslation", [](const VoParams& p) { return tupleOf(p.cameraToImuTranslation); },
            [](VoParams& p, const std::array<double, 3>& t) { p.cameraToImuTranslation = vec3Of(t); });
    py::class_<VoFrameState>(m, "VoFrameState", "What feedImage did with a frame (cv::omnivio::VoFrameState).")
        .def(py::init<>())
        .def_readwrite("frame", &VoFrameState::frame)
        .def_readwrite("t", &VoFrameState::t)
        .def_readwrite("state", &VoFrameState::state)
        .def_readwrite("status", &VoFrameState::status)
        .def_readwrite("segment", &VoFrameState::segment)
        .def_readwrite("poseValid", &VoFrameState::poseValid)
        .def_property_readonly("pose", [](const VoFrameState& s) { return arrayOrNone(s.pose); })
        .def_property_readonly("backfill", [](const VoFrameState& s) { return arrayOrNone(s.backfill); })
        .def_readwrite("tracks", &VoFrameState::tracks)
        .def_readwrite("inWindow", &VoFrameState::inWindow)
        .def_readwrite("scale", &VoFrameState::scale)
        .def_readwrite("totalMs", &VoFrameState::totalMs)
        .def_property_readonly("events", [](const VoFrameState& s) { return py::tuple(py::cast(s.events)); });
}

void addOmnivio(py::module_& m) {
    using omnivio::OmniVisualOdometry;
    addOmnivioTypes(m);
    py::class_<OmniVisualOdometry, std::shared_ptr<OmniVisualOdometry>>(
        m, "OmniVisualOdometry", "Visual(-inertial) odometry on raw omni images (cv::omnivio::OmniVisualOdometry).")
        .def_static(
            "create",
            [](const std::shared_ptr<omnicam::CameraModel>& camera, const omnivio::VoParams& params,
               const py::object& mask) {
                Mat maskMat;
                py::array keep;
                if (!mask.is_none()) maskMat = matFromArray(mask.cast<py::array>(), "mask", keep);
                return std::shared_ptr<OmniVisualOdometry>(
                    OmniVisualOdometry::create(Ptr<omnicam::CameraModel>(camera), params, maskMat));
            },
            py::arg("camera"), py::arg("params") = omnivio::VoParams(), py::arg("mask") = py::none())
        .def(
            "feedImu",
            [](OmniVisualOdometry& vo, double t, const std::array<double, 3>& gyro, const std::array<double, 3>& acc) {
                vo.feedImu(t, vec3Of(gyro), vec3Of(acc));
            },
            py::arg("t"), py::arg("gyro"), py::arg("acc"))
        .def(
            "feedImage",
            [](OmniVisualOdometry& vo, double t, const py::array& image) {
                const ArrayArg img(image, "image");
                py::gil_scoped_release unlocked;
                return vo.feedImageState(t, img.mat);
            },
            py::arg("t"), py::arg("image"), "One frame -> VoFrameState")
        .def(
            "cloud",
            [](const OmniVisualOdometry& vo) {
                Mat points;
                vo.cloudPoints(points);
                return arrayOrNone(points);
            },
            "The triangulated points, (N, 3) float32, world frame (None before any)")
        .def("state", &OmniVisualOdometry::stateName);
    m.def(
        "runVisualOdometry",
        [](const std::string& sequence, const omnivio::VoParams& params, int maxFrames) {
            Mat trajectory;
            std::vector<omnivio::VoFrameState> states;
            {
                py::gil_scoped_release unlocked;
                omnivio::runVisualOdometry(sequence, trajectory, states, params, maxFrames);
            }
            return py::make_tuple(arrayOrNone(trajectory), py::tuple(py::cast(states)));
        },
        py::arg("sequence"), py::arg("params") = omnivio::VoParams(), py::arg("maxFrames") = -1,
        "The VO over a Multi-FoV sequence folder -> ((N, 8) estimate or None, one VoFrameState per frame)");
}

}  // namespace

void addOmni(py::module_& parent) {
    py::module_ cam = parent.def_submodule("omnicam", "Omnidirectional camera models (cv::omnicam)");
    addOmnicam(cam);
    py::module_ eval = parent.def_submodule("omnieval", "Trajectory evaluation (cv::omnieval)");
    addOmnieval(eval);
    py::module_ vio = parent.def_submodule("omnivio", "Omnidirectional visual-inertial odometry (cv::omnivio)");
    addOmnivio(vio);
}

}  // namespace python
}  // namespace robovision
