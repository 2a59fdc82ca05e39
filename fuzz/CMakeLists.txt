# libFuzzer targets, one per parser and entry point (issue #17). Each target is built twice over:
# - always, as fuzz_<name>_replay (any compiler): replays the seed corpus and fuzz/regressions/<name>/ in
#   CTest (label fuzz), so every finding stays a regression test;
# - with -DBUILD_FUZZERS=ON (clang; scripts/run_fuzz.sh), as the libFuzzer program fuzz_<name>, with the
#   sanitizers of RV_SANITIZE, listed in <build>/fuzz/targets.txt for the runner.
set_property(GLOBAL PROPERTY RV_FUZZ_TARGETS "")

# rv_add_fuzzer(<name> SOURCE <file> CORPUS <fuzz/corpus subfolder> LIBS <targets...>)
function(rv_add_fuzzer name)
  cmake_parse_arguments(F "" "SOURCE;CORPUS" "LIBS" ${ARGN})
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
    target_compile_definitions(fuzz_${name} PRIVATE RV_FUZZ_DATA_DIR="${RV_TEST_DATA_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND_STRING PROPERTY RV_FUZZ_TARGETS
                 "${name} $<TARGET_FILE:fuzz_${name}> ${corpus} ${regressions}\n")
  endif()
  if(BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${F_SOURCE} replay_main.cpp fuzz_util.hpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${F_LIBS})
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

if(BUILD_FUZZERS)
  get_property(targets GLOBAL PROPERTY RV_FUZZ_TARGETS)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/targets.txt CONTENT "${targets}")
endif()
