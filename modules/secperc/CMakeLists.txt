# cv::secperc - SEC perception on PCL: RGB-D frames -> objects -> touching graph -> SEC, 3-D geometric
# reasoning (thesis 3.2.2, 3.2.3, 3.3.1) and the synthetic RGB-D manipulation benchmark.
# PCL is a PRIVATE dependency: public headers use OpenCV/Eigen types only, so users never compile PCL.
set(SECPERC_PCL_COMPONENTS common io search kdtree filters features sample_consensus segmentation)
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/secperc).
  find_package(PCL 1.10 QUIET COMPONENTS ${SECPERC_PCL_COMPONENTS})
  if(NOT PCL_FOUND)
    ocv_module_disable(secperc)
  endif()
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "SEC perception: RGB-D segmentation, touching relations, SECs, geometric reasoning")
  ocv_define_module(secperc opencv_sec opencv_imgproc opencv_imgcodecs opencv_calib3d)
  ocv_target_link_libraries(${the_module} PRIVATE ${PCL_LIBRARIES})
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(secperc)
else()
  rv_define_module(secperc DEPS opencv_sec opencv_imgproc opencv_imgcodecs opencv_calib3d
      PRIVATE_DEPS ${PCL_LIBRARIES})
endif()

# The tools, in both builds: the tool tests (test_tools.cpp) run the built programs.
add_subdirectory(tools)
if(TARGET opencv_test_secperc)
  # The tool tests run the built programs (SECPERC_<TOOL>_PATH).
  foreach(tool secperc secperc_sim secperc_eval sec)
    if(TARGET ${tool})
      string(TOUPPER ${tool} T)
      target_compile_definitions(opencv_test_secperc PRIVATE ${T}_TOOL_PATH="$<TARGET_FILE:${tool}>")
      add_dependencies(opencv_test_secperc ${tool})
    endif()
  endforeach()
endif()
if(COMMAND ocv_define_module)
  return()
endif()
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
