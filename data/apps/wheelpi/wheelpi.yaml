%YAML:1.0
---
# WheelPi config: every key is optional; these are the defaults. wheelpi --config FILE.
# (cv::FileStorage reads a comment after a word as part of it: comments go on their own lines.)
# sensors: wheels | wheels+imu | vo | vo+imu | all (wheelpi --sensors overrides)
sensors: all
# EKF IMU noise preset ideal | good | cheap; a sequence's imu0/sensor.yaml takes precedence
imu_noise: good
# longer pauses of the wheel stream (s) are counted and reported
max_wheel_gap_s: 0.2
# Differential drive; wheels0/data.csv holds rim speeds in m/s. Sigmas: forward m/s plus a fraction of the
# speed (unmodelled slip), lateral and vertical body velocity m/s (the non-holonomic constraint), height m
# (planar: the body stays at its start height).
wheels:
  track_width: 0.30
  forward_sigma: 0.02
  forward_slip_sigma: 0.05
  lateral_sigma: 0.05
  vertical_sigma: 0.02
  planar: true
  height_sigma: 0.02
# Online wheel calibration (wheels+imu and all): per-wheel speed scales and the track width as EKF states.
# Prior sigmas (scale: relative; track width: relative to wheels.track_width), random walks per sqrt(s)
# (track width in m), and the yaw-rate row (wheels' (r - l) / track against the gyro over an interval of
# yaw_rate_interval_s, sigma rad/s).
calibration:
  enabled: false
  scale_sigma: 0.05
  track_width_sigma: 0.03
  scale_random_walk: 0.0001
  track_width_random_walk: 0
  use_yaw_rate: true
  yaw_rate_sigma: 0.02
  yaw_rate_interval_s: 0.5
# Standstill updates (wheels+imu and all): while both wheels read at most wheel_speed m/s and the gyro scatters
# by at most max_gyro_scatter rad/s RMS, every window_s seconds of the stop give a zero-angular-rate row (the
# mean gyro is its bias, zero_rate) and, with velocity_sigma > 0 (m/s), a zero-velocity row.
standstill:
  enabled: true
  wheel_speed: 0.001
  window_s: 0.5
  max_gyro_scatter: 0.05
  zero_rate: true
  velocity_sigma: 0
# method: inverse | forward | frame-to-frame. The robot starts at rest: the IMU initialisation averages
# imu_init_s seconds and trusts its gyro bias to the sigma of that window's mean (gyro_bias_from_rest: true,
# from the IMU noise) or, with gyro_bias_from_rest: false, to initial_gyro_bias_sigma rad/s (a file that gives
# initial_gyro_bias_sigma without gyro_bias_from_rest means that sigma); VO poses enter the EKF with
# vision_covariance_scale times their covariance plus the drift allowances (groundVoOptions()).
vo:
  method: inverse
  max_features: 160
  window: 10
  imu_init_s: 0.9
  initial_gyro_bias_sigma: 0.001
  gyro_bias_from_rest: true
  vision_covariance_scale: 10
  vision_rotation_drift: 0.003
  vision_drift_rate: 0.01
# wheelpi --simulate only. scene: urban_canyon | indoor; imu_preset: ideal | good | cheap; slip: longitudinal
# wheel slip (the encoders over-read by 1 + slip); lateral_slip: s, sideways skid speed = lateral_slip * v * yaw
# rate; cruise_speed: m/s (a mission's speed wins); lookahead: m (pure pursuit).
simulation:
  scene: urban_canyon
  seed: 0
  imu_preset: good
  image_size: 320
  supersample: 1
  camera_rate_hz: 15
  control_rate_hz: 50
  max_duration_s: 600
  slip: 0.0
  lateral_slip: 0.0
  cruise_speed: 1.5
  lookahead: 1.0
  wheel_rate_hz: 50
  ticks_per_revolution: 1024
  wheel_radius: 0.05
  wheel_speed_noise: 0.005
