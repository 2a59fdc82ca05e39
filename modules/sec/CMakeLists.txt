# cv::sec - Semantic Event Chains, action ontology, affordance and planning (thesis chapter 3).
# Dependencies: opencv_core only (the YAML scenes, ontology and rules are read by src/yaml_reader.cpp).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/sec).
  set(the_description "Semantic Event Chains: scene graphs, action ontology, affordance and planning")
  # C++17 for this module's targets only (see modules/epf/CMakeLists.txt).
  set(CMAKE_CXX_STANDARD 17)
  ocv_define_module(sec opencv_core WRAP python)
else()
  rv_define_module(sec DEPS opencv_core)
endif()

# The `sec` tool, in both builds: its tests (test_tool.cpp) run the built program.
set(SEC_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../data/sec")
get_filename_component(SEC_DATA_DIR "${SEC_DATA_DIR}" ABSOLUTE)
add_subdirectory(tools)
if(TARGET opencv_test_sec)
  target_compile_definitions(opencv_test_sec PRIVATE SEC_TOOL_PATH="$<TARGET_FILE:sec>")
  add_dependencies(opencv_test_sec sec)
endif()
if(COMMAND ocv_define_module)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(sec)
  return()
endif()
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
