# Unit tests of the arm app (world primitives, world files, perception adapter, closed loop) and tool tests.
add_executable(test_arm test_main.cpp test_world.cpp test_task.cpp test_perceiver.cpp test_loop.cpp)
target_link_libraries(test_arm PRIVATE rv_arm opencv_ts)
target_include_directories(test_arm PRIVATE ${RV_APPS_COMMON_DIR}/test)
set_property(DIRECTORY APPEND PROPERTY LABELS apps arm)
gtest_discover_tests(test_arm DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS accuracy ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
