# opencv_ts (standalone): the small OpenCV-ts compatibility layer our tests compile against.
# Inside an OpenCV source tree this folder is not used: OpenCV's own opencv_ts provides the same names.
add_library(opencv_ts STATIC src/ts.cpp src/ts_perf.cpp src/thread_parallel_backend.cpp)
target_include_directories(opencv_ts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opencv_ts PUBLIC ${OpenCV_LIBS} GTest::gtest benchmark::benchmark)
target_compile_definitions(opencv_ts PRIVATE RV_TEST_DATA_DIR="${RV_TEST_DATA_DIR}")
if(BUILD_TESTS)
  add_executable(opencv_test_ts test/test_thread_parallel_backend.cpp)
  target_link_libraries(opencv_test_ts PRIVATE opencv_ts)
  gtest_discover_tests(opencv_test_ts DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS "common;accuracy")
endif()
