# Tools: secperc_sim (synthetic RGB-D scenes and action sequences) and secperc (segment / sec / recognise /
# reason), see modules/secperc/README.md. Built in the standalone build and inside an OpenCV tree (the module's
# tool tests run them in both).
get_filename_component(secperc_data_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../../data" ABSOLUTE)
if(COMMAND ocv_define_module)
  set(secperc_bin_dir "${OPENCV_BIN_INSTALL_PATH}")
else()
  set(secperc_bin_dir "${CMAKE_INSTALL_BINDIR}")
endif()
add_executable(secperc_sim secperc_sim.cpp tool_common.cpp)
add_executable(secperc secperc_tool.cpp tool_common.cpp)
add_executable(secperc_eval secperc_eval.cpp tool_common.cpp)
foreach(t secperc_sim secperc secperc_eval)
  if(COMMAND ocv_define_module)
    # OpenCV's module targets carry no usage requirements: include folders explicitly, the shared program
    # helpers (rv::cli, rv::JsonWriter) found relative to the module
    target_link_libraries(${t} PRIVATE opencv_secperc opencv_sec opencv_imgproc opencv_imgcodecs opencv_calib3d)
    ocv_target_include_modules_recurse(${t} opencv_secperc opencv_sec opencv_imgproc opencv_imgcodecs opencv_calib3d)
    target_include_directories(${t} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../../common/include")
  else()
    target_link_libraries(${t} PRIVATE opencv_secperc robovision_common)
  endif()
  set_target_properties(${t} PROPERTIES CXX_STANDARD 17)
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  target_compile_definitions(${t} PRIVATE SECPERC_DEFAULT_DATA_DIR="${secperc_data_dir}")
  install(TARGETS ${t} RUNTIME DESTINATION ${secperc_bin_dir})
endforeach()
