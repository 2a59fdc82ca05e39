# The `sec` command-line tool: show / afford / plan / pddl / draw (see modules/sec/README.md).
# Built in the standalone build and inside an OpenCV tree (the module's tests run it in both).
# SEC_DATA_DIR (set by the module) is the repository's data/sec, the tool's default before installation.
if(COMMAND ocv_define_module)
  set(sec_bin_dir "${OPENCV_BIN_INSTALL_PATH}")
  set(sec_data_dir "${OPENCV_OTHER_INSTALL_PATH}/sec")
else()
  set(sec_bin_dir "${CMAKE_INSTALL_BINDIR}")
  set(sec_data_dir "${CMAKE_INSTALL_DATADIR}/robovision/sec")
endif()
# The subcommands as a static library (runSecTool, sec_tool.hpp): the tool's main() and the fuzz target of its
# command line (fuzz/fuzz_sec_tool_args.cpp) run the same code.
add_library(sec_tool_lib STATIC sec_tool.cpp scene_drawing.cpp)
# the shared program helpers (common/include: one JSON writer), found relative to the module in both builds
target_include_directories(sec_tool_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../../../common/include)
target_link_libraries(sec_tool_lib PUBLIC opencv_sec opencv_imgproc opencv_imgcodecs)
if(COMMAND ocv_target_include_modules_recurse)
  # OpenCV's module targets carry no usage requirements: their include folders are added explicitly
  ocv_target_include_modules_recurse(sec_tool_lib opencv_sec opencv_imgproc opencv_imgcodecs)
endif()
target_compile_options(sec_tool_lib PRIVATE -Wall -Wextra)
set_target_properties(sec_tool_lib PROPERTIES CXX_STANDARD 17)
target_compile_definitions(sec_tool_lib PRIVATE SEC_DEFAULT_DATA_DIR="${SEC_DATA_DIR}"
    SEC_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${sec_data_dir}")
add_executable(sec sec_main.cpp)
target_link_libraries(sec PRIVATE sec_tool_lib)
set_target_properties(sec PROPERTIES CXX_STANDARD 17)
install(TARGETS sec RUNTIME DESTINATION ${sec_bin_dir})
install(DIRECTORY ${SEC_DATA_DIR}/ DESTINATION ${sec_data_dir})
