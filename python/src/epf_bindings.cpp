// robovision.epf: the cv::epf API under the names of the in-tree cv2.epf bindings.
#include "bindings.hpp"
#include "numpy_mat.hpp"

#include <opencv2/epf.hpp>
#include <pybind11/stl.h>

namespace py = pybind11;
using cv::epf::EdgePreservingFilter;
using cv::epf::EdgePreservingParams;

namespace robovision {
namespace python {

namespace {

/** Runs @p filter(src Mat, dst Mat) on the array and returns dst with the input's shape. */
template <typename Filter>
py::array filterArray(const py::array& src, Filter filter) {
    py::array keep;
    const cv::Mat in = matFromArray(src, "src", keep);
    cv::Mat out;
    {
        py::gil_scoped_release unlocked;  // the filter is multi-threaded C++; other Python threads may run
        filter(in, out);
    }
    return arrayLike(out, src);
}

void addParams(py::module_& m) {
    py::class_<EdgePreservingParams>(m, "EdgePreservingParams",
                                     "All parameters of the filter (cv::epf::EdgePreservingParams).")
        .def(py::init<>())
        .def_readwrite("mode", &EdgePreservingParams::mode)
        .def_readwrite("windowSize", &EdgePreservingParams::windowSize)
        .def_readwrite("threshold", &EdgePreservingParams::threshold)
        .def_readwrite("smoothingKernel", &EdgePreservingParams::smoothingKernel)
        .def_readwrite("smoothingSigma", &EdgePreservingParams::smoothingSigma)
        .def_readwrite("borderType", &EdgePreservingParams::borderType)
        .def_readwrite("windowShape", &EdgePreservingParams::windowShape)
        .def_readwrite("impulseFactor", &EdgePreservingParams::impulseFactor)
        .def_readwrite("trustExponent", &EdgePreservingParams::trustExponent)
        .def_readwrite("distanceNorm", &EdgePreservingParams::distanceNorm);
}

/** The (src, d, threshold) entry points: edgePreservingFilter and edgePreservingFilter1D. */
using WindowFilter = void (*)(cv::InputArray, cv::OutputArray, int, double);

void defWindowFilter(py::module_& m, const char* name, WindowFilter fn, const char* doc) {
    m.def(
        name,
        [fn](const py::array& src, int d, double threshold) {
            return filterArray(src, [&](const cv::Mat& in, cv::Mat& out) { fn(in, out, d, threshold); });
        },
        py::arg("src"), py::arg("d"), py::arg("threshold"), doc);
}

void addFunctions(py::module_& m) {
    defWindowFilter(m, "edgePreservingFilter", static_cast<WindowFilter>(&cv::epf::edgePreservingFilter),
                    "edgePreservingFilter(src, d, threshold) -> dst: default mode, window d along every axis.");
    m.def(
        "edgePreservingFilter",
        [](const py::array& src, const EdgePreservingParams& params) {
            return filterArray(
                src, [&](const cv::Mat& in, cv::Mat& out) { cv::epf::edgePreservingFilter(in, out, params); });
        },
        py::arg("src"), py::arg("params"), "edgePreservingFilter(src, params) -> dst: full parameter set.");
    defWindowFilter(m, "edgePreservingFilter1D", &cv::epf::edgePreservingFilter1D,
                    "edgePreservingFilter1D(src, d, threshold) -> dst for a 1-D signal (float32 or float64).");
}

void addAlgorithm(py::module_& m) {
    py::class_<EdgePreservingFilter, std::shared_ptr<EdgePreservingFilter>>(
        m, "EdgePreservingFilter", "The filter keeping its work buffers between calls (cv::epf::EdgePreservingFilter).")
        .def(
            "apply",
            [](EdgePreservingFilter& f, const py::array& src) {
                return filterArray(src, [&](const cv::Mat& in, cv::Mat& out) { f.apply(in, out); });
            },
            py::arg("src"))
        .def("setParams", &EdgePreservingFilter::setParams, py::arg("params"))
        .def("getParams", &EdgePreservingFilter::getParams)
        .def("bufferBytes", &EdgePreservingFilter::bufferBytes);
    // cv::Ptr is a std::shared_ptr: the Python object shares the filter's ownership
    m.def(
        "createEdgePreservingFilter",
        [](const EdgePreservingParams& p) -> std::shared_ptr<EdgePreservingFilter> {
            return cv::epf::createEdgePreservingFilter(p);
        },
        py::arg("params") = EdgePreservingParams());
}

}  // namespace

void addEpf(py::module_& parent) {
    py::module_ m = parent.def_submodule("epf", "Edge-Preserving Filter (cv::epf)");
    m.attr("EPF_MODE_DEFAULT") = (int)cv::epf::EPF_MODE_DEFAULT;
    m.attr("EPF_MODE_THESIS") = (int)cv::epf::EPF_MODE_THESIS;
    m.attr("EPF_WINDOW_RECT") = (int)cv::epf::EPF_WINDOW_RECT;
    m.attr("EPF_WINDOW_DISC") = (int)cv::epf::EPF_WINDOW_DISC;
    m.attr("EPF_WINDOW_GAUSSIAN") = (int)cv::epf::EPF_WINDOW_GAUSSIAN;
    addParams(m);
    addFunctions(m);
    addAlgorithm(m);
}

}  // namespace python
}  // namespace robovision
