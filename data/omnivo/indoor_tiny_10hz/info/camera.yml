%YAML:1.0
---
model: hyperbolic_mirror
a: 2.0000000000000000e-02
b: 2.0000000000000000e-02
focal: 2.5916666666666669e+02
cx: 9.9500000000000000e+01
cy: 9.9500000000000000e+01
width: 200
height: 200
rim_radius: 2.2200000000000001e-02
self_radius_px: 1.2500000000000000e+01
R_body_camera: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
t_body_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 0., 0., 8.0000000000000002e-02 ]
camera_rate_hz: 10.
imu_rate_hz: 200.
imu_preset: good
imu_time_offset_s: 0.
gyroscope_noise_density: 1.6967999999999999e-04
gyroscope_random_walk: 1.9392999999999999e-05
accelerometer_noise_density: 2.0000000000000000e-03
accelerometer_random_walk: 3.0000000000000001e-03
