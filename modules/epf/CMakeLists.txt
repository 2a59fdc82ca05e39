# cv::epf - the Edge-Preserving Filter (thesis 2.2.2).
if(COMMAND ocv_define_module)
  # Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules/epf): OpenCV's own machinery
  # globs include/, src/, test/, perf/ and builds opencv_epf, opencv_test_epf and opencv_perf_epf.
  set(the_description "Edge-preserving filter for data of any dimension")
  # Our sources are C++17; OpenCV 4.6 builds as C++11. Raised for this module's targets only (library,
  # tests, perf tests), so users need no tree-wide flag; the public headers stay C++11-clean because
  # OpenCV's Python wrapper (cv2) compiles them at the tree's standard.
  set(CMAKE_CXX_STANDARD 17)
  ocv_define_module(epf opencv_core opencv_imgproc WRAP python)
  # The tests check header-only kernels of src/ (e.g. medianOf8) directly, as in the standalone build.
  foreach(t opencv_test_epf opencv_perf_epf)
    if(TARGET ${t})
      target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src)
    endif()
  endforeach()
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RvOcvTree.cmake)
  rv_ocv_test_support(epf)
  return()
endif()

rv_define_module(epf DEPS opencv_core opencv_imgproc TEST_DEPS opencv_imgcodecs)
# The default mode's kernels also in an AVX2 build, chosen at run time (src/cpu_namespace.hpp).
rv_add_cpu_variant(opencv_epf src/default_filter.cpp AVX2)
if(BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# the command-line tools epf_denoise_folder / epf_denoise_csv (standalone build; the other modules' tools are
# in tools/ too; the short teaching samples are the repository's top-level samples/)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt AND NOT COMMAND ocv_define_module)
  add_subdirectory(tools)
endif()
