#!/usr/bin/env python3
"""Splits FlyPi's estimate error (trajectory.txt against truth.txt of a `flypi --simulate` run) per part of the
figure-of-eight: yaw error of the estimated attitude, tilt error, and the position error in the start's polar
frame (tangential = what a heading error about the EKF's origin makes, radial = what a scale error makes) and z.

usage: error_split.py RUN_DIR [--start X,Y,Z]   (RUN_DIR: the --out folder of flypi --simulate)
Plain Python (no numpy): the files are a few thousand lines."""
import math
import sys


def read_rpg(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append(v)
    return rows


def quat_to_r(qx, qy, qz, qw):
    return [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
            [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
            [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]


def mat_mul_t(a, b):  # a^T b
    return [[sum(a[k][i] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def yaw_tilt_error(r_est, r_true):
    """Yaw (about world z) and tilt of R_est R_true^T, radians."""
    d = [[sum(r_est[i][k] * r_true[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    yaw = math.atan2(d[1][0] - d[0][1], d[0][0] + d[1][1])
    tilt = math.acos(max(-1.0, min(1.0, d[2][2])))
    return yaw, tilt


def segment_of(t, x, y, t_first_lobe):
    if t < t_first_lobe:
        return '0 take-off + hover'
    return '1 right lobe (x>0)' if x > 0 else '2 left lobe (x<0)'


def main():
    run = sys.argv[1]
    start = (-0.8, 0.0, 0.0)
    if '--start' in sys.argv:
        start = tuple(float(v) for v in sys.argv[sys.argv.index('--start') + 1].split(','))
    est = {round(r[0], 4): r for r in read_rpg(run + '/trajectory.txt')}
    truth = read_rpg(run + '/truth.txt')
    rows = []
    for tr in truth:
        e = est.get(round(tr[0], 4))
        if e is None:
            continue
        yaw, tilt = yaw_tilt_error(quat_to_r(*e[4:8]), quat_to_r(*tr[4:8])) if len(tr) >= 8 else (0.0, 0.0)
        dx, dy, dz = e[1] - tr[1], e[2] - tr[2], e[3] - tr[3]
        rx, ry = tr[1] - start[0], tr[2] - start[1]
        rn = math.hypot(rx, ry)
        radial = (dx * rx + dy * ry) / rn if rn > 1e-6 else 0.0
        tangential = (-dx * ry + dy * rx) / rn if rn > 1e-6 else 0.0
        rows.append((tr[0], tr[1], tr[2], yaw, tilt, radial, tangential, dz, rn))
    if not rows:
        sys.exit('error_split: no common time stamps')
    # The first lobe starts when the drone first leaves the crossing region towards +x after the hover.
    t_lobe = next((r[0] for r in rows if r[1] > 0.3), rows[-1][0])
    print('| part | frames | yaw err mean / end [mrad] | tilt err RMS [mrad] | tangential RMS [m] | '
          'yaw x distance RMS [m] | radial RMS [m] | z mean [m] | total RMS [m] |')
    print('|---|---|---|---|---|---|---|---|---|')
    # Lobes in time order: each contiguous run of the same side is its own part.
    parts, last = [], None
    for r in rows:
        s = segment_of(r[0], r[1], r[2], t_lobe)
        if s != last:
            parts.append((s, []))
            last = s
        parts[-1][1].append(r)
    parts = [(s, p) for s, p in parts if len(p) > 15]

    def rms(v):
        return math.sqrt(sum(x * x for x in v) / len(v))

    for i, (name, p) in enumerate(parts + [('whole flight', rows)]):
        label = name if name == 'whole flight' else '%s t %.1f-%.1f s' % (name[2:], p[0][0], p[-1][0])
        print('| %s | %d | %+.1f / %+.1f | %.1f | %.3f | %.3f | %.3f | %+.3f | %.3f |' % (
            label, len(p), 1e3 * sum(r[3] for r in p) / len(p), 1e3 * p[-1][3], 1e3 * rms([r[4] for r in p]),
            rms([r[6] for r in p]), rms([r[3] * r[8] for r in p]), rms([r[5] for r in p]),
            sum(r[7] for r in p) / len(p), rms([math.sqrt(r[5] ** 2 + r[6] ** 2 + r[7] ** 2) for r in p])))


if __name__ == '__main__':
    main()
