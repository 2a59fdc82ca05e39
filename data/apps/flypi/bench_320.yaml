%YAML:1.0
---
# FlyPi configuration of bench/flypi_bench (320 x 320 images: the renderer, not the estimator, bounds the
# bench time on the shared 2-core host). Every key is optional (the defaults are shown); a present key must be valid.
# (cv::FileStorage keeps a comment after a text value as part of the text: comments go on their own lines.)
#
# calibration = OCamCalib calib_results.txt, relative to this file (default the sequence's or the simulator's)
# calibration: calib_results.txt
imu:
   # EKF noise densities, a preset (ideal, good = ADIS16448 of EuRoC, cheap) or the four Kalibr densities
   preset: good
   # gyro_noise_density: 1.6968e-4
   # gyro_random_walk: 1.9393e-5
   # acc_noise_density: 2.0e-3
   # acc_random_walk: 3.0e-3
vo:
   use_imu: true
   max_features: 160
   window: 10
   keyframe_parallax_deg: 2.0
   init_parallax_deg: 2.0
   imu_init_seconds: 0.05
   # relative sigma of the visual scale when a VO segment starts; its value comes from the EKF's metric
   # displacement since the VO's reference frame (tuned on seed 0: 1.0 let the first VO updates swing it)
   initial_scale_sigma: 0.2
   # map reuse on revisits (omnivio RevisitOptions): anchor maps kept while the EKF's camera sigmas are small,
   # matched again when the eight passes its crossing and start region later. Off: on four report seeds with the
   # same base it helped two and hurt two (README, "Map reuse on revisits") and its matches push the CPU p99 past 10 ms
   revisit:
      enabled: false
      max_anchors: 12
      anchor_spacing: 0.6
      anchor_max_position_sigma: 0.05
      anchor_max_rotation_sigma: 0.02
      anchor_window_seconds: 4
      near_distance: 0.5
      near_angle_deg: 30
      min_anchor_age: 5
      attempt_interval: 3
      min_inliers: 12
      covariance_scale: 4
      chi2_gate: 16.81
# causal EPF on the IMU streams (thesis chapter 4); window and history in samples;
# delay_samples 0 = latency-free (output at the newest sample), 2 = centred 5-sample window (10 ms at 200 Hz)
epf:
   enabled: true
   window: 5
   history: 15
   delay_samples: 0
   gyro_threshold: 0.05
   acc_threshold: 0.6
# PID gains per world axis x, y, z
controller:
   kp: [3.0, 3.0, 4.0]
   kd: [2.8, 2.8, 3.2]
   ki: [0.4, 0.4, 0.8]
   max_integral: 0.5
   max_tilt_deg: 30
   max_up_acc: 5.0
   max_down_acc: 4.0
# closed-loop simulation (flypi --simulate); the EKF static start then averages settle_seconds - 0.5 s at least
sim:
   image_size: 320
   supersample: 2
   camera_rate: 30
   imu_rate: 200
   imu_preset: good
   settle_seconds: 2.0
   vision_height: 0.3
   speed: 0.5
   timeout_seconds: 30
   # the mission holds at its first hover waypoint until the EKF knows the visual scale to this relative sigma
   # (0: no hold), at most ready_timeout_seconds
   ready_scale_sigma: 0.02
   ready_timeout_seconds: 10
   attitude_time_constant: 0.08
   drag: 0.3
   wind: [0.0, 0.0, 0.0]
   gust_sigma: 0.0
   bounds:
      min: [-5.0, -3.5, 0.0]
      max: [5.0, 3.5, 2.5]
