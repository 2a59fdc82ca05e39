// NumPy arrays <-> cv::Mat for the robovision Python package, with cv2's layout rules.
#ifndef ROBOVISION_PYTHON_NUMPY_MAT_HPP
#define ROBOVISION_PYTHON_NUMPY_MAT_HPP

#include <opencv2/core.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace robovision {
namespace python {

/** A cv::Mat header over the array's memory (no copy) when the layout allows, as cv2 reads arrays:
an (n,) array is n x 1, (h, w) is one channel, (h, w, c) with c <= CV_CN_MAX is c channels, more
dimensions are an n-D Mat with one channel. The innermost axis must be contiguous and the strides
positive; otherwise (and for a non-native byte order) the data are copied first. The array must outlive
the Mat: @p keep receives the array the Mat points into.
Raises cv::Exception (StsBadArg) naming @p name for an unsupported dtype or an empty array. */
cv::Mat matFromArray(const pybind11::array& array, const char* name, pybind11::array& keep);

/** A NumPy array that owns @p mat's buffer (no copy; the Mat's reference count keeps it alive), shaped
as matFromArray() would read it back: rows x cols, plus a channel axis when channels > 1. */
pybind11::array arrayFromMat(const cv::Mat& mat);

/** arrayFromMat() reshaped to @p like's shape when both hold the same number of values (filters return
an array of the input's shape, e.g. (n,) for an (n,) signal, where cv2 would give (n, 1)). */
pybind11::array arrayLike(const cv::Mat& mat, const pybind11::array& like);

/** Registers robovision.error: every cv::Exception raised in C++ becomes this Python exception, with
the C++ message as its text and the attributes `code`, `err`, `func`, `file`, `line` (as cv2.error). */
void registerErrors(pybind11::module_& m);

}  // namespace python
}  // namespace robovision

#endif
