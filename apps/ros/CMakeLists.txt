# ROS 1 nodes of the robot apps (issue #13), built with -DWITH_ROS=ON from Debian 12's ROS packages with plain
# CMake (no catkin workspace): the bridge library rv_ros_bridge (message conversions, replay schedule, node
# parameters), the nodes (sequence_player, flypi_node, wheelpi_node) and their CTest tests (label ros).

# The ROS CMake configs run Python helpers: a pyenv python3 on PATH lacks the ROS modules.
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with the ROS modules (catkin)")
# catkin's own gtest/nosetests targets are not used: our tests are plain CTest entries.
set(CATKIN_ENABLE_TESTING OFF)
set(RV_ROS_COMPONENTS roscpp std_msgs sensor_msgs geometry_msgs nav_msgs tf2_ros)
find_package(catkin QUIET COMPONENTS ${RV_ROS_COMPONENTS})
set(missing "")
if(NOT catkin_FOUND)
  set(missing catkin)
endif()
foreach(c ${RV_ROS_COMPONENTS})
  if(NOT ${c}_FOUND)
    list(APPEND missing ${c})
  endif()
endforeach()
if(missing)
  string(REPLACE ";" ", " missing "${missing}")
  message(FATAL_ERROR "WITH_ROS=ON but these ROS 1 packages were not found: ${missing}. Install them with "
                      "scripts/install_deps.sh (Debian 12: catkin libroscpp-dev libsensor-msgs-dev libnav-msgs-dev "
                      "libgeometry-msgs-dev libtf2-ros-dev libstd-msgs-dev) or configure with -DWITH_ROS=OFF.")
endif()
message(STATUS "ROS 1 nodes: catkin ${catkin_VERSION}, apps/ros is built")

file(GLOB bridge_srcs CONFIGURE_DEPENDS bridge/src/*.cpp)
add_library(rv_ros_bridge STATIC ${bridge_srcs})
target_include_directories(rv_ros_bridge PUBLIC bridge/include)
# ROS headers are system headers: their warnings are not ours.
target_include_directories(rv_ros_bridge SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(rv_ros_bridge PUBLIC ${catkin_LIBRARIES} opencv_omnidata robovision_common)
target_compile_options(rv_ros_bridge PRIVATE -Wall -Wextra)

# A ROS package folder in the build tree, so roslaunch finds the nodes and launch files:
#   ROS_PACKAGE_PATH=<build>/apps/ros/package roslaunch robovision_ros flypi.launch config:=...
set(RV_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/package/robovision_ros)
file(MAKE_DIRECTORY ${RV_ROS_PACKAGE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/package.xml ${RV_ROS_PACKAGE_DIR}/package.xml SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${RV_ROS_PACKAGE_DIR}/launch SYMBOLIC)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/robovision_ros)
install(DIRECTORY launch DESTINATION ${CMAKE_INSTALL_DATADIR}/robovision_ros)

function(rv_ros_node name)
  add_executable(${name} nodes/${name}.cpp)
  target_link_libraries(${name} PRIVATE rv_ros_bridge ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RV_ROS_PACKAGE_DIR}/bin)
  # catkin's layout: roslaunch looks for a package's nodes in <prefix>/lib/<package>
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/robovision_ros)
endfunction()
rv_ros_node(sequence_player opencv_imgcodecs)
# The robot nodes wrap the apps' ROS-free pipelines (apps/flypi, apps/wheelpi) through nodes/robot_node.hpp.
if(TARGET rv_flypi)
  rv_ros_node(flypi_node rv_flypi opencv_imgcodecs)
else()
  message(STATUS "apps/ros: flypi_node skipped (apps/flypi is not built)")
endif()
if(TARGET rv_wheelpi)
  rv_ros_node(wheelpi_node rv_wheelpi opencv_imgcodecs)
else()
  message(STATUS "apps/ros: wheelpi_node skipped (apps/wheelpi is not built)")
endif()

# The arm (apps/arm, built with secperc, i.e. PCL): the arm part of the bridge (RGB-D frames, the arm's JSON
# commands and results, markers) and the two nodes arm_node (wraps rv::arm::ArmLoop) and arm_sim_node (the world).
if(TARGET rv_arm)
  find_package(visualization_msgs QUIET)
  if(NOT visualization_msgs_FOUND)
    message(FATAL_ERROR "WITH_ROS=ON with apps/arm needs visualization_msgs: install libvisualization-msgs-dev "
                        "(scripts/install_deps.sh) or configure with -DWITH_ROS=OFF.")
  endif()
  file(GLOB arm_bridge_srcs CONFIGURE_DEPENDS bridge/arm/src/*.cpp)
  add_library(rv_ros_arm_bridge STATIC ${arm_bridge_srcs})
  target_include_directories(rv_ros_arm_bridge PUBLIC bridge/arm/include)
  target_include_directories(rv_ros_arm_bridge SYSTEM PUBLIC ${visualization_msgs_INCLUDE_DIRS})
  target_link_libraries(rv_ros_arm_bridge PUBLIC rv_ros_bridge rv_arm opencv_imgproc)
  target_compile_options(rv_ros_arm_bridge PRIVATE -Wall -Wextra)
  rv_ros_node(arm_node rv_ros_arm_bridge)
  rv_ros_node(arm_sim_node rv_ros_arm_bridge)
else()
  message(STATUS "apps/ros: arm_node and arm_sim_node skipped (apps/arm is not built)")
endif()

if(BUILD_TESTS)
  add_subdirectory(test)
endif()
