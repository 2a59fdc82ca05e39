// The submodules of the robovision Python package, one per C++ module.
#ifndef ROBOVISION_PYTHON_BINDINGS_HPP
#define ROBOVISION_PYTHON_BINDINGS_HPP

#include <pybind11/pybind11.h>

namespace robovision {
namespace python {

/** Adds robovision.epf (cv::epf). */
void addEpf(pybind11::module_& parent);
/** Adds robovision.sec (cv::sec). */
void addSec(pybind11::module_& parent);
/** Adds robovision.omnicam, robovision.omnieval and robovision.omnivio (the names of cv2.omnicam / .omnieval / .omnivio). */
void addOmni(pybind11::module_& parent);

}  // namespace python
}  // namespace robovision

#endif
