"""The module set under test, so one test suite checks both Python faces of the same C++ API:
ROBOVISION_PY_BACKEND=robovision (default): the standalone pybind11 package (python/, CTest);
ROBOVISION_PY_BACKEND=cv2: OpenCV's own bindings of an in-tree build (scripts/check_opencv_tree.sh)."""
import os

BACKEND = os.environ.get("ROBOVISION_PY_BACKEND", "robovision")
if BACKEND == "cv2":
    import cv2 as _root
elif BACKEND == "robovision":
    import robovision as _root
else:
    raise ImportError("ROBOVISION_PY_BACKEND must be 'robovision' or 'cv2', not %r" % BACKEND)

error = _root.error  # cv2.error / robovision.error: both carry the C++ cv::Exception message


def module(name):
    """robovision.<name> or cv2.<name>."""
    return getattr(_root, name)


def data_path(relative):
    """A test data file: OPENCV_TEST_DATA_PATH as OpenCV's tests read it, else the repository's data/."""
    root = os.environ.get("OPENCV_TEST_DATA_PATH",
                          os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data"))
    return os.path.join(root, relative)
