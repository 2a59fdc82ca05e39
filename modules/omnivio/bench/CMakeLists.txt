# Benchmark programs of cv::omnivio; each prints a Markdown table quoted in the module README.
# omnivo_vo_memory links omnisim for omni_sim's camera rig (Flight::cameraToBody).
if(TARGET opencv_omnisim)
  add_executable(omnivo_vo_memory omnivo_vo_memory.cpp)
  target_link_libraries(omnivo_vo_memory PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  # issue #17: degraded sensor data over many seeds (renders its flights; minutes, not in CTest but its bad input)
  add_executable(omnivo_degraded_bench omnivo_degraded_bench.cpp)
  target_link_libraries(omnivo_degraded_bench PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  if(BUILD_TESTS)
    add_test(NAME omnivio_bench_degraded_bad_seeds
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:omnivo_degraded_bench>|--seeds|5-2" -DEXPECTED=2
                     -DSTDERR_LINES=1 -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    add_test(NAME omnivio_bench_degraded_bad_cases
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:omnivo_degraded_bench>|--cases|lens-covered,fog" -DEXPECTED=2
                     -DSTDERR_LINES=1 -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(omnivio_bench_degraded_bad_seeds omnivio_bench_degraded_bad_cases
                         PROPERTIES LABELS "bench;omnivio;omni")
  endif()
  # issue #19: NEES / NIS of the fused EKF over many seeds (renders its flights; minutes, not in CTest but its bad input)
  add_executable(omnivo_consistency_bench omnivo_consistency_bench.cpp)
  target_link_libraries(omnivo_consistency_bench PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  if(BUILD_TESTS)
    add_test(NAME omnivio_bench_consistency_bad_seeds
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:omnivo_consistency_bench>|--seeds|3-1" -DEXPECTED=2
                     -DSTDERR_LINES=1 -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    add_test(NAME omnivio_bench_consistency_bad_flight
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:omnivo_consistency_bench>|--flights|office_eight,moon" -DEXPECTED=2
                     -DSTDERR_LINES=1 -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(omnivio_bench_consistency_bad_seeds omnivio_bench_consistency_bad_flight
                         PROPERTIES LABELS "bench;omnivio;omni")
  endif()
endif()
add_executable(omnivo_vo_cpu omnivo_vo_cpu.cpp)
target_link_libraries(omnivo_vo_cpu PRIVATE opencv_omnivio robovision_common)
if(BUILD_TESTS)
  # bad input: one stderr line and exit 2; a smoke run on the bundled tiny sequence
  foreach(case "missing|--sequence|${CMAKE_CURRENT_BINARY_DIR}/no_such_sequence" "frames|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--frames|0"
               "method|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--method|sideways")
    string(REPLACE "|" ";" args "${case}")
    list(POP_FRONT args name)
    string(REPLACE ";" "|" cmd "$<TARGET_FILE:omnivo_vo_cpu>;${args}")
    add_test(NAME omnivio_bench_vo_cpu_bad_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=2 -DSTDERR_LINES=1
                     -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(omnivio_bench_vo_cpu_bad_${name} PROPERTIES LABELS "bench;omnivio;omni")
  endforeach()
  add_test(NAME omnivio_bench_vo_cpu_smoke COMMAND omnivo_vo_cpu --sequence ${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny)
  set_tests_properties(omnivio_bench_vo_cpu_smoke PROPERTIES LABELS "bench;omnivio;omni")
endif()
