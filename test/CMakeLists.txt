# Cross-module and packaging tests.
# goals/: the omni odometry goals on full rendered flights (label goals, a few minutes of CPU).
# install_package: installs this build into a scratch prefix, then configures and builds a tiny
# external project (install_consumer/) against it with find_package(RoboVision) and runs it.
add_subdirectory(goals)  # the README's headline odometry figures (ctest -L goals)

if(NOT BUILD_EPF)
  return()  # the consumer project links opencv_epf
endif()
add_test(NAME install_package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
            -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_package PROPERTIES LABELS "install" TIMEOUT 300)
