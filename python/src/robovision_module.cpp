// The robovision Python package: robovision.epf and robovision.sec, the same names as OpenCV's in-tree
// cv2.epf / cv2.sec bindings, for users of Debian's python3-opencv who do not rebuild OpenCV.
#include "bindings.hpp"
#include "numpy_mat.hpp"

namespace py = pybind11;

PYBIND11_MODULE(robovision, m) {
    m.doc() = "RoboVision modules (cv::epf, cv::sec, the omni modules) for NumPy arrays; see the module READMEs.";
    robovision::python::registerErrors(m);
    robovision::python::addEpf(m);
    robovision::python::addSec(m);
    robovision::python::addOmni(m);
    // `import robovision.epf` works as well as `from robovision import epf`
    py::dict modules = py::module_::import("sys").attr("modules");
    for (const char* sub : {"epf", "sec", "omnicam", "omnieval", "omnivio"})
        modules[(std::string("robovision.") + sub).c_str()] = m.attr(sub);
}
