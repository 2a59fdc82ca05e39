# RoboVision: OpenCV-contrib-style modules built from the thesis
# "From low level perception towards high level action" (see README.md).
cmake_minimum_required(VERSION 3.16)
# C is enabled on purpose: PCL's CMake config needs it (VTK::mpi -> MPI::MPI_C).
project(RoboVision VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BUILD_SHARED_LIBS "Build shared libraries (like OpenCV)" ON)
option(BUILD_EPF         "Build the edge-preserving filter module (cv::epf)" ON)
# The omni modules, one-way: omnicam, omnieval <- omnidata <- omnisim, omnivio (issue #16).
option(BUILD_OMNICAM     "Build the omnidirectional camera models and calibration (cv::omnicam)" ON)
option(BUILD_OMNIEVAL    "Build the trajectory evaluation (cv::omnieval)" ON)
option(BUILD_OMNIDATA    "Build the IMU / EuRoC / Multi-FoV data I/O (cv::omnidata; needs omnicam, omnieval)" ON)
option(BUILD_OMNISIM     "Build the omni_sim simulator (cv::omnisim; needs omnidata)" ON)
option(BUILD_OMNIVIO     "Build the omnidirectional visual-inertial odometry (cv::omnivio; needs omnidata)" ON)
option(BUILD_SEC         "Build the semantic event chain module (cv::sec)" ON)
option(WITH_ROS          "Build the ROS 1 node variants of the apps" OFF)
option(BUILD_TESTS       "Build accuracy tests (opencv_test_<m>)" ON)
option(BUILD_PERF_TESTS  "Build perf tests (opencv_perf_<m>)" ON)
option(BUILD_BENCH       "Build the bench/ programs that print README tables" ON)
option(BUILD_SAMPLES     "Build samples" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RvModule)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
if(BUILD_TESTS OR BUILD_PERF_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  include(GoogleTest)
endif()

# Test data: OPENCV_TEST_DATA_PATH at run time, this folder otherwise.
set(RV_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "Default test data folder")

if(BUILD_TESTS OR BUILD_PERF_TESTS)
  add_subdirectory(modules/ts)
endif()
foreach(m epf sec omnicam omnieval omnidata omnisim omnivio)  # dependencies first
  string(TOUPPER ${m} M)
  if(BUILD_${M} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/modules/${m}/CMakeLists.txt")
    add_subdirectory(modules/${m})
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt")
  add_subdirectory(apps)
endif()
if(BUILD_SAMPLES AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/samples/CMakeLists.txt")
  add_subdirectory(samples)
endif()
if(BUILD_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt")
  add_subdirectory(test)
endif()

rv_install_package()
