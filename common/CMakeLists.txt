# The shared program helpers (header-only, internal, not installed): rv::cli (options, output folders, atomic
# writes, exit codes) and rv::JsonWriter, used by the tools, samples, bench programs and apps (issue #15).
add_library(robovision_common INTERFACE)
target_include_directories(robovision_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(robovision_common INTERFACE opencv_core)
if(BUILD_TESTS)
  add_executable(test_robovision_common test/test_cli.cpp test/test_json_writer.cpp)
  target_link_libraries(test_robovision_common PRIVATE robovision_common opencv_imgcodecs GTest::gtest_main)
  gtest_discover_tests(test_robovision_common DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS common)
endif()
