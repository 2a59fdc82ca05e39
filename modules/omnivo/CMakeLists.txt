# cv::omnivo - omnidirectional camera models, the omni_sim simulator with IMU, trajectory evaluation
# (thesis 2.2.1 and 2.2.3; issue #4). No apt packages beyond the house list are needed.
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnivo).
  set(the_description "Omnidirectional cameras, synthetic omni sequences with IMU, trajectory evaluation")
  ocv_define_module(omnivo opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
                    OPTIONAL opencv_ccalib WRAP python)
  return()
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d ccalib)
rv_define_module(omnivo DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
                 TEST_DEPS opencv_ccalib)
add_subdirectory(tools)
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
