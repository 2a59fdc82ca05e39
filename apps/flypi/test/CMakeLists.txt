# Unit tests of FlyPi (controller, mission path, config, prefilter, a closed-loop smoke run) and tool tests.
add_executable(test_flypi test_main.cpp)
target_link_libraries(test_flypi PRIVATE rv_flypi opencv_ts)
gtest_discover_tests(test_flypi DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "apps;flypi;accuracy" ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
