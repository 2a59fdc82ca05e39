# Benchmark programs that print the Markdown tables quoted in the module README. Not part of CTest except a
# --quick smoke run of each (they are slow in full).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo ximgproc xphoto)

add_library(epf_bench_util STATIC bench_util.cpp)
target_link_libraries(epf_bench_util PUBLIC opencv_core opencv_imgproc opencv_imgcodecs robovision_common)
target_include_directories(epf_bench_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/../tools)  # epf_noise_protocol.hpp, shared with the tools

function(epf_bench name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE epf_bench_util opencv_epf opencv_core opencv_imgproc opencv_imgcodecs
      opencv_photo opencv_ximgproc opencv_xphoto)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

epf_bench(epf_quality_2d)
epf_bench(epf_quality_1d)
epf_bench(epf_speed heap_counter.cpp)
if(TARGET epf_speed)
  target_compile_definitions(epf_speed PRIVATE EPF_BUNDLED_IMAGES="${RV_TEST_DATA_DIR}/epf/images")
endif()
epf_bench(epf_plot_1d)
epf_bench(epf_goal_speed)
if(TARGET epf_goal_speed)
  target_compile_definitions(epf_goal_speed PRIVATE EPF_BUNDLED_IMAGES="${RV_TEST_DATA_DIR}/epf/images")
endif()

if(BUILD_TESTS)
  set(smoke_dir ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  add_test(NAME epf_bench_quality_2d_quick COMMAND epf_quality_2d --quick --no-table2
      --data ${RV_TEST_DATA_DIR}/epf/images --images fruits --out ${smoke_dir}/q2d)
  add_test(NAME epf_bench_quality_2d_auto_diag COMMAND epf_quality_2d --auto-diag --models elem20
      --data ${RV_TEST_DATA_DIR}/epf/images --tune-images fruits --grey-report-images apple)
  add_test(NAME epf_bench_quality_1d_quick COMMAND epf_quality_1d --quick)
  add_test(NAME epf_bench_speed_quick COMMAND epf_speed --quick)
  add_test(NAME epf_bench_plot_1d COMMAND epf_plot_1d --out ${smoke_dir}/plot_1d.png)
  add_test(NAME epf_bench_goal_speed_quick COMMAND epf_goal_speed --quick)
  set_tests_properties(epf_bench_quality_2d_quick epf_bench_quality_2d_auto_diag epf_bench_quality_1d_quick epf_bench_speed_quick
      epf_bench_plot_1d epf_bench_goal_speed_quick PROPERTIES LABELS "bench;epf" TIMEOUT 60)
endif()
