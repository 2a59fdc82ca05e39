"""cv::omnieval from Python, the same suite for both faces (backend.py): trajectory files as (N, 8) arrays, the
metrics on known answers (a constant offset, a similarity-transformed copy of a trajectory), plots, bad input
raising with the C++ message."""
import math

import numpy as np
import pytest

from backend import data_path, error, module

omnieval = module("omnieval")


def straight_line(n=50, offset=(0.0, 0.0, 0.0)):
    t = np.arange(n, dtype=float) * 0.1
    traj = np.zeros((n, 8))
    traj[:, 0] = t
    traj[:, 1] = t + offset[0]
    traj[:, 2] = offset[1]
    traj[:, 3] = offset[2]
    traj[:, 7] = 1.0  # qw
    return traj


def helix(n=60):
    """A helix yawing 0.3 rad/s, 10 Hz: rows t x y z qx qy qz qw."""
    s = np.arange(n) * 0.1
    return np.stack([s, 2 * np.cos(s), 2 * np.sin(s), 0.3 * s, 0 * s, 0 * s, np.sin(0.15 * s), np.cos(0.15 * s)],
                    axis=1)


def rotation(axis, angle):
    """Rodrigues' formula, written out (no OpenCV in the expectation)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def quat_mul(a, b):
    """Hamilton product of (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def quat_of_axis_angle(axis, angle):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.append(math.sin(angle / 2) * k, math.cos(angle / 2))


def transformed(traj, scale, axis, angle, t):
    """x -> scale R x + t on every position, R on every orientation."""
    R, qR = rotation(axis, angle), quat_of_axis_angle(axis, angle)
    out = traj.copy()
    out[:, 1:4] = scale * traj[:, 1:4] @ R.T + t
    out[:, 4:8] = [quat_mul(qR, q) for q in traj[:, 4:8]]
    return out


def test_trajectory_file_round_trip(tmp_path):
    traj = helix()
    path = str(tmp_path / "traj.txt")
    omnieval.writeTrajectory(path, traj, "test")
    back = omnieval.readTrajectory(path)
    assert back.shape == (60, 8) and back.dtype == np.float64
    # the writer's shortest round-trip text: exact but for the reader's renormalisation of the quaternions
    np.testing.assert_allclose(back, traj, rtol=0, atol=1e-15)
    with open(path) as f:
        assert f.readline().startswith("# test")


def test_metrics_of_a_known_offset():
    gt = straight_line()
    est = straight_line(offset=(0.0, 0.1, 0.0))
    e = omnieval.evaluateTrajectory(gt, est, alignment="none")
    assert e.matched == 50
    assert e.ate_rmse_m == pytest.approx(0.1, abs=1e-9)
    assert e.path_length_m == pytest.approx(4.9, abs=1e-9)
    assert omnieval.pathLength(gt) == pytest.approx(4.9, abs=1e-12)
    aligned = omnieval.evaluateTrajectory(gt, est, alignment="se3")
    assert aligned.ate_rmse_m < 1e-9  # a constant offset is removed by the alignment
    # (a rotation about the line is not observable, so only the aligned positions are unique)
    gt_positions, est_aligned = omnieval.matchedPositions(aligned)
    np.testing.assert_allclose(est_aligned, gt_positions, atol=1e-9)
    assert len(e.rpe) == 5 and e.rpe[0].fraction == pytest.approx(0.1)
    assert np.ravel(e.times).shape == (50,)
    assert '"ate_rmse_m"' in omnieval.toJson(e)
    plot = omnieval.plotErrorOverDistance([e, aligned], ["offset", "aligned"])
    assert plot.shape == (450, 900, 3) and plot.dtype == np.uint8
    plot = omnieval.plotTrajectories([e], ["offset"], (800, 400))
    assert plot.shape == (400, 800, 3)


def test_a_rotated_translated_scaled_copy_aligns_to_zero_error():
    gt = helix()
    axis, angle, t = (0.3, -0.2, 1.0), 1.1, np.array([4.0, -1.0, 2.0])
    # est = S^-1(gt): aligning est onto gt must find S = (2, R, t) and leave no error
    R = rotation(axis, angle)
    est = transformed(transformed(gt, 1.0, (0, 0, 1), 0.0, -t), 0.5, axis, -angle, np.zeros(3))
    e = omnieval.evaluateTrajectory(gt, est, alignment="sim3")
    assert e.matched == 60
    assert e.ate_rmse_m < 1e-9 and e.ate_rot_rmse_deg < 1e-4
    assert e.transform.scale == pytest.approx(2.0, abs=1e-9)
    np.testing.assert_allclose(e.transform.R, R, atol=1e-9)
    np.testing.assert_allclose(e.transform.t, t, atol=1e-9)
    gt_positions, est_aligned = omnieval.matchedPositions(e)
    assert gt_positions.shape == (60, 3)
    np.testing.assert_allclose(gt_positions, gt[:, 1:4], atol=1e-12)
    np.testing.assert_allclose(est_aligned, gt_positions, atol=1e-9)
    # rigid alignment cannot remove the factor 2; positions alone give the same similarity
    assert omnieval.evaluateTrajectory(gt, est, alignment="se3").ate_rmse_m > 0.1
    S = omnieval.alignPositions(np.ascontiguousarray(est[:, 1:4]), np.ascontiguousarray(gt[:, 1:4]), "sim3")
    assert S.scale == pytest.approx(2.0, abs=1e-9)
    # float32 input reads the same poses (to float precision)
    e32 = omnieval.evaluateTrajectory(gt.astype(np.float32), est.astype(np.float32), alignment="sim3")
    assert e32.ate_rmse_m < 1e-5


def test_bundled_files():
    gt = omnieval.readTrajectory(data_path("omnivo/traj_gt_office.txt"))
    est = omnieval.readTrajectory(data_path("omnivo/traj_est_office.txt"))
    e = omnieval.evaluateTrajectory(gt, est, alignment="sim3")
    # traj_est_office.txt: positions scaled by 1.02 with 1 cm noise per axis and a yaw drift (data/omnivo/README.md)
    assert e.scale_error == pytest.approx(0.02, abs=0.005)
    assert 0.005 < e.ate_rmse_m < 0.05


def test_bad_input_raises_with_the_cpp_message(tmp_path):
    gt = helix()
    with pytest.raises(error, match=r"gt must be an \(N, 8\) array"):
        omnieval.evaluateTrajectory(gt[:, :7].copy(), gt)
    with pytest.raises(error, match="sim4"):
        omnieval.evaluateTrajectory(gt, gt, alignment="sim4")
    zero_q = gt.copy()
    zero_q[3, 4:8] = 0
    with pytest.raises(error, match=r"est: quaternion \(qx qy qz qw\) of row 3 is zero"):
        omnieval.evaluateTrajectory(gt, zero_q)
    late = gt.copy()
    late[5, 0] = late[4, 0]
    with pytest.raises(error, match="row 5 does not increase"):
        omnieval.pathLength(late)
    nan = gt.copy()
    nan[2, 1] = float("nan")
    with pytest.raises(error, match="non-finite"):
        omnieval.writeTrajectory(str(tmp_path / "nan.txt"), nan)
    with pytest.raises(error, match="expected 8 columns"):
        omnieval.readTrajectory(data_path("omnivo/traj_bad_columns.txt"))
    with pytest.raises(error, match="no_such_trajectory"):
        omnieval.readTrajectory(data_path("omnivo/no_such_trajectory.txt"))
    with pytest.raises(error, match=r"est must be an \(N, 3\) array"):
        omnieval.alignPositions(np.zeros((5, 2)), np.zeros((5, 3)))
