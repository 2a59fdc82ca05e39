# Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules): what our modules' test targets need
# beyond OpenCV's ocv_add_accuracy_tests / ocv_add_perf_tests. Included by each module's ocv_define_module branch.
get_filename_component(RV_REPO_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# rv_ocv_test_support(<name>): opencv_test_<name> and opencv_perf_<name> see the repository's shared test helpers
# (common/include/robovision/test/*.hpp: the one "expect a cv::Exception naming X" helper), as in the standalone build.
function(rv_ocv_test_support name)
  foreach(t opencv_test_${name} opencv_perf_${name})
    if(TARGET ${t})
      target_include_directories(${t} PRIVATE "${RV_REPO_DIR}/common/include")
    endif()
  endforeach()
endfunction()
