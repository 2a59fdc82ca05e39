# Unit tests of FlyPi (controller, mission path, config, IMU prefilter, a closed-loop smoke run) and tool tests.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
add_executable(test_flypi test_main.cpp test_controller.cpp test_mission_path.cpp test_config.cpp
               test_imu_prefilter.cpp test_closed_loop.cpp)
target_link_libraries(test_flypi PRIVATE rv_flypi opencv_ts)
target_include_directories(test_flypi PRIVATE ${RV_APPS_COMMON_DIR}/test)
target_compile_definitions(test_flypi PRIVATE RV_FLYPI_DATA_DIR="${PROJECT_SOURCE_DIR}/data/apps/flypi")
# gtest_discover_tests takes one label; "apps" and "flypi" come from the directory property (as in RvModule.cmake).
set_property(DIRECTORY APPEND PROPERTY LABELS apps flypi)
gtest_discover_tests(test_flypi DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT}
    PROPERTIES LABELS accuracy ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")

# Tool tests: exit codes (bad input: one stderr line), a sequence run and a short closed-loop run.
set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
set(data ${PROJECT_SOURCE_DIR}/data/apps/flypi)
file(WRITE ${out}/bad_config.yaml "%YAML:1.0\n---\ncontroller:\n   kp: [1.0, 2.0]\n")
file(WRITE ${out}/nan_mission.yaml "%YAML:1.0\n---\nwaypoints:\n  - { x: 0, y: .nan, z: 1 }\n")
file(WRITE ${out}/far_mission.yaml "%YAML:1.0\n---\nwaypoints:\n  - { x: 0, y: 0, z: 1 }\n  - { x: 40, y: 0, z: 1 }\n")
file(WRITE ${out}/empty_mission.yaml "%YAML:1.0\n---\nname: nothing\nwaypoints: []\n")
file(WRITE ${out}/small.yaml "%YAML:1.0\n---\nvo:\n   max_features: 80\nsim:\n   image_size: 160\n   settle_seconds: 1.0\n")
set(RV_LINES 1)
apps_tool_test(flypi no_mode 2 $<TARGET_FILE:flypi> --out ${out}/x)
apps_tool_test(flypi both_modes 2 $<TARGET_FILE:flypi> --simulate --sequence ${out} --out ${out}/x)
apps_tool_test(flypi unknown_option 2 $<TARGET_FILE:flypi> --simulate --mision ${data}/square.yaml --out ${out}/x)
apps_tool_test(flypi missing_sequence 2 $<TARGET_FILE:flypi> --sequence ${out}/nonexistent --out ${out}/x)
apps_tool_test(flypi not_a_sequence 2 $<TARGET_FILE:flypi> --sequence ${data} --out ${out}/x)
apps_tool_test(flypi bad_config 2 $<TARGET_FILE:flypi> --simulate --mission ${data}/square.yaml --config ${out}/bad_config.yaml --out ${out}/x)
apps_tool_test(flypi missing_config 2 $<TARGET_FILE:flypi> --simulate --mission ${data}/square.yaml --config ${out}/none.yaml --out ${out}/x)
apps_tool_test(flypi nan_waypoint 2 $<TARGET_FILE:flypi> --simulate --mission ${out}/nan_mission.yaml --out ${out}/x)
apps_tool_test(flypi unreachable_waypoint 2 $<TARGET_FILE:flypi> --simulate --mission ${out}/far_mission.yaml --out ${out}/x)
apps_tool_test(flypi empty_mission 2 $<TARGET_FILE:flypi> --simulate --mission ${out}/empty_mission.yaml --out ${out}/x)
apps_tool_test(flypi bad_seed 2 $<TARGET_FILE:flypi> --simulate --mission ${data}/square.yaml --seed -1 --out ${out}/x)
apps_tool_test(flypi slowdown_needs_budget 2 $<TARGET_FILE:flypi> --simulate --mission ${data}/square.yaml --cpu-slowdown 4 --out ${out}/x)
apps_tool_test(flypi non_empty_out 2 $<TARGET_FILE:flypi> --simulate --mission ${data}/square.yaml --out ${CMAKE_CURRENT_SOURCE_DIR})
unset(RV_LINES)
apps_tool_test(flypi simulate_smoke 0 $<TARGET_FILE:flypi> --simulate --mission ${data}/takeoff_land.yaml --config ${out}/small.yaml
               --max-seconds 3 --budget-ms 20 --out ${out}/sim --force --quiet)
add_test(NAME flypi_tool_sequence
         COMMAND ${CMAKE_COMMAND} -DOMNI_SIM=$<TARGET_FILE:omni_sim> -DFLYPI=$<TARGET_FILE:flypi> -DWORK=${out}/sequence
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/flypi_sequence_test.cmake)
set_tests_properties(flypi_tool_sequence PROPERTIES LABELS "apps;flypi")
