# rv_apps_common: what every robot app shares (ROS-free): YAML config reading with errors naming file and key,
# the mission file, output-folder rules and atomic writers (trajectory, CSV tables, eval JSON, plot PNG), and a
# time-ordered source of IMU samples and frames over a recorded sequence.
add_library(rv_apps_common STATIC
    src/config_reader.cpp src/mission.cpp src/output_folder.cpp src/csv_table.cpp src/sequence_source.cpp)
target_include_directories(rv_apps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rv_apps_common PUBLIC robovision_common opencv_omnidata opencv_omnieval opencv_core
                      opencv_imgcodecs)
target_compile_options(rv_apps_common PRIVATE -Wall -Wextra)

if(BUILD_TESTS)
  add_executable(test_rv_apps_common test/test_main.cpp test/test_config_reader.cpp test/test_mission.cpp
                 test/test_output.cpp test/test_sequence_source.cpp)
  target_link_libraries(test_rv_apps_common PRIVATE rv_apps_common opencv_ts)
  # gtest_discover_tests takes one label; "apps" comes from the directory property (as in RvModule.cmake).
  set_property(DIRECTORY APPEND PROPERTY LABELS apps)
  gtest_discover_tests(test_rv_apps_common DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT}
      PROPERTIES LABELS accuracy ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
endif()

# apps_tool_test(<app> <name> <expected exit code> <command> <args...>): the CTest <app>_tool_<name> runs the
# command and checks its exit code (and, with RV_LINES set, the number of stderr lines). Labels: apps, <app>.
set(RV_APPS_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "apps/common folder")
function(apps_tool_test app name expected)
  string(REPLACE ";" "|" cmd "${ARGN}")
  add_test(NAME ${app}_tool_${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=${expected} -DSTDERR_LINES=${RV_LINES}
                   -P ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
  set_tests_properties(${app}_tool_${name} PROPERTIES LABELS "apps;${app}")
endfunction()
