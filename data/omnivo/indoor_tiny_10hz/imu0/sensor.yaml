# EuRoC / Kalibr sensor description (written by cv::omnidata::writeSensorYaml)
sensor_type: imu
# sensor-to-body transform
T_BS:
  cols: 4
  rows: 4
  data: [1, 0, 0, 0,
         0, 1, 0, 0,
         0, 0, 1, 0,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 200
gyroscope_noise_density: 0.00016968     # rad / s / sqrt(Hz)
gyroscope_random_walk: 1.9393e-05       # rad / s^2 / sqrt(Hz)
accelerometer_noise_density: 0.002  # m / s^2 / sqrt(Hz)
accelerometer_random_walk: 0.003    # m / s^3 / sqrt(Hz)
