# The arm app (issue #14): rv_arm = the ROS-free closed loop (world, perception adapter, executor, monitor loop,
# faults); arm = the file-mode program; arm_bench (bench/) prints the README's goal table.
if(NOT TARGET opencv_secperc)
  message(STATUS "apps/arm: skipped (needs BUILD_SECPERC, i.e. PCL)")
  return()
endif()
add_library(rv_arm STATIC src/world.cpp src/task.cpp src/perceiver.cpp src/executor.cpp src/faults.cpp src/fault_injector.cpp src/loop.cpp src/simulation.cpp src/report.cpp)
target_include_directories(rv_arm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rv_arm PUBLIC rv_apps_common opencv_secperc opencv_sec)
target_compile_options(rv_arm PRIVATE -Wall -Wextra)
target_compile_definitions(rv_arm PUBLIC RV_ARM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/apps/arm"
                                         RV_SEC_DATA_DIR="${PROJECT_SOURCE_DIR}/data/sec")

add_executable(arm src/arm_main.cpp)
target_link_libraries(arm PRIVATE rv_arm)
install(TARGETS arm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_BENCH)
  add_executable(arm_bench ${PROJECT_SOURCE_DIR}/bench/arm_bench.cpp)
  target_link_libraries(arm_bench PRIVATE rv_arm)
  target_include_directories(arm_bench PRIVATE ${PROJECT_SOURCE_DIR}/modules/secperc/bench)
endif()

if(BUILD_TESTS)
  add_subdirectory(test)
endif()
