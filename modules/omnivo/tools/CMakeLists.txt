# Command-line tools of cv::omnivo (standalone build only).
foreach(tool omni_sim traj_eval)
  add_executable(${tool} ${tool}.cpp tool_common.hpp)
  target_link_libraries(${tool} PRIVATE opencv_omnivo)
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
