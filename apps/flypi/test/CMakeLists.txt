# Unit tests of FlyPi (controller, mission path, config, IMU prefilter, a closed-loop smoke run) and tool tests.
add_executable(test_flypi test_main.cpp test_controller.cpp test_mission_path.cpp test_config.cpp
               test_imu_prefilter.cpp test_closed_loop.cpp)
target_link_libraries(test_flypi PRIVATE rv_flypi opencv_ts)
target_compile_definitions(test_flypi PRIVATE RV_FLYPI_DATA_DIR="${PROJECT_SOURCE_DIR}/data/apps/flypi")
gtest_discover_tests(test_flypi DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "apps;flypi;accuracy" ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
