# Command-line tools of cv::epf (issue #2, section 5): programs over folders of images and CSV files.
# Added by modules/epf/CMakeLists.txt (standalone build).
function(epf_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE opencv_epf opencv_core opencv_imgproc opencv_imgcodecs)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE robovision_common)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

epf_tool(epf_denoise_folder)
epf_tool(epf_denoise_csv)

if(BUILD_TESTS)
  # Command-line tests: test_tools.cmake writes its own tiny data (ASCII PPM/PGM images, CSV files) into
  # the build tree, runs the tools and checks exit codes, messages and outputs.
  foreach(tool folder csv)
    add_test(NAME epf_tool_denoise_${tool}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:epf_denoise_${tool}> -DCASES=${tool}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tool_test_${tool}
                     -DEXAMPLE_CSV=${RV_TEST_DATA_DIR}/epf/signals/range_sensors.csv
                     -DRGBA_PNG=${CMAKE_CURRENT_SOURCE_DIR}/testdata/rgba.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/test_tools.cmake)
    set_tests_properties(epf_tool_denoise_${tool} PROPERTIES LABELS "tools;epf" TIMEOUT 60)
  endforeach()
  # Ctrl-C in the middle of a folder of 200 photos: exit 130, only whole PNG files, the CSV of those done.
  set(_stop ${CMAKE_CURRENT_BINARY_DIR}/tool_test_stop)
  add_test(NAME epf_tool_denoise_folder_interrupt
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test_stop_signal.sh
                   --copies 200 ${RV_TEST_DATA_DIR}/epf/images/fruits.jpg ${_stop}/in
                   --watch ${_stop}/out --expect ${_stop}/psnr.csv --
                   $<TARGET_FILE:epf_denoise_folder> --in ${_stop}/in --out ${_stop}/out --add-noise
                   --csv ${_stop}/psnr.csv)
  set_tests_properties(epf_tool_denoise_folder_interrupt PROPERTIES LABELS "tools;epf" TIMEOUT 90)
endif()
