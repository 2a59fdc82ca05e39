# Planner benchmark: generated cluttered scenes (20 objects with towers), prints a Markdown table.
add_executable(sec_bench_planner bench_planner.cpp)
target_link_libraries(sec_bench_planner PRIVATE opencv_sec)
target_compile_definitions(sec_bench_planner PRIVATE SEC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data/sec")

# Reference answers of the planner for test_plan_reference.cpp (see the header of the source).
add_executable(sec_plan_reference sec_plan_reference.cpp)
target_link_libraries(sec_plan_reference PRIVATE opencv_sec)
target_compile_definitions(sec_plan_reference PRIVATE SEC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data/sec")

# Planner scaling with clutter (issue #14): the table and curve of the README.
add_executable(sec_plan_scaling sec_plan_scaling.cpp)
target_link_libraries(sec_plan_scaling PRIVATE opencv_sec robovision_common opencv_imgproc opencv_imgcodecs)
target_compile_definitions(sec_plan_scaling PRIVATE SEC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data/sec")

# Smoke runs under CTest (label bench): the scaling table in its quick form, and its bad-input exit code.
if(BUILD_TESTS)
  add_test(NAME sec_bench_plan_scaling_quick COMMAND sec_plan_scaling --quick)
  add_test(NAME sec_bench_plan_scaling_bad_input COMMAND sec_plan_scaling --seeds 0)
  set_tests_properties(sec_bench_plan_scaling_bad_input PROPERTIES
      PASS_REGULAR_EXPRESSION "^sec_plan_scaling: option --seeds: 0 is outside \\[1, 100\\]")
  set_tests_properties(sec_bench_plan_scaling_quick sec_bench_plan_scaling_bad_input
      PROPERTIES LABELS "bench;sec" TIMEOUT 60)
endif()
