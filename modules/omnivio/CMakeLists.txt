# cv::omnivio - omnidirectional visual odometry with IMU fusion (thesis 2.2.3; issue #5): feature tracker,
# two-view geometry, window estimator, error-state EKF, camera-IMU time offset, the VO facade, point cloud.
# apt: libopencv-dev libopencv-contrib-dev libeigen3-dev libceres-dev libopengv-dev (house list).
# Depends on omnicam, omnidata and omnieval, not on the simulator (only the tests and tools use omnisim).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnivio). ocv_define_module()
  # spelled out: the tests and perf tests render with omnisim (ocv_add_*_tests DEPENDS_ON).
  set(CMAKE_CXX_STANDARD 17)  # this module's targets only; the tree stays C++11 (see modules/epf/CMakeLists.txt)
  set(the_description "Omnidirectional visual odometry with IMU fusion")
  ocv_add_module(omnivio opencv_core opencv_imgproc opencv_calib3d opencv_video opencv_features2d
                 opencv_omnicam opencv_omnieval opencv_omnidata WRAP python)
  ocv_glob_module_sources()
  ocv_module_include_directories()
  ocv_create_module()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Ceres 2 REQUIRED)
  find_package(opengv REQUIRED)
  ocv_target_link_libraries(opencv_omnivio PRIVATE Eigen3::Eigen Ceres::ceres opengv)
  ocv_add_accuracy_tests(DEPENDS_ON opencv_omnisim opencv_imgcodecs)
  ocv_add_perf_tests(DEPENDS_ON opencv_omnisim)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(omnivio)
  if(TARGET opencv_test_omnivio)  # the tests check src/'s Ceres residuals and Eigen helpers directly
    ocv_target_link_libraries(opencv_test_omnivio PRIVATE Eigen3::Eigen Ceres::ceres)
  endif()
  return()
endif()

if(NOT TARGET opencv_omnidata)
  message(STATUS "omnivio: skipped (needs BUILD_OMNIDATA)")
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d video features2d)
# Eigen, Ceres and OpenGV stay private: no public header of the module includes them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2 REQUIRED)
find_package(opengv REQUIRED)
set(omnivio_test_deps Eigen3::Eigen Ceres::ceres opencv_imgcodecs)
if(TARGET opencv_omnisim)
  list(APPEND omnivio_test_deps opencv_omnisim)
endif()
set_property(DIRECTORY APPEND PROPERTY LABELS omni)  # ctest -L omni: all omni modules
rv_define_module(omnivio DEPS opencv_omnicam opencv_omnieval opencv_omnidata opencv_core opencv_imgproc
                 opencv_calib3d opencv_video opencv_features2d
                 PRIVATE_DEPS Eigen3::Eigen Ceres::ceres opengv
                 TEST_DEPS ${omnivio_test_deps})
add_subdirectory(tools)
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
