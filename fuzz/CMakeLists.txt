# libFuzzer targets, one per parser and entry point (issue #17). Each target is built twice over:
# - always, as fuzz_<name>_replay (any compiler): replays the seed corpus and fuzz/regressions/<name>/ in
#   CTest (label fuzz), so every finding stays a regression test;
# - with -DBUILD_FUZZERS=ON (clang; scripts/run_fuzz.sh), as the libFuzzer program fuzz_<name>, with the
#   sanitizers of RV_SANITIZE, listed in <build>/fuzz/targets.txt for the runner.
set_property(GLOBAL PROPERTY RV_FUZZ_TARGETS "")

# rv_add_fuzzer(<name> SOURCE <file> CORPUS <fuzz/corpus subfolder> LIBS <targets...> [INCLUDES <folders...>])
# INCLUDES: folders of the non-installed headers a target reuses (a tool's reader, a test's reference).
function(rv_add_fuzzer name)
  cmake_parse_arguments(F "" "SOURCE;CORPUS" "LIBS;INCLUDES" ${ARGN})
  foreach(lib ${F_LIBS})
    if(NOT TARGET ${lib})
      return()  # its module is not built
    endif()
  endforeach()
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_CORPUS})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(BUILD_FUZZERS)
    add_executable(fuzz_${name} ${F_SOURCE} fuzz_util.hpp)
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_include_directories(fuzz_${name} PRIVATE ${F_INCLUDES})
    target_compile_definitions(fuzz_${name} PRIVATE RV_FUZZ_DATA_DIR="${RV_TEST_DATA_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND_STRING PROPERTY RV_FUZZ_TARGETS
                 "${name} $<TARGET_FILE:fuzz_${name}> ${corpus} ${regressions}\n")
  endif()
  if(BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${F_SOURCE} replay_main.cpp fuzz_util.hpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${F_LIBS})
    target_include_directories(fuzz_${name}_replay PRIVATE ${F_INCLUDES})
    target_compile_definitions(fuzz_${name}_replay PRIVATE RV_FUZZ_DATA_DIR="${RV_TEST_DATA_DIR}")
    set(inputs ${corpus})
    if(EXISTS ${regressions})
      list(APPEND inputs ${regressions})
    endif()
    add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${inputs})
    set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS fuzz TIMEOUT 60)
  endif()
endfunction()

rv_add_fuzzer(sec_scene SOURCE fuzz_sec_scene.cpp CORPUS sec_scene LIBS opencv_sec)
rv_add_fuzzer(sec_plan SOURCE fuzz_sec_plan.cpp CORPUS sec_scene LIBS opencv_sec)
rv_add_fuzzer(sec_ontology SOURCE fuzz_sec_ontology.cpp CORPUS sec_ontology LIBS opencv_sec)
rv_add_fuzzer(sec_rules SOURCE fuzz_sec_rules.cpp CORPUS sec_rules LIBS opencv_sec)
rv_add_fuzzer(omnicam_ocamcalib SOURCE fuzz_omnicam_ocamcalib.cpp CORPUS omnicam_ocamcalib LIBS opencv_omnicam)
rv_add_fuzzer(omnieval_trajectory SOURCE fuzz_omnieval_trajectory.cpp CORPUS omnieval_trajectory LIBS opencv_omnieval)
rv_add_fuzzer(omnidata_imu_csv SOURCE fuzz_omnidata_imu_csv.cpp CORPUS omnidata_imu_csv LIBS opencv_omnidata)
rv_add_fuzzer(omnidata_wheel_csv SOURCE fuzz_omnidata_wheel_csv.cpp CORPUS omnidata_wheel_csv LIBS opencv_omnidata)
rv_add_fuzzer(omnidata_sensor_yaml SOURCE fuzz_omnidata_sensor_yaml.cpp CORPUS omnidata_sensor_yaml LIBS opencv_omnidata)
rv_add_fuzzer(omnidata_multifov SOURCE fuzz_omnidata_multifov.cpp CORPUS omnidata_multifov LIBS opencv_omnidata)
rv_add_fuzzer(epf_signal_csv SOURCE fuzz_epf_signal_csv.cpp CORPUS epf_signal_csv LIBS opencv_epf robovision_common
              INCLUDES ${PROJECT_SOURCE_DIR}/modules/epf/tools)
rv_add_fuzzer(epf_filter SOURCE fuzz_epf_filter.cpp CORPUS epf_filter LIBS opencv_epf opencv_ts
              INCLUDES ${PROJECT_SOURCE_DIR}/modules/epf/test ${PROJECT_SOURCE_DIR}/common/include)
rv_add_fuzzer(secperc_cloud SOURCE fuzz_secperc_cloud.cpp CORPUS secperc_cloud LIBS opencv_secperc)
rv_add_fuzzer(sec_tool_args SOURCE fuzz_sec_tool_args.cpp CORPUS sec_tool_args LIBS sec_tool_lib)
rv_add_fuzzer(sec_table SOURCE fuzz_sec_table.cpp CORPUS sec_table LIBS sec_tool_lib)
rv_add_fuzzer(secperc_intrinsics SOURCE fuzz_secperc_intrinsics.cpp CORPUS secperc_intrinsics LIBS opencv_secperc)
rv_add_fuzzer(secperc_maniac_labels SOURCE fuzz_secperc_maniac_labels.cpp CORPUS secperc_maniac_labels
              LIBS opencv_secperc)
rv_add_fuzzer(omnivio_ply SOURCE fuzz_omnivio_ply.cpp CORPUS omnivio_ply LIBS opencv_omnivio)

if(BUILD_FUZZERS)
  get_property(targets GLOBAL PROPERTY RV_FUZZ_TARGETS)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/targets.txt CONTENT "${targets}")
endif()
