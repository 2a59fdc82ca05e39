#!/usr/bin/env python3
"""Writes range_sensors.csv: a synthetic example for epf_denoise_csv (no real recording is bundled).

Three range sensors (cm) on a robot passing objects: piecewise-constant distances with steps (objects
entering / leaving the beam), a slow ramp, Gaussian noise sigma 1.5 cm, and 3 % of the samples per sensor
replaced by drop-outs (0) or max-range spikes (400). 600 samples at 50 Hz. Fixed seed, standard library only:
    python3 make_range_sensors.py > range_sensors.csv
"""
import math
import random

random.seed(20234)
N = 600


def clean(sensor, i):
    if sensor == 0:   # steps: wall at 120 cm, object at 60 cm for samples 150..299, then 200 cm
        return 120.0 if i < 150 else 60.0 if i < 300 else 200.0
    if sensor == 1:   # slow approach, then a step back
        return 250.0 - 0.25 * i if i < 400 else 180.0
    return 90.0 + (40.0 if (i // 120) % 2 else 0.0)  # alternating 90 / 130 cm


print("range_left_cm,range_centre_cm,range_right_cm")
for i in range(N):
    row = []
    for s in range(3):
        v = clean(s, i) + random.gauss(0.0, 1.5)
        if random.random() < 0.03:
            v = random.choice((0.0, 400.0))
        row.append("0" if v == 0.0 else "400" if v == 400.0 else "%.2f" % v)
    print(",".join(row))
