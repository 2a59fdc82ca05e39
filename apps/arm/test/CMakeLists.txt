# Unit tests of the arm app (world primitives, world files, perception adapter, closed loop) and tool tests.
add_executable(test_arm test_main.cpp test_world.cpp test_task.cpp test_perceiver.cpp test_executor.cpp test_loop.cpp)
target_link_libraries(test_arm PRIVATE rv_arm opencv_ts)
target_include_directories(test_arm PRIVATE ${RV_APPS_COMMON_DIR}/test)
set_property(DIRECTORY APPEND PROPERTY LABELS apps arm)
gtest_discover_tests(test_arm DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT}
    PROPERTIES LABELS accuracy ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")

# Tool tests: exit codes (bad input: one stderr line), scenario 2 end to end, a fault run, an impossible goal.
set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
set(data ${PROJECT_SOURCE_DIR}/data/apps/arm)
file(MAKE_DIRECTORY ${out})
file(WRITE ${out}/bad_scene.yml "%YAML:1.0\n---\nobjects:\n  - { name: cup, shape: cone, size: [0.02, 0.02, 0.02], colour: [1, 2, 3] }\n")
file(WRITE ${out}/bad_faults.yml "%YAML:1.0\n---\nfaults:\n  - { kind: drop, step: -3 }\n")
file(WRITE ${out}/unknown_object_faults.yml "%YAML:1.0\n---\nfaults:\n  - { kind: missing, object: spoon }\n")
set(RV_LINES 1)
apps_tool_test(arm no_mode 2 $<TARGET_FILE:arm> --scenario 2 --out ${out}/x)
apps_tool_test(arm no_world 2 $<TARGET_FILE:arm> --simulate --out ${out}/x)
apps_tool_test(arm both_worlds 2 $<TARGET_FILE:arm> --simulate --scenario 2 --scene ${data}/scenario2.yml --out ${out}/x)
apps_tool_test(arm bad_scenario 2 $<TARGET_FILE:arm> --simulate --scenario 7 --out ${out}/x)
apps_tool_test(arm unknown_goal_object 2 $<TARGET_FILE:arm> --simulate --scenario 2 --goal "pick_and_place spoon plate" --out ${out}/x)
apps_tool_test(arm unknown_goal_action 2 $<TARGET_FILE:arm> --simulate --scenario 2 --goal "fly cutting_board plate" --out ${out}/x)
apps_tool_test(arm bad_scene 2 $<TARGET_FILE:arm> --simulate --scene ${out}/bad_scene.yml --goal "grasp cup" --out ${out}/x)
apps_tool_test(arm missing_scene 2 $<TARGET_FILE:arm> --simulate --scene ${out}/none.yml --out ${out}/x)
apps_tool_test(arm bad_faults 2 $<TARGET_FILE:arm> --simulate --scenario 2 --faults ${out}/bad_faults.yml --out ${out}/x)
apps_tool_test(arm unknown_fault_object 2 $<TARGET_FILE:arm> --simulate --scenario 2 --faults ${out}/unknown_object_faults.yml --out ${out}/x)
apps_tool_test(arm bad_view 2 $<TARGET_FILE:arm> --simulate --scenario 2 --view 10 --out ${out}/x)
apps_tool_test(arm unknown_option 2 $<TARGET_FILE:arm> --simulate --scenario 2 --sed 3 --out ${out}/x)
apps_tool_test(arm non_empty_out 2 $<TARGET_FILE:arm> --simulate --scenario 2 --out ${CMAKE_CURRENT_SOURCE_DIR})
apps_tool_test(arm impossible_goal 1 $<TARGET_FILE:arm> --simulate --scenario 4 --faults ${data}/faults_missing_knife.yml
               --out ${out}/missing --force --quiet)
# A sensor disconnected after step 1: the defined stop (exit 1, the reason on one stderr line).
apps_tool_test(arm disconnect 1 $<TARGET_FILE:arm> --simulate --scenario 2 --faults ${data}/faults_disconnect.yml
               --out ${out}/disconnect --force --quiet)
unset(RV_LINES)
apps_tool_test(arm scenario2 0 $<TARGET_FILE:arm> --simulate --scenario 2 --out ${out}/scenario2 --force --quiet)
apps_tool_test(arm scenario2_drop 0 $<TARGET_FILE:arm> --simulate --scenario 2 --faults ${data}/faults_drop.yml
               --out ${out}/drop --force --quiet)
