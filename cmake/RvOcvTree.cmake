# Inside an OpenCV source tree (OPENCV_EXTRA_MODULES_PATH=<repo>/modules): what our modules' test targets need
# beyond OpenCV's ocv_add_accuracy_tests / ocv_add_perf_tests. Included by each module's ocv_define_module branch.
get_filename_component(RV_REPO_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# rv_ocv_test_support(<name>): opencv_test_<name> and opencv_perf_<name> see
#  - the repository's shared test helpers (common/include/robovision/test/*.hpp: the one "expect a cv::Exception
#    naming X" helper), as in the standalone build;
#  - the headers of every OpenCV module they link: OpenCV 4.6 links the DEPENDS_ON modules of
#    ocv_add_accuracy_tests / ocv_add_perf_tests but adds no include folders for them (module targets carry no
#    usage requirements), so e.g. omnicam's tests would not find opencv2/ccalib/omnidir.hpp.
function(rv_ocv_test_support name)
  foreach(t opencv_test_${name} opencv_perf_${name})
    if(TARGET ${t})
      target_include_directories(${t} PRIVATE "${RV_REPO_DIR}/common/include")
      get_target_property(libs ${t} LINK_LIBRARIES)
      set(modules "")
      foreach(lib ${libs})
        if(lib MATCHES "^opencv_[a-z0-9_]+$")  # a module defined later (omnisim for omnidata) is no target yet
          list(APPEND modules ${lib})
        endif()
      endforeach()
      if(modules)
        ocv_target_include_modules_recurse(${t} ${modules})
      endif()
    endif()
  endforeach()
endfunction()
