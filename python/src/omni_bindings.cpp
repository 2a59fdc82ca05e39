// robovision.omnicam, robovision.omnieval, robovision.omnivio: the omni modules for NumPy users. The omni headers
// carry no CV_WRAP (they are not built inside an OpenCV tree yet), so these names follow the C++ API with NumPy
// arrays for point lists and trajectories: an (N, 3) array of points, an (N, 8) array t x y z qx qy qz qw (the rpg
// trajectory columns) for a trajectory.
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

/** Rows of an (N, k) float64 array, checked: StsBadArg naming the argument otherwise. */
std::vector<const double*> rowsOf(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, ssize_t k,
                                  const char* name) {
    if (a.ndim() != 2 || a.shape(1) != k)
        CV_Error_(Error::StsBadArg, ("%s must be an (N, %d) array, got %d dimensions", name, (int)k, (int)a.ndim()));
    std::vector<const double*> rows;
    for (ssize_t i = 0; i < a.shape(0); ++i) rows.push_back(a.data(i, 0));
    return rows;
}

py::array_t<double> matrix(ssize_t rows, ssize_t cols) { return py::array_t<double>({rows, cols}); }

omnieval::Trajectory trajectoryFromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                                         const char* name) {
    omnieval::Trajectory t;
    for (const double* r : rowsOf(a, 8, name)) {
        omnieval::StampedPose p;
        p.t = r[0];
        p.position = Vec3d(r[1], r[2], r[3]);
        p.orientation = Quatd(r[7], r[4], r[5], r[6]);  // stored x y z w, Quatd takes w first
        t.push_back(p);
    }
    return t;
}

py::array_t<double> arrayFromTrajectory(const omnieval::Trajectory& t) {
    py::array_t<double> a = matrix((ssize_t)t.size(), 8);
    for (size_t i = 0; i < t.size(); ++i) {
        const Quatd& q = t[i].orientation;
        const double row[8] = {t[i].t, t[i].position[0], t[i].position[1], t[i].position[2], q.x, q.y, q.z, q.w};
        std::copy(row, row + 8, a.mutable_data((ssize_t)i, 0));
    }
    return a;
}

