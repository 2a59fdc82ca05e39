# cv::omnivo - omnidirectional camera models, the omni_sim simulator with IMU, trajectory evaluation
# (thesis 2.2.1 and 2.2.3; issue #4), visual odometry with IMU fusion (issue #5).
# apt: libopencv-dev libopencv-contrib-dev libeigen3-dev libceres-dev libopengv-dev (house list).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/omnivo).
  set(the_description "Omnidirectional cameras, synthetic omni sequences with IMU, trajectory evaluation")
  ocv_define_module(omnivo opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_video
                    opencv_features2d OPTIONAL opencv_ccalib WRAP python)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Ceres 2 REQUIRED)
  find_package(opengv REQUIRED)
  ocv_target_link_libraries(opencv_omnivo PRIVATE Eigen3::Eigen Ceres::ceres opengv)
  return()
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d video features2d ccalib)
# Eigen, Ceres and OpenGV stay private: no public header of the module includes them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2 REQUIRED)
find_package(opengv REQUIRED)
rv_define_module(omnivo DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_video
                 opencv_features2d
                 PRIVATE_DEPS Eigen3::Eigen Ceres::ceres opengv
                 TEST_DEPS opencv_ccalib Eigen3::Eigen Ceres::ceres)
add_subdirectory(tools)
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
