# cv::sec - Semantic Event Chains, action ontology, affordance and planning (thesis chapter 3).
# Dependencies: opencv_core only (cv::FileStorage reads the YAML scenes, ontology and rules).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/sec).
  set(the_description "Semantic Event Chains: scene graphs, action ontology, affordance and planning")
  ocv_define_module(sec opencv_core)
  return()
endif()

rv_define_module(sec DEPS opencv_core)
add_subdirectory(tools)
if(BUILD_TESTS AND TARGET opencv_test_sec)
  # The tool-exit-code tests run the built `sec` program.
  target_compile_definitions(opencv_test_sec PRIVATE SEC_TOOL_PATH="$<TARGET_FILE:sec>")
  add_dependencies(opencv_test_sec sec)
endif()
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
