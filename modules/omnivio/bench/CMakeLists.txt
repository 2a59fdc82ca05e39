# Benchmark programs of cv::omnivio; each prints a Markdown table quoted in the module README.

# CTest entries omnivio_bench_<prefix>_bad_<name>: the program given bad arguments prints one stderr line and exits
# with 2. Each case is "name|arg|arg...".
function(omnivio_bench_bad_input target prefix)
  if(NOT BUILD_TESTS)
    return()
  endif()
  foreach(case ${ARGN})
    string(REPLACE "|" ";" args "${case}")
    list(POP_FRONT args name)
    string(REPLACE ";" "|" cmd "$<TARGET_FILE:${target}>;${args}")
    add_test(NAME omnivio_bench_${prefix}_bad_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=2 -DSTDERR_LINES=1
                     -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(omnivio_bench_${prefix}_bad_${name} PROPERTIES LABELS "bench;omnivio;omni")
  endforeach()
endfunction()

# omnivo_vo_memory links omnisim for omni_sim's camera rig (Flight::cameraToBody).
if(TARGET opencv_omnisim)
  add_executable(omnivo_vo_memory omnivo_vo_memory.cpp)
  target_link_libraries(omnivo_vo_memory PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  # issue #17: degraded sensor data over many seeds (renders its flights; minutes, not in CTest but its bad input)
  add_executable(omnivo_degraded_bench omnivo_degraded_bench.cpp)
  target_link_libraries(omnivo_degraded_bench PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  omnivio_bench_bad_input(omnivo_degraded_bench degraded "seeds|--seeds|5-2" "cases|--cases|lens-covered,fog")
  # issue #19: NEES / NIS of the fused EKF over many seeds (renders its flights; minutes, not in CTest but its bad input)
  add_executable(omnivo_consistency_bench omnivo_consistency_bench.cpp)
  target_link_libraries(omnivo_consistency_bench PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  omnivio_bench_bad_input(omnivo_consistency_bench consistency "seeds|--seeds|3-1" "flight|--flights|office_eight,moon")
endif()
add_executable(omnivo_vo_cpu omnivo_vo_cpu.cpp)
target_link_libraries(omnivo_vo_cpu PRIVATE opencv_omnivio robovision_common)
omnivio_bench_bad_input(omnivo_vo_cpu vo_cpu "missing|--sequence|${CMAKE_CURRENT_BINARY_DIR}/no_such_sequence"
                        "frames|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--frames|0"
                        "method|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--method|sideways"
                        "imu_missing|--sequence|${RV_TEST_DATA_DIR}/omnivo/vo_no_imu|--imu")
if(BUILD_TESTS)
  # a smoke run on the bundled tiny sequence
  add_test(NAME omnivio_bench_vo_cpu_smoke COMMAND omnivo_vo_cpu --sequence ${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny)
  # the same with the sequence's IMU fed (its rig from cam0/sensor.yaml)
  add_test(NAME omnivio_bench_vo_cpu_imu_smoke
           COMMAND omnivo_vo_cpu --sequence ${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny --imu)
  set_tests_properties(omnivio_bench_vo_cpu_smoke omnivio_bench_vo_cpu_imu_smoke PROPERTIES LABELS "bench;omnivio;omni")
endif()
