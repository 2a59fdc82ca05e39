"""cv::omnivio from Python, the same suite for both faces (backend.py): VoParams, the VO over the bundled
indoor_tiny_10hz sequence (runVisualOdometry, and OmniVisualOdometry fed frame by frame), its accuracy against the
ground truth in the range the C++ test expects, and bad input raising with the C++ message."""
import os

import cv2  # image files only (Debian's python3-opencv, or the in-tree cv2 itself)
import numpy as np
import pytest

from backend import data_path, error, module

omnicam = module("omnicam")
omnieval = module("omnieval")
omnivio = module("omnivio")

SEQUENCE = data_path("omnivo/indoor_tiny_10hz")  # omni_sim --scene indoor --frames 24 --size 200 --camera-rate 10


def static(cls, name):
    """cls.name, or OpenCV 4.6's module-level <Class>_<name> for a static method."""
    return getattr(cls, name) if hasattr(cls, name) else getattr(omnivio, cls.__name__ + "_" + name)


def create(camera, params=None, mask=None):
    make = static(omnivio.OmniVisualOdometry, "create")
    params = omnivio.VoParams() if params is None else params
    return make(camera, params) if mask is None else make(camera, params, mask)


def read_camera():
    cls = omnicam.PolynomialCamera
    read = cls.readOCamCalib if hasattr(cls, "readOCamCalib") else omnicam.PolynomialCamera_readOCamCalib
    return read(os.path.join(SEQUENCE, "calib_results.txt"))


def frames():
    """(timestamp, image path) of the sequence's info/images.txt ("id t img/name" relative to data/)."""
    with open(os.path.join(SEQUENCE, "info", "images.txt")) as f:
        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
    return [(float(r[1]), os.path.join(SEQUENCE, "data", r[2])) for r in rows]


def test_params_have_the_cpp_defaults_and_can_be_set():
    p = omnivio.VoParams()
    assert p.method == "inverse" and p.windowLength == 10 and p.maxFeatures == 160
    assert p.useImu is False and p.imuNoise == "good" and p.keepAnchors is True
    np.testing.assert_array_equal(p.cameraToImuRotation, np.eye(3))
    p.method = "forward"
    p.cameraToImuTranslation = (0.1, 0.0, 0.0)
    assert p.method == "forward" and tuple(p.cameraToImuTranslation) == (0.1, 0.0, 0.0)


def test_sequence_gives_finite_poses_close_to_the_truth():
    trajectory, states = omnivio.runVisualOdometry(SEQUENCE)
    assert len(states) == 24
    # the C++ test (Omnivio_SequenceOdometry): omnivo_run gives 15 poses and an ATE of 0.29 % of the 1.31 m path
    assert trajectory.shape[1] == 8 and trajectory.shape[0] >= 13
    assert np.isfinite(trajectory).all()
    gt = omnieval.readTrajectory(os.path.join(SEQUENCE, "stamped_groundtruth.txt"))
    e = omnieval.evaluateTrajectory(gt, trajectory, alignment="sim3")
    assert e.matched == trajectory.shape[0]
    assert e.ate_rmse_m < 0.01 * e.path_length_m
    assert states[0].state == "initializing" and states[0].pose is None
    assert states[-1].state == "tracking" and states[-1].pose.shape == (1, 8)
    assert sum(s.backfill is not None for s in states) == 1  # the frame that completed the initialisation


def test_frame_by_frame_gives_the_sequence_estimate():
    reference, _ = omnivio.runVisualOdometry(SEQUENCE)
    mask = cv2.imread(os.path.join(SEQUENCE, "info", "mask.png"), cv2.IMREAD_GRAYSCALE)
    vo = create(read_camera(), omnivio.VoParams(), mask)
    poses = []
    for t, path in frames():
        s = vo.feedImage(t, cv2.imread(path, cv2.IMREAD_GRAYSCALE))
        if s.backfill is not None:
            poses.extend(row for row in s.backfill if not poses or row[0] > poses[-1][0])
        if s.poseValid and (not poses or s.pose[0, 0] > poses[-1][0]):
            poses.append(s.pose[0])
    np.testing.assert_array_equal(np.array(poses), reference)
    assert vo.state() == "tracking"
    cloud = vo.cloud()
    assert cloud is None or cloud.shape[1] == 3


def test_bad_input_raises_with_the_cpp_message():
    with pytest.raises(error, match="no_such_sequence"):
        omnivio.runVisualOdometry(data_path("omnivo/no_such_sequence"))
    with pytest.raises(error, match="no calibration"):
        omnivio.runVisualOdometry(data_path("omnivo/vo_no_calibration"))
    imu = omnivio.VoParams()
    imu.useImu = True
    with pytest.raises(error, match="imu0/data.csv"):
        omnivio.runVisualOdometry(data_path("omnivo/vo_no_imu"), params=imu)
    bad = omnivio.VoParams()
    bad.method = "sideways"
    with pytest.raises(error, match="sideways"):
        create(read_camera(), bad)
    bad = omnivio.VoParams()
    bad.windowLength = 1
    with pytest.raises(error, match="windowLength"):
        omnivio.runVisualOdometry(SEQUENCE, params=bad)
    vo = create(read_camera())
    with pytest.raises(error, match="feedImage"):
        vo.feedImage(0.0, np.zeros((10, 10), np.uint8))  # not the camera's size
    image = cv2.imread(frames()[0][1], cv2.IMREAD_GRAYSCALE)
    vo.feedImage(1.0, image)
    # a timestamp that does not increase is rejected per frame, not raised (issue #17)
    r = vo.feedImage(0.5, image)
    assert not r.poseValid
    assert r.status == "rejected"
    assert any("frame rejected" in m for m in r.events)