py::array_t<double> arrayFromPoints(const std::vector<Vec3d>& pts) {
    py::array_t<double> a = matrix((ssize_t)pts.size(), 3);
    for (size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 3; ++k) *a.mutable_data((ssize_t)i, k) = pts[i][k];
    return a;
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

void addOmnieval(py::module_& m) {
    m.def(
        "readTrajectory", [](const std::string& path) { return arrayFromTrajectory(omnieval::readTrajectory(path)); },
        py::arg("path"), "rpg trajectory file -> (N, 8) array t x y z qx qy qz qw");
    m.def(
        "writeTrajectory",
        [](const std::string& path, const py::array_t<double, py::array::c_style | py::array::forcecast>& trajectory,
           const std::string& comment) {
            omnieval::writeTrajectory(path, trajectoryFromArray(trajectory, "trajectory"), comment);
        },
        py::arg("path"), py::arg("trajectory"), py::arg("comment") = "");
    py::class_<omnieval::TrajectoryErrors>(m, "TrajectoryErrors",
                                           "Errors of one estimate (cv::omnieval::TrajectoryErrors).")
        .def_readonly("matched", &omnieval::TrajectoryErrors::matched)
        .def_readonly("ate_rmse_m", &omnieval::TrajectoryErrors::ate_rmse_m)
        .def_readonly("ate_rot_rmse_deg", &omnieval::TrajectoryErrors::ate_rot_rmse_deg)
        .def_readonly("final_displacement_m", &omnieval::TrajectoryErrors::final_displacement_m)
        .def_readonly("path_length_m", &omnieval::TrajectoryErrors::path_length_m)
        .def_readonly("scale_error", &omnieval::TrajectoryErrors::scale_error)
        .def_property_readonly("gt_positions",
                               [](const omnieval::TrajectoryErrors& e) { return arrayFromPoints(e.gtPositions); })
        .def_property_readonly("est_aligned",
                               [](const omnieval::TrajectoryErrors& e) { return arrayFromPoints(e.estAligned); })
        .def("toJson", [](const omnieval::TrajectoryErrors& e) { return omnieval::toJson(e); });
    m.def(
        "evaluateTrajectory",
        [](const py::array_t<double, py::array::c_style | py::array::forcecast>& gt,
           const py::array_t<double, py::array::c_style | py::array::forcecast>& est, const std::string& align,
           double maxDt) {
            return omnieval::evaluateTrajectory(trajectoryFromArray(gt, "gt"), trajectoryFromArray(est, "est"),
                                                omnieval::parseAlignment(align), maxDt);
        },
        py::arg("gt"), py::arg("est"), py::arg("align") = "sim3", py::arg("maxDt") = 0.02,
        "ATE, final displacement, scale error, RPE of est against gt ((N, 8) arrays); align sim3|se3|posyaw|none");
    m.def(
        "plotTrajectories",
        [](const std::vector<omnieval::TrajectoryErrors>& r, const std::vector<std::string>& labels) {
            return arrayFromMat(omnieval::plotTrajectories(r, labels));
        },
        py::arg("results"), py::arg("labels"), "Top view and x, y, z errors over time as a BGR image");
    m.def(
        "plotErrorOverDistance",
        [](const std::vector<omnieval::TrajectoryErrors>& r, const std::vector<std::string>& labels) {
            return arrayFromMat(omnieval::plotErrorOverDistance(r, labels));
        },
        py::arg("results"), py::arg("labels"), "Position error over the distance travelled as a BGR image");
}

py::dict frameResult(const omnivio::VoFrameResult& r) {
    py::dict d;
    d["frame"] = r.frame;
    d["t"] = r.t;
    d["state"] = omnivio::voStateName(r.state);
    d["poseValid"] = r.poseValid;
    d["pose"] = arrayFromTrajectory({r.pose});
    d["backfill"] = arrayFromTrajectory(r.backfill);  // earlier frames estimated only now (after initialisation)
    d["tracks"] = r.tracks;
    d["scale"] = r.scale;
    d["totalMs"] = r.timing.totalMs;
    py::list events;
    for (const omnivio::VoEvent& e : r.events) events.append(e.message);
    d["events"] = events;
    return d;
}

void addOmnivio(py::module_& m) {
    py::class_<omnivio::OmniVisualOdometry>(
        m, "OmniVisualOdometry", "Visual(-inertial) odometry on raw omni images (cv::omnivio::OmniVisualOdometry).")
        .def(py::init([](const omnicam::CameraModel& camera, const std::string& method, bool useImu,
                         const py::object& mask) {
                 omnivio::OmniVoOptions o;
                 o.window.method = omnivio::parseMotionMethod(method);
                 o.useImu = useImu;
                 Mat m;
                 py::array keep;
                 if (!mask.is_none()) m = matFromArray(mask.cast<py::array>(), "mask", keep).clone();
                 return new omnivio::OmniVisualOdometry(camera, o, m);
             }),
             py::arg("camera"), py::arg("method") = "inverse", py::arg("useImu") = false, py::arg("mask") = py::none())
        .def(
            "feedImu",
            [](omnivio::OmniVisualOdometry& vo, double t, const std::array<double, 3>& gyro,
               const std::array<double, 3>& acc) {
                vo.feedImu(t, Vec3d(gyro[0], gyro[1], gyro[2]), Vec3d(acc[0], acc[1], acc[2]));
            },
            py::arg("t"), py::arg("gyro"), py::arg("acc"))
        .def(
            "feedImage",
            [](omnivio::OmniVisualOdometry& vo, double t, const py::array& image) {
                py::array keep;
                const Mat img = matFromArray(image, "image", keep);
                const omnivio::VoFrameResult* r = nullptr;
                {
                    py::gil_scoped_release unlocked;
                    r = &vo.feedImage(t, img);
                }
                return frameResult(*r);
            },
            py::arg("t"), py::arg("image"),
            "One frame -> dict: frame, t, state, poseValid, pose ((1, 8) t x y z qx qy qz qw), backfill ((K, 8): "
            "earlier "
            "frames estimated only now), tracks, scale, totalMs, events")
        .def(
            "cloud",
            [](const omnivio::OmniVisualOdometry& vo) {
                std::vector<Vec3d> pts;
                for (const Point3f& p : vo.cloud().points()) pts.push_back(Vec3d(p.x, p.y, p.z));
                return arrayFromPoints(pts);
            },
            "The triangulated points, (N, 3), world frame");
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
