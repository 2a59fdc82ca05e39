# Standalone build of OpenCV-contrib-style modules.
#
# A module's CMakeLists.txt calls ocv_define_module() inside an OpenCV source tree
# (OPENCV_EXTRA_MODULES_PATH) and rv_define_module() here. Both read the same layout:
#   include/opencv2/<m>.hpp, include/opencv2/<m>/*.hpp, src/*.cpp, test/*.cpp, perf/*.cpp
#
#   rv_define_module(<name> DEPS <opencv_xxx|target ...> [PRIVATE_DEPS ...])
# creates the library opencv_<name>, its tests opencv_test_<name> and perf tests opencv_perf_<name>
# (both against the small opencv_ts compatibility layer in modules/ts), registers them with CTest and
# installs headers, library and the CMake package export.

set_property(GLOBAL PROPERTY RV_MODULES "")

function(rv_define_module name)
  cmake_parse_arguments(RV "" "" "DEPS;PRIVATE_DEPS;TEST_DEPS" ${ARGN})
  set(the_module opencv_${name})
  set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
  file(GLOB srcs CONFIGURE_DEPENDS "${dir}/src/*.cpp")
  file(GLOB_RECURSE hdrs CONFIGURE_DEPENDS "${dir}/include/*.hpp")
  add_library(${the_module} ${srcs} ${hdrs})
  target_include_directories(${the_module} PUBLIC
      $<BUILD_INTERFACE:${dir}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      PRIVATE ${dir}/src)
  target_link_libraries(${the_module} PUBLIC ${RV_DEPS} PRIVATE ${RV_PRIVATE_DEPS})
  target_compile_options(${the_module} PRIVATE -Wall -Wextra)
  set_target_properties(${the_module} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  install(TARGETS ${the_module} EXPORT RoboVisionTargets
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY RV_MODULES ${name})

  set_property(DIRECTORY APPEND PROPERTY LABELS ${name})  # every test of the module: ctest -L <name>
  file(GLOB test_srcs CONFIGURE_DEPENDS "${dir}/test/*.cpp")
  if(BUILD_TESTS AND test_srcs)
    add_executable(opencv_test_${name} ${test_srcs})
    target_link_libraries(opencv_test_${name} PRIVATE ${the_module} opencv_ts ${RV_TEST_DEPS})
    target_include_directories(opencv_test_${name} PRIVATE ${dir}/test ${dir}/src)
    # gtest_discover_tests cannot take a label list; the module label comes from the directory (below).
    gtest_discover_tests(opencv_test_${name} DISCOVERY_MODE PRE_TEST
        PROPERTIES ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}" LABELS accuracy)
  endif()
  file(GLOB perf_srcs CONFIGURE_DEPENDS "${dir}/perf/*.cpp")
  if(BUILD_PERF_TESTS AND perf_srcs)
    add_executable(opencv_perf_${name} ${perf_srcs})
    target_link_libraries(opencv_perf_${name} PRIVATE ${the_module} opencv_ts ${RV_TEST_DEPS})
    target_include_directories(opencv_perf_${name} PRIVATE ${dir}/perf ${dir}/src)
    # Smoke run in CTest (one sample each): proves the perf tests run; timing is for people, not CI.
    add_test(NAME opencv_perf_${name}_smoke COMMAND opencv_perf_${name} --perf_force_samples=1)
    set_tests_properties(opencv_perf_${name}_smoke PROPERTIES LABELS "perf;${name}"
        ENVIRONMENT "OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
  endif()
endfunction()

# Writes and installs RoboVisionConfig.cmake so users do find_package(RoboVision) and link opencv_<m>.
function(rv_install_package)
  include(CMakePackageConfigHelpers)
  set(cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/RoboVision)
  get_property(mods GLOBAL PROPERTY RV_MODULES)
  set(RV_CONFIG_MODULES "${mods}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/RoboVisionConfig.cmake.in
      ${PROJECT_BINARY_DIR}/RoboVisionConfig.cmake INSTALL_DESTINATION ${cfgdir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/RoboVisionConfigVersion.cmake
      COMPATIBILITY SameMinorVersion)
  install(EXPORT RoboVisionTargets DESTINATION ${cfgdir})
  install(FILES ${PROJECT_BINARY_DIR}/RoboVisionConfig.cmake ${PROJECT_BINARY_DIR}/RoboVisionConfigVersion.cmake
      DESTINATION ${cfgdir})
endfunction()
