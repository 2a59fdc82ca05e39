# Bench programs printing the README tables (see modules/secperc/README.md for the commands).
foreach(b bench_actions bench_reasoning)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}.cpp)
    add_executable(secperc_${b} ${b}.cpp)
    target_link_libraries(secperc_${b} PRIVATE opencv_secperc robovision_common)
    target_compile_definitions(secperc_${b} PRIVATE SECPERC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
  endif()
endforeach()
