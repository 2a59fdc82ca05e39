# EuRoC / Kalibr sensor description (written by cv::omnivo::writeSensorYaml)
sensor_type: camera
# sensor-to-body transform
T_BS:
  cols: 4
  rows: 4
  data: [1, 0, 0, 0,
         0, 1, 0, 0,
         0, 0, 1, 0.08,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 30
resolution: [480, 480]
