# The soak runs of issue #17 ("a soak run: VO over 10^5 frames and the EPF over 10^5 frames of video with memory
# flat"): epf_soak and omnivo_soak sample the resident memory every block of frames (bench/soak_monitor.hpp).
# The full runs take tens of minutes (module READMEs, "Soak run"); CTest runs them for 300 frames (label bench):
# the program runs end to end, every pose is finite, the output agrees between the EPF's two entry points, and the
# resident set after the warm-up stays within the bound (at 300 frames a check of the bookkeeping, not of a leak).
if(TARGET opencv_epf)
  add_executable(epf_soak epf_soak.cpp)
  target_link_libraries(epf_soak PRIVATE opencv_epf opencv_core opencv_imgproc opencv_imgcodecs robovision_common)
  target_compile_definitions(epf_soak PRIVATE RV_EPF_IMAGES_DIR="${RV_TEST_DATA_DIR}/epf/images")
endif()
if(TARGET opencv_omnivio AND TARGET opencv_omnisim)
  add_executable(omnivo_soak omnivo_soak.cpp)
  target_link_libraries(omnivo_soak PRIVATE opencv_omnivio opencv_omnisim robovision_common)
  # the rendered flights and small-image options of the omnivio tests (test_support, header-only)
  target_include_directories(omnivo_soak PRIVATE ${PROJECT_SOURCE_DIR}/modules/omnivio/test)
endif()
if(BUILD_TESTS)
  if(TARGET epf_soak)
    add_test(NAME bench_epf_soak_smoke COMMAND epf_soak --frames 300 --every 30 --size 160x120)
    add_test(NAME bench_epf_soak_bad_size
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:epf_soak>|--size|640by480" -DEXPECTED=2 -DSTDERR_LINES=1
                     -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(bench_epf_soak_smoke bench_epf_soak_bad_size PROPERTIES LABELS "bench;epf")
  endif()
  if(TARGET omnivo_soak)
    add_test(NAME bench_omnivo_soak_smoke COMMAND omnivo_soak --frames 300 --every 30 --warmup 0.3 --size 160)
    add_test(NAME bench_omnivo_soak_bad_frames
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:omnivo_soak>|--frames|0" -DEXPECTED=2 -DSTDERR_LINES=1
                     -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
    set_tests_properties(bench_omnivo_soak_smoke bench_omnivo_soak_bad_frames PROPERTIES LABELS "bench;omnivio;omni")
  endif()
endif()
