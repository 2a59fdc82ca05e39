# cv::omnicam - omnidirectional camera models and their calibration (thesis 2.2.1; issue #4).
# The bottom layer of the omni modules: omnicam, omnieval <- omnidata <- omnisim, omnivio (issue #16).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnicam). ocv_define_module()
  # spelled out so the tests can name the module they need beyond the library's (cv::omnidir in ccalib).
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "Omnidirectional camera models (polynomial/OCamCalib, hyperbolic, unified, pinhole) and calibration")
  ocv_add_module(omnicam opencv_core opencv_imgproc opencv_calib3d WRAP python)
  ocv_glob_module_sources()
  ocv_module_include_directories()
  ocv_create_module()
  ocv_add_accuracy_tests(DEPENDS_ON opencv_ccalib)
  ocv_add_perf_tests()
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(omnicam)
  return()
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d ccalib)
set_property(DIRECTORY APPEND PROPERTY LABELS omni)  # ctest -L omni: all omni modules
rv_define_module(omnicam DEPS opencv_core opencv_imgproc opencv_calib3d TEST_DEPS opencv_ccalib)
