# FlyPi (issue #13): the quadrotor app. rv_flypi = the ROS-free pipeline, controller, mission path, config and the
# closed-loop simulation; flypi = the file-mode program; flypi_bench (bench/) prints the README's goal table.
add_library(rv_flypi STATIC src/config.cpp src/imu_prefilter.cpp src/controller.cpp src/mission_path.cpp
            src/pipeline.cpp src/simulation.cpp)
target_include_directories(rv_flypi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rv_flypi PUBLIC rv_apps_common opencv_omnivio opencv_omnisim opencv_epf)
target_compile_options(rv_flypi PRIVATE -Wall -Wextra)

add_executable(flypi src/flypi_main.cpp)
target_link_libraries(flypi PRIVATE rv_flypi)
install(TARGETS flypi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_BENCH)
  add_executable(flypi_bench ${PROJECT_SOURCE_DIR}/bench/flypi_bench.cpp)
  target_link_libraries(flypi_bench PRIVATE rv_flypi)
endif()

if(BUILD_TESTS)
  add_subdirectory(test)
endif()
