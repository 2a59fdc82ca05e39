# The robot apps (issue #13): apps/common (rv_apps_common: config, mission, output folder, writers, sequence
# source; ROS-free) and one folder per robot. A robot folder that is not there yet is skipped.
if(NOT TARGET opencv_omnivio OR NOT TARGET opencv_omnisim)
  message(STATUS "apps: skipped (need BUILD_OMNIVIO and BUILD_OMNISIM)")
  return()
endif()
add_subdirectory(common)
foreach(app flypi wheelpi arm)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt")
    add_subdirectory(${app})
  endif()
endforeach()
