"""The omni modules from the standalone package (the camera models, in both packages, are in test_omnicam.py):
trajectory files and metrics on known answers, the VO on
a rendered sequence (the one the omnivio tool tests render, when present), bad input."""
import math
import os

import numpy as np
import pytest

import robovision
from robovision import omnicam, omnieval, omnivio

error = robovision.error


def data_path(relative):
    root = os.environ.get("OPENCV_TEST_DATA_PATH",
                          os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data"))
    return os.path.join(root, relative)


def straight_line(n=50, offset=(0.0, 0.0, 0.0)):
    t = np.arange(n, dtype=float) * 0.1
    traj = np.zeros((n, 8))
    traj[:, 0] = t
    traj[:, 1] = t + offset[0]
    traj[:, 2] = offset[1]
    traj[:, 3] = offset[2]
    traj[:, 7] = 1.0  # qw
    return traj


def test_trajectory_file_round_trip(tmp_path):
    traj = straight_line()
    path = str(tmp_path / "traj.txt")
    omnieval.writeTrajectory(path, traj, "test")
    np.testing.assert_allclose(omnieval.readTrajectory(path), traj, atol=1e-6)


def test_metrics_of_a_known_offset():
    gt = straight_line()
    est = straight_line(offset=(0.0, 0.1, 0.0))
    e = omnieval.evaluateTrajectory(gt, est, align="none")
    assert e.matched == 50
    assert e.ate_rmse_m == pytest.approx(0.1, abs=1e-9)
    assert e.path_length_m == pytest.approx(4.9, abs=1e-9)
    aligned = omnieval.evaluateTrajectory(gt, est, align="se3")
    assert aligned.ate_rmse_m < 1e-9  # a constant offset is removed by the alignment
    assert '"ate_rmse_m"' in e.toJson()
    plot = omnieval.plotErrorOverDistance([e], ["offset"])
    assert plot.ndim == 3 and plot.shape[2] == 3
    with pytest.raises(error):
        omnieval.evaluateTrajectory(gt, est, align="sim4")
    with pytest.raises(error, match=r"gt must be an \(N, 8\) array"):
        omnieval.evaluateTrajectory(gt[:, :7], est)


SEQUENCE = os.environ.get("ROBOVISION_VO_SEQUENCE", "")


@pytest.mark.skipif(not os.path.isdir(SEQUENCE), reason="ROBOVISION_VO_SEQUENCE (a rendered sequence) not set")
def test_visual_odometry_on_a_rendered_flight():
    import cv2
    cam = omnicam.PolynomialCamera.readOCamCalib(os.path.join(SEQUENCE, "calib_results.txt"))
    vo = omnivio.OmniVisualOdometry(cam, method="inverse")
    names = sorted(os.listdir(os.path.join(SEQUENCE, "data", "img")))
    poses = []
    for i, name in enumerate(names):
        img = cv2.imread(os.path.join(SEQUENCE, "data", "img", name), cv2.IMREAD_GRAYSCALE)
        r = vo.feedImage(i / 30.0, img)
        poses.extend(r["backfill"])
        if r["poseValid"]:
            poses.append(r["pose"][0])
    gt = omnieval.readTrajectory(os.path.join(SEQUENCE, "stamped_groundtruth.txt"))
    est = np.array(poses)
    est[:, 0] = gt[0, 0] + est[:, 0]  # the frames are stamped from 0 here
    e = omnieval.evaluateTrajectory(gt, est, align="sim3", maxDt=0.02)
    # omnivo_run on the same 90-frame indoor flight gives 58 poses (it initialises after 1.1 s of parallax) with
    # an ATE well under 1 % of the path
    assert len(poses) >= 55
    assert e.ate_rmse_m < 0.01 * e.path_length_m
    assert vo.cloud().shape[1] == 3
    # a timestamp that does not increase is rejected per frame, not raised (issue #17)
    r = vo.feedImage(0.0, img)
    assert not r["poseValid"]
    assert any("frame rejected" in m for m in r["events"])
