%YAML:1.0
---
# A config that sets the gyro bias sigma of the static initialisation itself (test_config.cpp).
vo:
  initial_gyro_bias_sigma: 0.002
