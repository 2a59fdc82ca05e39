# cv::omnieval - trajectory files and trajectory evaluation (thesis 2.2.3 figures; issue #4).
# Depends on OpenCV only: a user who only evaluates a trajectory links this library alone (issue #16).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnieval). ocv_define_module()
  # spelled out: the tests build rotations with cv::Rodrigues (ocv_add_accuracy_tests DEPENDS_ON calib3d).
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "Trajectory files (rpg layout), alignment, ATE / RPE / scale / final displacement, plots")
  ocv_add_module(omnieval opencv_core opencv_imgproc WRAP python)
  ocv_glob_module_sources()
  ocv_module_include_directories()
  ocv_create_module()
  ocv_add_accuracy_tests(DEPENDS_ON opencv_calib3d)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(omnieval)
  return()
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
set_property(DIRECTORY APPEND PROPERTY LABELS omni)  # ctest -L omni: all omni modules
rv_define_module(omnieval DEPS opencv_core opencv_imgproc TEST_DEPS opencv_calib3d)
add_subdirectory(tools)
