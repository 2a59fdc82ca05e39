// NumPy arrays <-> cv::Mat (see numpy_mat.hpp).
#include "numpy_mat.hpp"

#include <vector>

namespace py = pybind11;

namespace robovision {
namespace python {

namespace {

int depthOf(const py::dtype& dt, const char* name) {
    const char kind = dt.kind();
    const size_t size = (size_t)dt.itemsize();
    if (kind == 'u' && size == 1) return CV_8U;
    if (kind == 'i' && size == 1) return CV_8S;
    if (kind == 'u' && size == 2) return CV_16U;
    if (kind == 'i' && size == 2) return CV_16S;
    if (kind == 'i' && size == 4) return CV_32S;
    if (kind == 'f' && size == 4) return CV_32F;
    if (kind == 'f' && size == 8) return CV_64F;
    CV_Error(cv::Error::StsBadArg, cv::format("%s: unsupported dtype '%s' (use uint8, int8, uint16, int16, "
                                              "int32, float32 or float64)",
                                              name, dt.attr("name").cast<std::string>().c_str()));
    return -1;  // not reached: CV_Error throws
}

py::dtype dtypeOf(int depth) {
    switch (depth) {
        case CV_8U:
            return py::dtype::of<uint8_t>();
        case CV_8S:
            return py::dtype::of<int8_t>();
        case CV_16U:
            return py::dtype::of<uint16_t>();
        case CV_16S:
            return py::dtype::of<int16_t>();
        case CV_32S:
            return py::dtype::of<int32_t>();
        case CV_32F:
            return py::dtype::of<float>();
        case CV_64F:
            return py::dtype::of<double>();
        default:
            CV_Error(cv::Error::StsNotImplemented, cv::format("no NumPy dtype for depth %d", depth));
    }
    return py::dtype::of<uint8_t>();  // not reached: CV_Error throws
}

/** True if Mat can take the strides as they are: innermost element contiguous, all strides positive. */
bool viewable(const py::array& a, size_t innerBytes, int matDims) {
    if (!a.dtype().attr("isnative").cast<bool>()) return false;
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
        if (a.strides(k) <= 0 && a.shape(k) > 1) return false;
    // axes folded into one Mat element (the channel axis) must be dense
    py::ssize_t expect = a.itemsize();
    for (py::ssize_t k = a.ndim() - 1; k >= matDims; --k) {
        if (a.shape(k) > 1 && a.strides(k) != expect) return false;
        expect *= a.shape(k);
    }
    const py::ssize_t innermost = matDims - 1;
    return a.shape(innermost) <= 1 || (size_t)a.strides(innermost) == innerBytes;
}

}  // namespace

cv::Mat matFromArray(const py::array& array, const char* name, py::array& keep) {
    const int depth = depthOf(array.dtype(), name);
    if (array.ndim() == 0 || array.size() == 0)
        CV_Error(cv::Error::StsBadArg, cv::format("%s is empty (shape with a zero or no axes)", name));
    const int ndim = (int)array.ndim();
    // cv2's rule: a last axis of at most CV_CN_MAX values on a 3-D array is the channel axis
    const bool channelAxis = ndim == 3 && array.shape(2) <= CV_CN_MAX;
    const int channels = channelAxis ? (int)array.shape(2) : 1;
    const int matDims = ndim == 1 ? 1 : (channelAxis ? 2 : ndim);
    const size_t elemBytes = (size_t)array.itemsize() * channels;
    keep = viewable(array, elemBytes, matDims) ? array
                                               : py::array(py::module_::import("numpy").attr("ascontiguousarray")(
                                                     array, array.dtype().attr("newbyteorder")("=")));
    std::vector<int> sizes;
    std::vector<size_t> steps;
    for (int k = 0; k < matDims; ++k) {
        sizes.push_back((int)keep.shape(k));
        steps.push_back((size_t)keep.strides(k));
    }
    if (ndim == 1) {  // (n,) -> n x 1, as cv2
        sizes.push_back(1);
        steps.push_back(elemBytes);
    }
    const int type = CV_MAKETYPE(depth, channels);
    void* data = const_cast<void*>(keep.data());
    // Mat takes the steps of all but the last dimension
    return cv::Mat((int)sizes.size(), sizes.data(), type, data, steps.data());
}

py::array arrayFromMat(const cv::Mat& mat) {
    std::vector<py::ssize_t> shape, strides;
    for (int k = 0; k < mat.dims; ++k) {
        shape.push_back(mat.size[k]);
        strides.push_back((py::ssize_t)mat.step[k]);
    }
    if (mat.channels() > 1) {
        shape.push_back(mat.channels());
        strides.push_back((py::ssize_t)mat.elemSize1());
    }
    auto* owner = new cv::Mat(mat);  // shares the buffer; freed with the array
    py::capsule free(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
    return py::array(dtypeOf(mat.depth()), shape, strides, owner->data, free);
}

py::array arrayLike(const cv::Mat& mat, const py::array& like) {
    py::array out = arrayFromMat(mat);
    if (out.size() == like.size() && out.ndim() != like.ndim() && mat.isContinuous())
        return out.attr("reshape")(like.attr("shape"));
    return out;
}

void registerErrors(py::module_& m) {
    static py::handle error = py::exception<cv::Exception>(m, "error").release();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const cv::Exception& e) {
            py::object exc = error(e.what());
            exc.attr("code") = e.code;
            exc.attr("err") = e.err;
            exc.attr("func") = e.func;
            exc.attr("file") = e.file;
            exc.attr("line") = e.line;
            PyErr_SetObject(error.ptr(), exc.ptr());
        }
    });
}

}  // namespace python
}  // namespace robovision
