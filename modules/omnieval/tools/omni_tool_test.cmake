# Shared by the tools/ folders of the omni modules (omnieval, omnisim, omnivio) and their bench/ folders.
#   omni_tool_test(<module> <name> <expected exit code> <command> <args...>)
# adds the CTest <module>_tool_<name>: runs the command, checks its exit code and, with RV_LINES set, the
# number of lines on stderr (bad input: one line), with RV_STDOUT set that stdout matches that regular expression.
# Labels: accuracy, <module>, omni.
# OMNI_TOOL_DIR: this folder (expect_exit.cmake).
set(OMNI_TOOL_DIR ${CMAKE_CURRENT_LIST_DIR})
function(omni_tool_test module name expected)
  string(REPLACE ";" "|" cmd "${ARGN}")
  add_test(NAME ${module}_tool_${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=${expected} -DSTDERR_LINES=${RV_LINES}
                   "-DSTDOUT_REGEX=${RV_STDOUT}" -P ${OMNI_TOOL_DIR}/expect_exit.cmake)
  set_tests_properties(${module}_tool_${name} PROPERTIES LABELS "accuracy;${module};omni")
endfunction()
# omni_add_tool(<name> <libraries...>): a command-line tool on the shared rv::cli (common/), installed.
function(omni_add_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} robovision_common)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
