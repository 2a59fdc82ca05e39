# Tools: secperc_sim (synthetic RGB-D scenes and action sequences) and secperc (segment / sec / recognise /
# reason), see modules/secperc/README.md.
add_executable(secperc_sim secperc_sim.cpp tool_common.cpp)
add_executable(secperc secperc_tool.cpp tool_common.cpp)
foreach(t secperc_sim secperc)
  target_link_libraries(${t} PRIVATE opencv_secperc robovision_common)
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  target_compile_definitions(${t} PRIVATE SECPERC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
  install(TARGETS ${t} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
