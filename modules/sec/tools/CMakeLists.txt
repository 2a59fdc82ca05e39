# The `sec` command-line tool: show / afford / plan / pddl / draw (see modules/sec/README.md).
add_executable(sec sec_tool.cpp json_writer.cpp scene_drawing.cpp)
target_link_libraries(sec PRIVATE opencv_sec opencv_imgproc opencv_imgcodecs)
target_compile_options(sec PRIVATE -Wall -Wextra)
target_compile_definitions(sec PRIVATE SEC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data/sec"
    SEC_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/robovision/sec")
install(TARGETS sec RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/sec/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robovision/sec)
