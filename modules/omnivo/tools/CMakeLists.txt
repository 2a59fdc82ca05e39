# Command-line tools of cv::omnivo (standalone build only).
foreach(tool omni_sim traj_eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    add_executable(${tool} ${tool}.cpp tool_common.hpp)
    target_link_libraries(${tool} PRIVATE opencv_omnivo)
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
