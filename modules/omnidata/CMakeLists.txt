# cv::omnidata - sensor data and data set layouts: IMU samples and noise model, EuRoC imu0/data.csv and
# sensor.yaml, the Multi-FoV sequence reader and writer (issues #4, #16). What a user reading real data needs,
# without the simulator or the estimator.
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnidata). The tests fly
  # omnisim's flights to write sequences (ocv_add_accuracy_tests DEPENDS_ON).
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "IMU data, EuRoC sensor files and the Multi-FoV sequence layout")
  ocv_add_module(omnidata opencv_core opencv_imgproc opencv_imgcodecs opencv_omnicam opencv_omnieval WRAP python)
  ocv_glob_module_sources()
  ocv_module_include_directories()
  ocv_create_module()
  ocv_add_accuracy_tests(DEPENDS_ON opencv_omnisim)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(omnidata)
  return()
endif()

if(NOT TARGET opencv_omnicam OR NOT TARGET opencv_omnieval)
  message(STATUS "omnidata: skipped (needs BUILD_OMNICAM and BUILD_OMNIEVAL)")
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
set_property(DIRECTORY APPEND PROPERTY LABELS omni)  # ctest -L omni: all omni modules
rv_define_module(omnidata DEPS opencv_omnicam opencv_omnieval opencv_core opencv_imgproc opencv_imgcodecs
                 TEST_DEPS opencv_omnisim)
