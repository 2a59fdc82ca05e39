"""cv::omnicam from Python, the same suite for both faces (backend.py): the array forms of project / unproject
on a calibrated OCamCalib camera, their shapes, a round trip, and bad input raising with the C++ message."""
import math

import numpy as np
import pytest

from backend import data_path, error, module

omnicam = module("omnicam")


def read_ocamcalib(path):
    """PolynomialCamera.readOCamCalib; OpenCV 4.6's cv2 exposes static methods as <Class>_<method>."""
    cls = omnicam.PolynomialCamera
    return cls.readOCamCalib(path) if hasattr(cls, "readOCamCalib") else omnicam.PolynomialCamera_readOCamCalib(path)


def camera():
    return read_ocamcalib(data_path("omnivo/calib_results_standard_mirror.txt"))


def ring_of_pixels(cam, n=12, fraction=0.35):
    w, h = cam.imageSize()
    angles = np.linspace(0, 2 * math.pi, n, endpoint=False)
    r = fraction * min(w, h)
    return np.stack([w / 2 + r * np.cos(angles), h / 2 + r * np.sin(angles)], axis=1)


def test_project_unproject_round_trip():
    cam = camera()
    w, h = cam.imageSize()
    assert (w, h) == (480, 480) and cam.name() == "polynomial"
    pixels = ring_of_pixels(cam)
    bearings, ok = cam.unproject(pixels)
    assert bearings.shape == (12, 3) and ok.shape == (12, 1) and ok.dtype == np.uint8
    assert ok.all()
    np.testing.assert_allclose(np.linalg.norm(bearings, axis=1), 1.0, atol=1e-9)
    back, ok2 = cam.project(bearings * 3.0)  # any depth along the ray
    assert back.shape == (12, 2) and ok2.all()
    # OCamCalib projects through a fitted inverse polynomial: here within 0.011 px of the forward one
    np.testing.assert_allclose(back, pixels, atol=0.02)
    mask = cam.validMask()
    assert mask.shape == (h, w) and mask.dtype == np.uint8


def test_float32_and_three_channel_points_give_the_same_pixels():
    cam = camera()
    bearings, _ = cam.unproject(ring_of_pixels(cam))
    ref, _ = cam.project(bearings)
    as_f32, _ = cam.project(bearings.astype(np.float32))
    np.testing.assert_allclose(as_f32, ref, atol=1e-3)
    as_channels, _ = cam.project(bearings.reshape(-1, 1, 3))
    np.testing.assert_allclose(as_channels, ref, atol=1e-12)


def test_points_without_an_image_are_flagged():
    cam = camera()
    # a corner is outside the mirror's circle (the valid radius is the largest circle inside the image)
    _, ok = cam.unproject(np.array([[0.0, 0.0], [240.0, 120.0]]))
    assert ok.shape == (2, 1) and ok[0, 0] == 0 and ok[1, 0] == 1


def test_bad_input_raises_with_the_cpp_message():
    with pytest.raises(error, match="points must be an \\(N, 3\\) array"):
        camera().project(np.zeros((4, 2)))
    with pytest.raises(error, match="pixels must be an \\(N, 2\\) array"):
        camera().unproject(np.zeros((4, 3)))
    with pytest.raises(error, match="no_such_file"):
        read_ocamcalib(data_path("omnivo/no_such_file.txt"))
