# cv::omnisim - the omni_sim simulator: flights, synthetic scenes, the ray caster through the exact mirror,
# IMU synthesis, rendered calibration targets (thesis 2.3.6; issue #4). The estimator does not depend on it.
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnisim).
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "Synthetic omnidirectional sequences: flights, scenes, renderer, IMU synthesis")
  ocv_define_module(omnisim opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_omnicam
                    opencv_omnieval opencv_omnidata WRAP python)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(omnisim)
  return()
endif()

if(NOT TARGET opencv_omnidata)
  message(STATUS "omnisim: skipped (needs BUILD_OMNIDATA)")
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
set_property(DIRECTORY APPEND PROPERTY LABELS omni)  # ctest -L omni: all omni modules
rv_define_module(omnisim DEPS opencv_omnicam opencv_omnieval opencv_omnidata opencv_core opencv_imgproc
                 opencv_imgcodecs opencv_calib3d)
add_subdirectory(tools)
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
