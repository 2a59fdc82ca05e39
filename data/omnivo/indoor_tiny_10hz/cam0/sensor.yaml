# EuRoC / Kalibr sensor description (written by cv::omnidata::writeSensorYaml)
sensor_type: camera
# sensor-to-body transform
T_BS:
  cols: 4
  rows: 4
  data: [1, 0, 0, 0,
         0, 1, 0, 0,
         0, 0, 1, 0.08,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 10
resolution: [200, 200]
