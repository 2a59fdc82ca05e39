# WheelPi tests: unit tests of the pipeline, config and closed loop (test_wheelpi), and tool tests of the program
# (exit codes, malformed / short wheel files, a smoke run). Labels: apps, wheelpi.
set_property(DIRECTORY APPEND PROPERTY LABELS apps wheelpi)  # every test here (gtest's PROPERTIES takes one label)
add_executable(test_wheelpi test_main.cpp test_pipeline.cpp test_config.cpp test_closed_loop.cpp test_heading.cpp
               test_standstill.cpp)
target_link_libraries(test_wheelpi PRIVATE rv_wheelpi robovision_common opencv_ts)
gtest_discover_tests(test_wheelpi DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT}
    PROPERTIES LABELS accuracy ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")

set(data ${PROJECT_SOURCE_DIR}/data/apps/wheelpi)
set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
set(seq ${out}/seq)
set(wp $<TARGET_FILE:wheelpi>)
# A short rendered ground sequence (indoor circle, 160 px, 90 frames: the VO initialises at about frame 30) shared
# by the sequence tests.
add_test(NAME wheelpi_make_sequence COMMAND omni_sim --scene indoor --vehicle ground --out ${seq} --frames 90
         --size 160 --supersample 1 --camera-rate 15 --force)
set_tests_properties(wheelpi_make_sequence PROPERTIES LABELS "apps;wheelpi" FIXTURES_SETUP wheelpi_seq)
# Copies of it with a malformed and an early-ending wheels0/data.csv.
add_test(NAME wheelpi_make_bad_wheels COMMAND ${CMAKE_COMMAND} -DSEQ=${seq} -DOUT=${out}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_wheels.cmake)
set_tests_properties(wheelpi_make_bad_wheels PROPERTIES LABELS "apps;wheelpi" FIXTURES_SETUP wheelpi_bad
                     FIXTURES_REQUIRED wheelpi_seq)

set(RV_LINES 1)
apps_tool_test(wheelpi no_args 2 ${wp})
apps_tool_test(wheelpi both_modes 2 ${wp} --simulate --sequence ${seq} --out ${out}/x)
apps_tool_test(wheelpi no_mission 2 ${wp} --simulate --out ${out}/x)
apps_tool_test(wheelpi bad_sensors 2 ${wp} --sequence ${seq} --out ${out}/x --sensors lidar)
apps_tool_test(wheelpi bad_config_value 2 ${wp} --sequence ${seq} --out ${out}/x --config ${data}/test/bad_track.yaml)
apps_tool_test(wheelpi bad_config_word 2 ${wp} --sequence ${seq} --out ${out}/x --config ${data}/test/bad_sensors.yaml)
apps_tool_test(wheelpi missing_config 2 ${wp} --sequence ${seq} --out ${out}/x --config ${data}/test/none.yaml)
apps_tool_test(wheelpi mission_not_on_ground 2 ${wp} --simulate --mission ${data}/test/mission_z.yaml --out ${out}/x)
apps_tool_test(wheelpi simulate_vo_only 2 ${wp} --simulate --mission ${data}/test/mission_short.yaml --out ${out}/x --sensors vo)
apps_tool_test(wheelpi missing_sequence 2 ${wp} --sequence ${out}/nonexistent --out ${out}/x)
apps_tool_test(wheelpi non_empty_out 2 ${wp} --sequence ${seq} --out ${CMAKE_CURRENT_SOURCE_DIR} --sensors wheels)
apps_tool_test(wheelpi malformed_wheels 2 ${wp} --sequence ${out}/seq_malformed --out ${out}/malformed --force)
unset(RV_LINES)
set_tests_properties(wheelpi_tool_bad_sensors wheelpi_tool_bad_config_value wheelpi_tool_bad_config_word
                     wheelpi_tool_missing_config wheelpi_tool_non_empty_out wheelpi_tool_both_modes
                     PROPERTIES FIXTURES_REQUIRED wheelpi_seq)
set_tests_properties(wheelpi_tool_malformed_wheels PROPERTIES FIXTURES_REQUIRED wheelpi_bad)
# Defined behaviour for a wheel file that ends early: a warning, the run goes on to its summary line.
add_test(NAME wheelpi_tool_short_wheels COMMAND wheelpi --sequence ${out}/seq_short --out ${out}/short --force --quiet)
set_tests_properties(wheelpi_tool_short_wheels PROPERTIES FIXTURES_REQUIRED wheelpi_bad LABELS "apps;wheelpi"
                     PASS_REGULAR_EXPRESSION "the wheels end early.*final drift")
# Smoke runs: every sensor combination on the sequence, and a short closed loop.
foreach(s wheels vo vo+imu all)
  string(REPLACE "+" "_" name ${s})
  apps_tool_test(wheelpi sequence_${name} 0 ${wp} --sequence ${seq} --out ${out}/run_${name} --sensors ${s} --force --quiet)
  set_tests_properties(wheelpi_tool_sequence_${name} PROPERTIES FIXTURES_REQUIRED wheelpi_seq)
endforeach()
apps_tool_test(wheelpi simulate_smoke 0 ${wp} --simulate --mission ${data}/test/mission_short.yaml
               --config ${data}/test/indoor_short.yaml --out ${out}/sim --force --quiet)
# A mission waypoint's hover is a stop of the closed loop.
add_test(NAME wheelpi_tool_simulate_stop COMMAND wheelpi --simulate --mission ${data}/test/mission_stop.yaml
         --config ${data}/test/indoor_short.yaml --sensors wheels+imu --out ${out}/stop --force --quiet)
set_tests_properties(wheelpi_tool_simulate_stop PROPERTIES LABELS "apps;wheelpi"
                     PASS_REGULAR_EXPRESSION "closed loop finished, [0-9.]+ m in [0-9.]+ s, 1 stops")
