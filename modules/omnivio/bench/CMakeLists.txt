# Benchmark programs of cv::omnivo; each prints a Markdown table quoted in the module README.
add_executable(omnivo_render_bench omnivo_render_bench.cpp)
target_link_libraries(omnivo_render_bench PRIVATE opencv_omnivo)
add_executable(omnivo_vo_memory omnivo_vo_memory.cpp)
target_link_libraries(omnivo_vo_memory PRIVATE opencv_omnivo)
add_executable(omnivo_vo_cpu omnivo_vo_cpu.cpp)
target_link_libraries(omnivo_vo_cpu PRIVATE opencv_omnivo)
if(BUILD_TESTS)
  # bad input: one stderr line and exit 2; a smoke run on the bundled tiny sequence
  foreach(case "missing|--sequence|${CMAKE_CURRENT_BINARY_DIR}/no_such_sequence" "frames|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--frames|0"
               "method|--sequence|${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny|--method|sideways")
    string(REPLACE "|" ";" args "${case}")
    list(POP_FRONT args name)
    string(REPLACE ";" "|" cmd "$<TARGET_FILE:omnivo_vo_cpu>;${args}")
    add_test(NAME omnivo_bench_vo_cpu_bad_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=2 -DSTDERR_LINES=1
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/../tools/expect_exit.cmake)
    set_tests_properties(omnivo_bench_vo_cpu_bad_${name} PROPERTIES LABELS "bench;omnivo")
  endforeach()
  add_test(NAME omnivo_bench_vo_cpu_smoke COMMAND omnivo_vo_cpu --sequence ${RV_TEST_DATA_DIR}/omnivo/office_eight_tiny)
  set_tests_properties(omnivo_bench_vo_cpu_smoke PROPERTIES LABELS "bench;omnivo")
endif()
